// SPDX-License-Identifier: MIT
#include "micro/cell/periodic_cell.h"

#include <algorithm>

#include "base/error.h"

namespace fe2dem {

PeriodicCell::PeriodicCell(const Mat3& H) { set_H(H); }

void PeriodicCell::set_H(const Mat3& H) {
  FE2DEM_CHECK(H.determinant() > 0, "periodic cell matrix must have a positive determinant, got "
                                        << H.determinant());
  H_ = H;
  H_inv_ = H.inverse();
}

Vec3 PeriodicCell::perpendicular_widths() const {
  // Width along cell vector k = V / |h_i x h_j|.
  const double V = volume();
  Vec3 w;
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = H_.col((k + 1) % 3), b = H_.col((k + 2) % 3);
    w[k] = V / a.cross(b).norm();
  }
  return w;
}

void PeriodicCell::begin_stage(double t0, const CellControl& control) {
  t0_ = t0;
  control_ = control;
  H_stage_ = H_;
}

bool PeriodicCell::needs_stress() const {
  for (const auto& row : control_.servo)
    for (bool b : row)
      if (b) return true;
  return false;
}

const Mat3& PeriodicCell::advance(double t, double dt, const Mat3& stress) {
  Mat3 L = control_.velocity_gradient;
  if (control_.target_F || !control_.F_table.empty()) {
    // Linear path F(s) = I + (s / T) (F_target - I) relative to the stage start, or the
    // table's rows joined linearly; the L that carries H from F(t) H_stage to
    // F(t + dt) H_stage exactly.
    const auto F_at = [&](double s) {
      const double f = std::clamp(s / control_.duration, 0.0, 1.0);
      if (control_.target_F) return Mat3(Mat3::Identity() + f * (*control_.target_F - Mat3::Identity()));
      const std::vector<Mat3>& tab = control_.F_table;
      const double x = f * double(tab.size() - 1);
      const std::size_t i = std::min(tab.size() - 2, std::size_t(x));
      const double w = x - double(i);
      return Mat3((1 - w) * tab[i] + w * tab[i + 1]);
    };
    const Mat3 Fa = F_at(t - t0_), Fb = F_at(t + dt - t0_);
    L = (Fb * Fa.inverse() - Mat3::Identity()) / dt;
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (!control_.servo[i][j]) continue;
      // Too little compression (stress above target, tension positive) -> compress.
      const double err = (stress(i, j) - control_.target_stress(i, j)) / control_.stress_scale;
      L(i, j) = -control_.servo_rate * std::clamp(err, -1.0, 1.0);
    }
  L_ = L;
  set_H((Mat3::Identity() + dt * L_) * H_);
  return L_;
}

}  // namespace fe2dem
