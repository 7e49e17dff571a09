// SPDX-License-Identifier: MIT
#include "lab/mold_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/error.h"
#include "base/csv_table.h"

namespace fe2dem {

namespace {

double half_unit(int decimals) { return 0.5 * std::pow(10.0, -decimals); }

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
  const CsvTable t = CsvTable::read(file);
  const int im = t.column("mixture"), il0 = t.column("l0_mm"), inu0 = t.column("nu0"),
            inuf = t.column("nu_final"), ilf = t.column("l_final_mm"), ic = t.column("compaction_percent");
  MoldCheck out;
  out.file = file;
  for (const CsvTable::Row& row : t.rows()) {
    MoldRow r;
    r.mixture = t.cell(row, im);
    r.l0 = t.number(row, il0, 0, 1e6);
    r.nu0 = t.number(row, inu0, 0, 1);
    r.nu_final = t.number(row, inuf, 0, 1);
    r.l_final = t.number(row, ilf, 0, 1e6);
    r.compaction_percent = t.number(row, ic, -100, 100);
    r.l_decimals = std::min(printed_decimals(t.cell(row, il0)), printed_decimals(t.cell(row, ilf)));
    r.nu_decimals = std::min(printed_decimals(t.cell(row, inu0)), printed_decimals(t.cell(row, inuf)));
    r.compaction_decimals = printed_decimals(t.cell(row, ic));
    out.rows.push_back(check_mold_row(r));
    if (!out.rows.back().consistent) ++out.n_inconsistent;
  }
  FE2DEM_CHECK(!out.rows.empty(), file << ": no data rows");
  return out;
}

}  // namespace fe2dem
