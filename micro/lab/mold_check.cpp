// SPDX-License-Identifier: MIT
#include "micro/lab/mold_check.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "micro/base/error.h"
#include "micro/io/output.h"

namespace fe2dem {

namespace {

double half_unit(int decimals) { return 0.5 * std::pow(10.0, -decimals); }

int decimals_of(const std::string& text) {
  const auto dot = text.find('.');
  if (dot == std::string::npos) return 0;
  return static_cast<int>(text.size() - dot - 1);
}

}  // namespace

MoldRowCheck check_mold_row(const MoldRow& r) {
  MoldRowCheck c;
  c.row = r;
  const double before = r.nu0 * r.l0, after = r.nu_final * r.l_final;
  c.mass_ratio_minus_one = after / before - 1.0;
  const double dl = half_unit(r.l_decimals), dnu = half_unit(r.nu_decimals);
  c.rounding_bound = dnu / r.nu0 + dl / r.l0 + dnu / r.nu_final + dl / r.l_final;
  c.consistent = std::abs(c.mass_ratio_minus_one) <= c.rounding_bound;
  c.nu_final_from_heights = before / r.l_final;
  c.l_final_from_fractions = before / r.nu_final;
  c.compaction_from_heights = 100.0 * (r.l0 - r.l_final) / r.l0;
  c.compaction_from_fractions = 100.0 * (1.0 - r.nu0 / r.nu_final);
  // Rounding interval of each definition from the printed inputs, plus the printed
  // value's own rounding.
  const double dc = half_unit(r.compaction_decimals);
  const double tol_h = 100.0 * (dl / r.l0 + dl * r.l_final / (r.l0 * r.l0)) + dc;
  const double tol_f = 100.0 * (dnu / r.nu_final + dnu * r.nu0 / (r.nu_final * r.nu_final)) + dc;
  const bool by_h = std::abs(c.compaction_from_heights - r.compaction_percent) <= tol_h;
  const bool by_f = std::abs(c.compaction_from_fractions - r.compaction_percent) <= tol_f;
  c.printed_compaction_follows = by_h && by_f ? "both" : by_h ? "heights" : by_f ? "volume fractions" : "neither";
  std::ostringstream os;
  os.precision(4);
  if (c.consistent) {
    os << "nu l conserved within the printed digits (" << 100 * c.mass_ratio_minus_one
       << " %, rounding allows " << 100 * c.rounding_bound << " %)";
  } else {
    os << "nu l changes by " << 100 * c.mass_ratio_minus_one << " % (rounding allows "
       << 100 * c.rounding_bound << " %): with l0, nu0 and l_final as printed nu_final would be "
       << c.nu_final_from_heights << " (printed " << r.nu_final << "), or with nu0, l0 and nu_final "
       << "l_final would be " << c.l_final_from_fractions << " mm (printed " << r.l_final << ")";
  }
  os << "; the printed compaction " << r.compaction_percent << " % follows "
     << c.printed_compaction_follows << " (heights " << c.compaction_from_heights
     << " %, volume fractions " << c.compaction_from_fractions << " %)";
  c.explanation = os.str();
  return c;
}

MoldCheck check_mold_table(const std::string& file) {
  std::ifstream f(file);
  FE2DEM_CHECK(f, "cannot open compaction table '" << file << "'");
  MoldCheck out;
  out.file = file;
  std::string line;
  std::map<std::string, int> col;
  const char* need[] = {"mixture", "l0_mm", "nu0", "nu_final", "l_final_mm", "compaction_percent"};
  int lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> v = split_csv_line(line);
    if (col.empty()) {
      for (int k = 0; k < static_cast<int>(v.size()); ++k) col[v[k]] = k;
      for (const char* n : need)
        FE2DEM_CHECK(col.count(n), file << ":" << lineno << ": expected a column '" << n
                                        << "' (columns mixture,l0_mm,nu0,nu_final,l_final_mm,"
                                           "compaction_percent), got '" << line << "'");
      continue;
    }
    FE2DEM_CHECK(v.size() >= col.size(),
                 file << ":" << lineno << ": expected " << col.size() << " columns, got '" << line << "'");
    MoldRow r;
    r.mixture = v[col["mixture"]];
    const auto num = [&](const char* name, double lo, double hi) {
      const std::string& t = v[col[name]];
      char* end = nullptr;
      const double x = std::strtod(t.c_str(), &end);
      FE2DEM_CHECK(end != t.c_str() && *end == '\0' && x > lo && x < hi,
                   file << ":" << lineno << ": " << name << " = '" << t << "': expected a number in ("
                        << lo << ", " << hi << ")");
      return x;
    };
    r.l0 = num("l0_mm", 0, 1e6);
    r.nu0 = num("nu0", 0, 1);
    r.nu_final = num("nu_final", 0, 1);
    r.l_final = num("l_final_mm", 0, 1e6);
    r.compaction_percent = num("compaction_percent", -100, 100);
    r.l_decimals = std::min(decimals_of(v[col["l0_mm"]]), decimals_of(v[col["l_final_mm"]]));
    r.nu_decimals = std::min(decimals_of(v[col["nu0"]]), decimals_of(v[col["nu_final"]]));
    r.compaction_decimals = decimals_of(v[col["compaction_percent"]]);
    out.rows.push_back(check_mold_row(r));
    if (!out.rows.back().consistent) ++out.n_inconsistent;
  }
  FE2DEM_CHECK(!out.rows.empty(), file << ": no data rows");
  return out;
}

}  // namespace fe2dem
