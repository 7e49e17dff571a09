// SPDX-License-Identifier: MIT
#include "macro/material/hardening.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"

namespace fe2dem {

HardeningTable::HardeningTable(std::vector<double> eps_pl, std::vector<double> p_c,
                               const std::string& where)
    : eps_(std::move(eps_pl)), pc_(std::move(p_c)) {
  FE2DEM_CHECK(eps_.size() == pc_.size(), where << ": " << eps_.size() << " strains but "
                                                << pc_.size() << " yield stresses");
  if (eps_.size() < 2) FE2DEM_FAIL(where << ": hardening needs at least 2 points, got " << eps_.size());
  if (eps_[0] != 0.0)
    FE2DEM_FAIL(where << ": the first plastic volumetric strain is " << eps_[0]
                      << ", expected 0 (the table starts at zero plastic strain)");
  for (std::size_t i = 0; i < eps_.size(); ++i) {
    if (!(pc_[i] > 0) || !std::isfinite(pc_[i]))
      FE2DEM_FAIL(where << ": point " << i + 1 << " has p_c = " << pc_[i] << ", expected > 0");
    if (i > 0 && !(eps_[i] > eps_[i - 1]))
      FE2DEM_FAIL(where << ": plastic strains must increase strictly; point " << i + 1 << " ("
                        << eps_[i] << ") follows " << eps_[i - 1]);
  }
}

std::size_t HardeningTable::segment(double eps) const {
  const auto it = std::upper_bound(eps_.begin(), eps_.end(), eps);
  const std::size_t i = it == eps_.begin() ? 0 : std::size_t(it - eps_.begin()) - 1;
  return std::min(i, eps_.size() - 2);
}

double HardeningTable::p_c(double eps) const {
  if (eps <= eps_.front()) return pc_.front();
  if (eps >= eps_.back()) return pc_.back();
  const std::size_t i = segment(eps);
  return pc_[i] + (pc_[i + 1] - pc_[i]) / (eps_[i + 1] - eps_[i]) * (eps - eps_[i]);
}

double HardeningTable::slope(double eps) const {
  if (eps < eps_.front() || eps >= eps_.back()) return 0.0;
  const std::size_t i = segment(eps);
  return (pc_[i + 1] - pc_[i]) / (eps_[i + 1] - eps_[i]);
}

double HardeningTable::strain_at(double p, const std::string& where) const {
  if (p == pc_.front()) return 0.0;
  if (!(p > pc_.front()))
    FE2DEM_FAIL(where << ": " << p << " Pa is below the table's p_c(0) = " << pc_.front()
                      << " Pa (the yield surface cannot start smaller than the table's first point)");
  for (std::size_t i = 0; i + 1 < eps_.size(); ++i)
    if (pc_[i + 1] >= p && pc_[i + 1] > pc_[i])
      return eps_[i] + (eps_[i + 1] - eps_[i]) * (p - pc_[i]) / (pc_[i + 1] - pc_[i]);
  FE2DEM_FAIL(where << ": " << p << " Pa is above the table's largest p_c, "
                    << *std::max_element(pc_.begin(), pc_.end()) << " Pa");
}

HardeningTable HardeningTable::from_engineering_cauchy(const std::vector<double>& eps_eng,
                                                       const std::vector<double>& p_cauchy,
                                                       const std::string& where) {
  FE2DEM_CHECK(eps_eng.size() == p_cauchy.size(), where << ": column lengths differ");
  std::vector<double> e(eps_eng.size()), p(eps_eng.size());
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (!(eps_eng[i] < 1))
      FE2DEM_FAIL(where << ": engineering volumetric strain " << eps_eng[i] << " at point "
                        << i + 1 << ", expected < 1");
    if (!(p_cauchy[i] > 0) || !std::isfinite(p_cauchy[i]))
      FE2DEM_FAIL(where << ": point " << i + 1 << " has p_c = " << p_cauchy[i] << ", expected > 0");
    const double J = 1 - eps_eng[i];
    e[i] = -std::log(J);
    p[i] = J * p_cauchy[i];
  }
  return HardeningTable(e, p, where);
}

}  // namespace fe2dem
