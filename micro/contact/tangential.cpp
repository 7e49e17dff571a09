// SPDX-License-Identifier: MIT
#include "micro/contact/tangential.h"

#include <algorithm>
#include <cmath>

namespace fe2dem {

namespace {
// Keep the spring in its subspace as the normal turns, preserving its length.
void rotate_spring(Vec3& xi, const Vec3& n, SpringSpace space) {
  const double len2 = xi.squaredNorm();
  if (len2 == 0.0) return;
  const double along = n.dot(xi);
  Vec3 projected = space == SpringSpace::Plane ? Vec3(xi - along * n) : Vec3(along * n);
  const double plen2 = projected.squaredNorm();
  if (plen2 > 1e-30 * len2) {
    xi = projected * std::sqrt(len2 / plen2);
  } else {
    xi.setZero();  // spring perpendicular to its new subspace: nothing meaningful to keep
  }
}
}  // namespace

Vec3 tangential_force(const TangentialParams& p, const Vec3& v, double f_normal, double dt,
                      const Vec3& n, SpringSpace space, TangentialHistory& h) {
  rotate_spring(h.spring, n, space);
  // The spring is advanced before the force is formed, so it matches the positions of
  // this step; a spring lagging one step behind acts as a negative dashpot k dt.
  h.spring += v * dt;
  const Vec3 f0 = -p.k * h.spring - p.gamma * v;
  const double fn = std::max(f_normal, 0.0);
  const double limit = (h.sliding ? p.mu_dynamic : p.mu_static) * fn;
  const double f0_norm = f0.norm();
  if (f0_norm <= limit) {
    h.sliding = false;
    return f0;
  }
  h.sliding = true;  // here f0_norm > limit >= 0
  const Vec3 f = (p.mu_dynamic * fn / f0_norm) * f0;
  // Spring consistent with the slip force; while the motion goes on, the next trial force
  // exceeds mu_d f_N again and sliding continues.
  if (p.k > 0) {
    h.spring = -(f + p.gamma * v) / p.k;
  } else {
    h.spring.setZero();
  }
  return f;
}

}  // namespace fe2dem
