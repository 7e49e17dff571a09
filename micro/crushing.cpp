// SPDX-License-Identifier: MIT
#include "micro/crushing.h"

#include <bit>
#include <cmath>
#include <map>
#include <unordered_map>
#include <vector>

#include "base/error.h"
#include "base/hash.h"
#include "micro/contact_key.h"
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
  split_particles(s, splits);
  return static_cast<int>(broken.size());
}

void split_particles(System& s, const std::vector<std::pair<std::size_t, Vec3>>& splits) {
  if (splits.empty()) return;
  Particles& P = s.particles;
  // The parents' contacts, keyed by the parent, the partner and the image-invariant shift
  // as seen from the partner: both fragments lie inside the parent, so each continues
  // these contacts with the parent's histories (overlaps can only be smaller).
  std::unordered_map<std::uint32_t, std::uint32_t> fragment_of;  // parent -> new index
  std::uint32_t next = static_cast<std::uint32_t>(P.size());
  for (const auto& [i, e] : splits) {
    FE2DEM_CHECK(i < P.size(), "split_particles: no particle " << i);
    FE2DEM_CHECK(fragment_of.emplace(static_cast<std::uint32_t>(i), next++).second,
                 "split_particles: particle " << i << " given twice");
  }
  // Keyed (parent, partner, K of the pair (partner, parent)): what a pair (partner,
  // fragment) will have, the fragment sharing the parent's image.
  std::map<ContactKey, ContactHistory> parent;
  for (const ParticlePair& p : s.pairs()) {
    if (!p.touching) continue;
    const ContactKey k = ContactKey::of(p.i, p.j, p.shift, P.image);
    if (fragment_of.count(p.i)) parent[{p.i, p.j, -k.K}] = p.history;
    if (fragment_of.count(p.j)) parent[{p.j, p.i, k.K}] = p.history;
  }
  std::map<std::pair<std::uint32_t, int>, ContactHistory> parent_wall;
  for (const WallPair& p : s.wall_pairs())
    if (p.touching && fragment_of.count(p.i)) parent_wall[{p.i, p.wall}] = p.history;
  std::unordered_map<std::uint32_t, std::uint32_t> parent_of;  // new index -> parent
  std::unordered_map<std::uint32_t, double> sibling_overlap;
  for (const auto& [i, e] : splits) {
    const double a = P.radius[i], af = a * std::cbrt(0.5), d = a - af;
    const Vec3 x = P.x[i], v = P.v[i], w = P.omega[i];
    const Vec3 u = e.normalized();
    const double m = P.mass[i];
    P.x[i] = x + d * u;
    P.set_radius(i, af, s.density);
    P.mass[i] = 0.5 * m;  // exactly half, whatever the rounding of af^3
    P.inertia[i] = 0.4 * P.mass[i] * af * af;
    P.add(x - d * u, af, s.density);
    const std::uint32_t j = static_cast<std::uint32_t>(P.size() - 1);
    P.mass[j] = 0.5 * m;
    P.inertia[j] = P.inertia[i];
    P.v[j] = v;
    P.omega[j] = w;
    // Until the next force evaluation each half carries half the parent's load (the same
    // acceleration), so the integrator's next half-kick does not pull them apart.
    P.f[i] *= 0.5;
    P.f[j] = P.f[i];
    P.torque[i] *= 0.5;
    P.torque[j] = P.torque[i];
    P.image[j] = P.image[i];
    parent_of[j] = static_cast<std::uint32_t>(i);
    sibling_overlap[j] = 2 * af - 2 * d;
  }
  s.rebuild_lists();
  // A partner that split too is looked up as its parent (its own fragment inherits the
  // same contact).
  const auto as_parent = [&](std::uint32_t k) {
    const auto it = parent_of.find(k);
    return it == parent_of.end() ? k : it->second;
  };
  for (ParticlePair& p : s.lists().pairs()) {
    const auto it = parent_of.find(p.j);
    if (it == parent_of.end()) continue;
    const std::uint32_t i = it->second;
    const Int3 K = ContactKey::of(p.i, p.j, p.shift, P.image).K;
    if (p.i == i && K == Int3::Zero()) {
      // The two fragments: their overlap 2 a_f - 2 d is absorbed.
      p.touching = true;
      p.history = ContactHistory{};
      p.history.offset = sibling_overlap.at(p.j);
    } else if (auto h = parent.find({i, as_parent(p.i), K}); h != parent.end()) {
      p.touching = true;
      p.history = h->second;
    }
  }
  for (WallPair& p : s.lists().wall_pairs()) {
    const auto it = parent_of.find(p.i);
    if (it == parent_of.end()) continue;
    if (auto h = parent_wall.find({it->second, p.wall}); h != parent_wall.end()) {
      p.touching = true;
      p.history = h->second;
    }
  }
}


}  // namespace fe2dem
