// SPDX-License-Identifier: MIT
#include "micro/stage_record.h"

#include <algorithm>

#include "base/error.h"

namespace fe2dem {

void StageRecord::add(std::vector<double> row) {
  FE2DEM_ASSERT(row.size() == columns_.size(), "row of " << row.size() << " values for " << columns_.size() << " columns");
  rows_.push_back(std::move(row));
}

std::vector<double> StageRecord::column(const std::string& name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  FE2DEM_CHECK(it != columns_.end(), "the stage record has no column '" << name << "'");
  const std::size_t k = static_cast<std::size_t>(it - columns_.begin());
  std::vector<double> v;
  v.reserve(rows_.size());
  for (const auto& r : rows_) v.push_back(r[k]);
  return v;
}

}  // namespace fe2dem
