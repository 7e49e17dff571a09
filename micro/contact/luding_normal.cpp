// SPDX-License-Identifier: MIT
#include "micro/contact/luding_normal.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fe2dem {

double LudingNormalParams::delta_star(double a_i, double a_j) const {
  if (is_linear() || constant_k2) return std::numeric_limits<double>::infinity();
  // 2 a_i a_j / (a_i + a_j), with the wall (a_j = inf) limit 2 a_i.
  const double reduced_diameter = std::isinf(a_j) ? 2.0 * a_i : 2.0 * a_i * a_j / (a_i + a_j);
  return k2_max / (k2_max - k1) * phi * reduced_diameter;
}

double LudingNormalParams::k2(double delta_max, double delta_star) const {
  if (constant_k2 || delta_max >= delta_star) return k2_max;
  return k1 + (k2_max - k1) * delta_max / delta_star;
}

UnloadingLine luding_unloading_line(const LudingNormalParams& p, double delta_max, double delta_star) {
  const double k2 = p.k2(delta_max, delta_star);
  return {k2, std::min(delta_max, delta_star) * (1.0 - p.k1 / k2)};
}

double luding_hysteretic_force(const LudingNormalParams& p, double delta, double delta_star,
                               NormalHistory& h) {
  // Loading: the overlap exceeds the largest one so far; the point moves along k1 (or,
  // past delta*_max, along the k2* line that continues it).
  if (delta > h.delta_max) h.delta_max = delta;
  const double f = luding_unloading_line(p, h.delta_max, delta_star).force(delta);
  if (f >= -p.kc * delta) return f;
  // Adhesive branch. Lower delta_max so that the k2(delta_max) line through the current
  // point is the reloading line: k2(s) (delta - s (1 - k1/k2(s))) = -kc delta.
  // Below delta*, k2(s) = k1 + c s gives c s^2 - c delta s - (k1 + kc) delta = 0;
  // at constant k2 = k2* the root is linear in delta.
  const double s_const = (p.k2_max + p.kc) * delta / (p.k2_max - p.k1);
  double s = s_const;
  if (!p.constant_k2) {
    const double c = (p.k2_max - p.k1) / delta_star;
    s = 0.5 * (delta + std::sqrt(delta * delta + 4.0 * (p.k1 + p.kc) * delta / c));
    if (s >= delta_star) s = s_const;
  }
  if (s < h.delta_max) h.delta_max = s;
  return -p.kc * delta;
}

double luding_normal_slope(const LudingNormalParams& p, const NormalHistory& h, double delta, double a_i,
                           double a_j, int loading) {
  if (p.is_linear()) return p.k1;
  const double ds = p.delta_star(a_i, a_j);
  if (loading < 0) loading = delta >= h.delta_max * (1 - 1e-12);
  if (loading) return h.delta_max < ds ? p.k1 : p.k2_max;
  const UnloadingLine line = luding_unloading_line(p, h.delta_max, ds);
  return line.force(delta) >= -p.kc * delta ? line.k2 : -p.kc;  // unloading / adhesive
}

double luding_normal_energy(const LudingNormalParams& p, double delta, double delta_star,
                            const NormalHistory& h) {
  if (p.is_linear()) return 0.5 * p.k1 * delta * delta;
  const UnloadingLine line = luding_unloading_line(p, h.delta_max, delta_star);
  const double d = delta - line.delta0;
  return 0.5 * line.k2 * d * d;
}

}  // namespace fe2dem
