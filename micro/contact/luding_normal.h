// SPDX-License-Identifier: MIT
#pragma once
// Luding's adhesive elasto-plastic normal contact law (thesis eqs. 17-19;
// S. Luding, Granular Matter 10 (2008) 235):
//   loading          f = k1 delta                 while delta = delta_max < delta*_max,
//   un-/reloading    f = k2(delta_max) (delta - delta_0),  delta_0 = delta_max (1 - k1/k2),
//   adhesive branch  f = -kc delta,
//   k2(delta_max) = k1 + (k2* - k1) delta_max / delta*_max, capped at k2*,
//   delta*_max = k2*/(k2* - k1) phi 2 a_i a_j /(a_i + a_j),
// plus a linear dashpot gamma_n d(delta)/dt. With k1 = k2* it is the linear spring-dashpot
// f = k delta + gamma_n d(delta)/dt (kc and phi are then meaningless and ignored).
// With constant_k2 the unloading stiffness is k2* whatever delta_max (Walton & Braun 1986).

#include <cstddef>

namespace fe2dem {

/// Parameters of the normal law. Stiffnesses in N/m, viscosity in kg/s.
struct LudingNormalParams {
  double k1 = 0;      ///< plastic (first loading) stiffness, N/m
  double k2_max = 0;  ///< elastic un-/reloading stiffness k2*, N/m
  double kc = 0;      ///< adhesion stiffness, N/m
  double phi = 0;     ///< plasticity depth (dimensionless), in (0, 1)
  double gamma = 0;   ///< normal viscosity gamma_n, kg/s
  /// Walton-Braun variant: un-/reloading always with k2* (no delta*_max, no stone regime).
  bool constant_k2 = false;

  bool is_linear() const { return k1 == k2_max; }
  /// delta*_max for a pair with radii a_i, a_j (a_j = +inf for a wall), m.
  double delta_star(double a_i, double a_j) const;
  /// k2(delta_max) of eq. 19, N/m.
  double k2(double delta_max, double delta_star) const;
};

/// History of one contact's normal law: the largest overlap reached (adjusted on the
/// adhesive branch so that reloading is continuous).
struct NormalHistory {
  double delta_max = 0;  ///< m
  /// As doubles, for checkpoints and packed states.
  static constexpr std::size_t packed_size = 1;
  void pack(double* out) const { out[0] = delta_max; }
  void unpack(const double* in) { delta_max = in[0]; }
};

/// The un-/reloading line through the largest overlap reached, f = k2 (delta - delta_0):
/// k2 = k2(delta_max) and delta_0 = min(delta_max, delta*_max) (1 - k1/k2) (eqs. 18-19).
struct UnloadingLine {
  double k2 = 0, delta0 = 0;
  double force(double delta) const { return k2 * (delta - delta0); }
};
UnloadingLine luding_unloading_line(const LudingNormalParams& p, double delta_max, double delta_star);

/// The hysteretic part of the elasto-plastic law (k1 != k2*); updates the history.
double luding_hysteretic_force(const LudingNormalParams& p, double delta, double delta_star,
                               NormalHistory& h);

struct NormalForce {
  double elastic = 0;  ///< hysteretic (spring) part, N, positive = repulsive
  double total = 0;    ///< elastic + viscous, N
};

/// Normal force for overlap `delta` > 0 (m) and overlap rate `delta_dot` (m/s) between
/// spheres of radii a_i, a_j (a_j = inf for a wall); updates the history. Inline: it sits
/// in the innermost loop, and the linear law needs no delta*_max.
[[gnu::always_inline]] inline NormalForce luding_normal_force(const LudingNormalParams& p,
                                                              double delta, double delta_dot,
                                                              double a_i, double a_j,
                                                              NormalHistory& h) {
  const double f = p.is_linear()
                       ? p.k1 * delta
                       : luding_hysteretic_force(p, delta, p.delta_star(a_i, a_j), h);
  return {f, f + p.gamma * delta_dot};
}

/// The slope df/d(delta) of the law at overlap delta with history h (as the last force call
/// left it), between spheres a_i, a_j: k1 on first loading below delta*_max, k2* beyond,
/// k2(delta_max) on the un-/reloading line, -kc on the adhesive branch; the stiffness of the
/// contact in the network tangent. `loading` 1 / 0 says whether the contact is on its
/// first-loading curve; -1 decides it from the history (delta >= delta_max).
double luding_normal_slope(const LudingNormalParams& p, const NormalHistory& h, double delta, double a_i,
                           double a_j, int loading = -1);

/// Elastic energy recoverable along the current unloading branch, 1/2 k2 (delta - delta0)^2
/// (1/2 k delta^2 for the linear law), J, for the history left by the last force call.
double luding_normal_energy(const LudingNormalParams& p, double delta, double delta_star,
                            const NormalHistory& h);

}  // namespace fe2dem
