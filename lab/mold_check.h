// SPDX-License-Identifier: MIT
#pragma once
// Mass conservation in a rigid mold: the sample's cross-section does not change, so the
// solid volume nu A l is the same before and after compaction, nu0 l0 = nu_f l_f. A table
// of laboratory compactions (the form of the thesis's Table 1) is checked row by row
// against that law within the rounding of its printed digits, and the printed compaction
// percentage is compared with the two definitions it could follow: the height change
// (l0 - l_f)/l0 and the density change 1 - nu0/nu_f (equal when mass is conserved).
#include <string>
#include <vector>

namespace fe2dem {

struct MoldRow {
  std::string mixture;
  double l0 = 0, nu0 = 0, nu_final = 0, l_final = 0, compaction_percent = 0;  ///< as printed (mm, -, -, mm, %)
  int l_decimals = 1, nu_decimals = 3, compaction_decimals = 1;
};

struct MoldRowCheck {
  MoldRow row;
  double mass_ratio_minus_one = 0;  ///< nu_f l_f / (nu0 l0) - 1
  double rounding_bound = 0;        ///< largest |mass_ratio - 1| the printed digits allow
  bool consistent = true;
  double nu_final_from_heights = 0;  ///< nu0 l0 / l_f
  double l_final_from_fractions = 0; ///< nu0 l0 / nu_f, mm
  double compaction_from_heights = 0;    ///< %, (l0 - l_f)/l0
  double compaction_from_fractions = 0;  ///< %, 1 - nu0/nu_f
  std::string printed_compaction_follows;  ///< "heights", "volume fractions", "both", "neither"
  std::string explanation;
};

struct MoldCheck {
  std::string file;
  std::vector<MoldRowCheck> rows;
  int n_inconsistent = 0;
};

/// Reads a CSV with columns mixture,l0_mm,nu0,nu_final,l_final_mm,compaction_percent.
MoldCheck check_mold_table(const std::string& file);

/// The check of one row.
MoldRowCheck check_mold_row(const MoldRow& r);

}  // namespace fe2dem
