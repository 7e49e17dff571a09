// SPDX-License-Identifier: MIT
#pragma once
// The records of one stage of a DEM run: the rows of its time series, which the stage
// analyses (lab/protocols.h) read.
#include <string>
#include <vector>

namespace fe2dem {

/// Rows of equal length with named columns.
class StageRecord {
 public:
  StageRecord() = default;
  explicit StageRecord(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  void add(std::vector<double> row);
  void clear() { rows_.clear(); }
  std::size_t size() const { return rows_.size(); }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  /// One column by name; throws fe2dem::Error when the record has no such column.
  std::vector<double> column(const std::string& name) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace fe2dem
