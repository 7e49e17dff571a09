// SPDX-License-Identifier: MIT
#pragma once
// One routine for the three tangential resistances of Luding's model (thesis section 3.5;
// Luding, Granular Matter 10 (2008) 235, section 2.2): sliding (force), rolling and torsion
// (quasi-forces whose torques follow from the contact radius). Each is an elastic spring
// with history xi, a viscous part and a static/dynamic Coulomb limit:
//   trial   xi += v dt,  f0 = -k xi - gamma v,
//   stick   |f0| <= mu_s f_N (or <= mu_d f_N while sliding):   f = f0,
//   slip    f = mu_d f_N f0/|f0|,  xi = -(f + gamma v)/k  (spring consistent with the slip).
// Before use the spring is kept in the tangent plane (sliding, rolling) or on the normal
// axis (torsion) as the contact rotates, with its length preserved.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "base/types.h"

namespace fe2dem {

/// Parameters of one tangential resistance. k in N/m, gamma in kg/s.
struct TangentialParams {
  double k = 0;          ///< spring stiffness
  double mu_static = 0;  ///< static Coulomb coefficient
  double mu_dynamic = 0; ///< dynamic Coulomb coefficient
  double gamma = 0;      ///< viscosity
  /// False when the resistance can never be non-zero (then it is skipped).
  bool active() const { return (k > 0 && mu_static > 0) || gamma > 0; }
};

/// History of one resistance at one contact.
struct TangentialHistory {
  Vec3 spring = Vec3::Zero();  ///< xi, m
  bool sliding = false;        ///< in dynamic (slip) state
  /// As doubles, for checkpoints and packed states: the spring, then the slip flag.
  static constexpr std::size_t packed_size = 4;
  void pack(double* out) const {
    for (int d = 0; d < 3; ++d) out[d] = spring[d];
    out[3] = sliding ? 1.0 : 0.0;
  }
  void unpack(const double* in) {
    spring = Vec3(in[0], in[1], in[2]);
    sliding = in[3] != 0.0;
  }
};

/// Which subspace the spring lives in: the plane normal to n, or the axis n.
enum class SpringSpace { Plane, Axis };

/// Keeps the spring in its subspace as the normal turns, preserving its length.
inline void rotate_spring(Vec3& xi, const Vec3& n, SpringSpace space) {
  const double len2 = xi.squaredNorm();
  if (len2 == 0.0) return;
  const double along = n.dot(xi);
  const Vec3 projected = space == SpringSpace::Plane ? Vec3(xi - along * n) : Vec3(along * n);
  // |projected|^2 by Pythagoras (n is a unit vector).
  const double plen2 = space == SpringSpace::Plane ? len2 - along * along : along * along;
  if (plen2 > 1e-30 * len2) {
    xi = projected * std::sqrt(len2 / plen2);
  } else {
    xi.setZero();  // perpendicular to its new subspace: nothing meaningful to keep
  }
}

/// Force (or quasi-force) for the relative velocity `v` (already in the subspace), the
/// normal force `f_normal` that sets the Coulomb limit (N, clamped at 0), the time step
/// `dt` (s) and the contact normal `n`; updates the history. Inline: innermost loop.
[[gnu::always_inline]] inline Vec3 tangential_force(const TangentialParams& p, const Vec3& v, double f_normal, double dt,
                             const Vec3& n, SpringSpace space, TangentialHistory& h) {
  rotate_spring(h.spring, n, space);
  // The spring is advanced before the force is formed, so it matches the positions of
  // this step; a spring lagging one step behind acts as a negative dashpot k dt.
  h.spring += v * dt;
  const Vec3 f0 = -p.k * h.spring - p.gamma * v;
  const double fn = std::max(f_normal, 0.0);
  const double limit = (h.sliding ? p.mu_dynamic : p.mu_static) * fn;
  const double f0_norm2 = f0.squaredNorm();
  if (f0_norm2 <= limit * limit) {
    h.sliding = false;
    return f0;
  }
  h.sliding = true;  // here |f0| > limit >= 0
  const Vec3 f = (p.mu_dynamic * fn / std::sqrt(f0_norm2)) * f0;
  // Spring consistent with the slip force; while the motion goes on, the next trial force
  // exceeds mu_d f_N again and sliding continues.
  if (p.k > 0) {
    h.spring = -(f + p.gamma * v) / p.k;
  } else {
    h.spring.setZero();
  }
  return f;
}

/// Elastic energy stored in the spring, J.
inline double tangential_energy(const TangentialParams& p, const TangentialHistory& h) {
  return 0.5 * p.k * h.spring.squaredNorm();
}

}  // namespace fe2dem
