// SPDX-License-Identifier: MIT
#include "micro/crushing.h"

#include <bit>
#include <cmath>
#include <vector>

#include "base/hash.h"
#include "micro/system.h"

namespace fe2dem {

double particle_strength(const CrushingParams& p, std::size_t i, double a) {
  const std::uint64_t h = splitmix64(splitmix64(splitmix64(p.seed) ^ i) ^ std::bit_cast<std::uint64_t>(a));
  const double u = open_unit_interval(h);
  return p.strength * std::pow(a / p.reference_radius, -3.0 / p.weibull_modulus) *
         std::pow(-std::log(u), 1.0 / p.weibull_modulus);
}

int crush_particles(System& s, const CrushingParams& p) {
  const std::size_t n = s.particles.size();
  std::vector<double> fmax(n, 0.0);
  std::vector<Vec3> normal(n, Vec3::UnitZ());
  const auto consider = [&](std::uint32_t i, double fn, const Vec3& nv) {
    if (fn > fmax[i]) fmax[i] = fn, normal[i] = nv;
  };
  for (const ParticlePair& c : s.pairs()) {
    if (!c.touching || c.fn <= 0 || c.history.offset > 0) continue;
    const Vec3 nv = s.branch(c).normalized();
    consider(c.i, c.fn, nv);
    consider(c.j, c.fn, nv);
  }
  for (const WallPair& c : s.wall_pairs())
    if (c.touching && c.fn > 0) consider(c.i, c.fn, s.walls->wall(c.wall).inward_normal());
  std::vector<std::size_t> broken;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = s.particles.radius[i];
    if (fmax[i] <= 0 || a * std::cbrt(0.5) < p.min_radius) continue;
    if (fmax[i] / (4 * a * a) > particle_strength(p, i, a)) broken.push_back(i);
  }
  // Split perpendicular to the breaking force: the fracture plane contains its line.
  std::vector<std::pair<std::size_t, Vec3>> splits;
  for (std::size_t i : broken) {
    const Vec3& nv = normal[i];
    const Vec3 t = std::abs(nv.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    splits.emplace_back(i, nv.cross(t));
  }
  s.split_particles(splits);
  return static_cast<int>(broken.size());
}

}  // namespace fe2dem
