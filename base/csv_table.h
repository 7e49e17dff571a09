// SPDX-License-Identifier: MIT
#pragma once
// Tables transcribed as CSV (the thesis's tables in data/thesis): '#' comment lines, one
// header line, rows of plain comma-separated cells. Columns are found by name; every
// error names the file, the line and the column.
#include <string>
#include <vector>

#include "base/types.h"

namespace fe2dem {

class CsvTable {
 public:
  struct Row {
    int line = 0;  ///< 1-based line number in the file
    std::vector<std::string> cells;
  };

  /// Reads `file`; throws fe2dem::Error when it cannot be read or has no header.
  static CsvTable read(const std::string& file);

  const std::string& file() const { return file_; }
  const std::vector<std::string>& header() const { return header_; }
  int header_line() const { return header_line_; }  ///< 1-based
  const std::vector<Row>& rows() const { return rows_; }

  /// Index of a column; throws naming the file and the header when it is missing.
  int column(const std::string& name) const;
  /// Index of a column, or -1 when the header has none of that name.
  int find_column(const std::string& name) const;
  /// The cell of a row (throws when the row is short).
  const std::string& cell(const Row& r, int column) const;
  /// The cell as a number in the open interval (lo, hi); throws naming file:line, column, value.
  double number(const Row& r, int column, double lo, double hi) const;

 private:
  std::string file_;
  std::vector<std::string> header_;
  std::vector<Row> rows_;
  int header_line_ = 0;
};

/// Decimals printed after the point ("0.0888" -> 4, "2432" -> 0): a printed value's
/// rounding interval is +-0.5 10^-decimals.
int printed_decimals(const std::string& text);

/// A deformation history: columns F11 F12 ... F33 of every row, each relative to the first
/// row's (F_k F_0^-1, so the first is the identity); other columns are ignored (e.g. a
/// macro run's history.csv after its rows of one point). Throws naming the file, line and
/// column of a cell that is not a number or of a det F <= 0, or when there are fewer than
/// two rows.
std::vector<Mat3> deformation_history(const CsvTable& t);

}  // namespace fe2dem
