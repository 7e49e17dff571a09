// SPDX-License-Identifier: MIT
#pragma once
// Tabulated Cam Clay hardening: the hydrostatic yield stress p_c as a piecewise linear
// function of the plastic volumetric strain (compaction positive), as Abaqus takes it
// ("Critical state (clay) plasticity", tabular hardening) and as the thesis's Table 7
// gives it. Outside the table p_c is constant, as Abaqus extrapolates tabular data: below
// zero plastic strain (dilation on the dry side) the surface keeps its initial size instead
// of softening to a point, and beyond the last point the material is perfectly plastic.
#include <string>
#include <vector>

namespace fe2dem {

class HardeningTable {
 public:
  HardeningTable() = default;
  /// Throws fe2dem::Error (prefixed by `where`) unless the strains start at 0 and increase
  /// strictly and every p_c is positive.
  HardeningTable(std::vector<double> eps_pl, std::vector<double> p_c, const std::string& where);

  /// p_c and dp_c/deps at plastic volumetric strain `eps`.
  double p_c(double eps) const;
  double slope(double eps) const;
  /// The smallest plastic strain at which p_c reaches `p` (the inverse on the first segment
  /// that does); 0 for p = p_c(0). Throws fe2dem::Error (prefixed by `where`) for p below
  /// p_c(0) or above the table's largest p_c.
  double strain_at(double p, const std::string& where) const;
  const std::vector<double>& strains() const { return eps_; }
  const std::vector<double>& stresses() const { return pc_; }

  /// The table a DEM hydrostatic test gives (engineering volumetric strain 1 - V/V0 and
  /// Cauchy pressure) turned into the model's measures (logarithmic strain -ln(V/V0) and
  /// Kirchhoff pressure J p), assuming the elastic part of the deformation is negligible,
  /// as the thesis does (section 6.2).
  static HardeningTable from_engineering_cauchy(const std::vector<double>& eps_eng,
                                                const std::vector<double>& p_cauchy,
                                                const std::string& where);

 private:
  std::size_t segment(double eps) const;
  std::vector<double> eps_, pc_;
};

}  // namespace fe2dem
