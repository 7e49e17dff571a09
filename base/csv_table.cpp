// SPDX-License-Identifier: MIT
#include "base/csv_table.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "base/error.h"
#include "base/output.h"

namespace fe2dem {

CsvTable CsvTable::read(const std::string& file) {
  std::ifstream f(file);
  FE2DEM_CHECK(f, "cannot read the table '" << file << "'");
  CsvTable t;
  t.file_ = file;
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    // Files from Windows: a UTF-8 byte-order mark before the first line, CRLF line ends.
    if (n == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (t.header_.empty()) {
      t.header_ = split_csv_line(line);
      t.header_line_ = n;
    } else {
      t.rows_.push_back({n, split_csv_line(line)});
    }
  }
  FE2DEM_CHECK(!t.header_.empty(), file << ": no header line");
  return t;
}

int CsvTable::find_column(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  return it == header_.end() ? -1 : static_cast<int>(it - header_.begin());
}

int CsvTable::column(const std::string& name) const {
  const int i = find_column(name);
  if (i < 0) {
    std::string cols;
    for (const std::string& h : header_) cols += (cols.empty() ? "" : ",") + h;
    FE2DEM_FAIL(file_ << ":" << header_line_ << ": expected a column '" << name << "' (the header is '"
                      << cols << "')");
  }
  return i;
}

const std::string& CsvTable::cell(const Row& r, int column) const {
  if (column < 0 || column >= static_cast<int>(r.cells.size()))
    FE2DEM_FAIL(file_ << ":" << r.line << ": expected " << header_.size() << " columns, found "
                      << r.cells.size());
  return r.cells[column];
}

double CsvTable::number(const Row& r, int column, double lo, double hi) const {
  const std::string& t = cell(r, column);
  char* end = nullptr;
  const double x = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0' || !(x > lo && x < hi))
    FE2DEM_FAIL(file_ << ":" << r.line << ": " << header_[column] << " = '" << t
                      << "': expected a number in (" << lo << ", " << hi << ")");
  return x;
}

int printed_decimals(const std::string& text) {
  const auto dot = text.find('.');
  if (dot == std::string::npos) return 0;
  std::size_t end = text.find_first_not_of("0123456789", dot + 1);
  if (end == std::string::npos) end = text.size();
  return static_cast<int>(end - dot - 1);
}

std::vector<Mat3> deformation_history(const CsvTable& t) {
  int col[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) col[i][j] = t.column("F" + std::to_string(i + 1) + std::to_string(j + 1));
  FE2DEM_CHECK(t.rows().size() >= 2, t.file() << ": a deformation history needs at least two rows (the first is the reference)");
  std::vector<Mat3> out;
  for (const CsvTable::Row& r : t.rows()) {
    Mat3 F;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) F(i, j) = t.number(r, col[i][j], -1e6, 1e6);
    FE2DEM_CHECK(F.determinant() > 0,
                 t.file() << ":" << r.line << ": the deformation gradient has det F = " << F.determinant() << " (expected > 0)");
    out.push_back(F);
  }
  const Mat3 F0inv = out.front().inverse();
  for (Mat3& F : out) F = F * F0inv;
  return out;
}

}  // namespace fe2dem
