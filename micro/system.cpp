// SPDX-License-Identifier: MIT
#include "micro/system.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>
#include <unordered_map>

#include "base/error.h"

namespace fe2dem {

namespace {

// History lookup key that survives periodic wrapping: the image offset between the
// unwrapped positions, K = shift + image_i - image_j, is invariant.
struct PairKey {
  std::uint32_t i, j;
  int k0, k1, k2;
  bool operator==(const PairKey&) const = default;
};
struct PairKeyHash {
  std::size_t operator()(const PairKey& k) const {
    std::size_t h = k.i;
    h = h * 1000003u ^ k.j;
    h = h * 1000003u ^ static_cast<std::size_t>(k.k0 + 1024);
    h = h * 1000003u ^ static_cast<std::size_t>(k.k1 + 1024);
    h = h * 1000003u ^ static_cast<std::size_t>(k.k2 + 1024);
    return h;
  }
};

}  // namespace

double System::volume() const { return cell ? cell->volume() : walls->volume(); }

double System::boundary_pressure() const {
  if (cell) return -stress().trace() / 3.0;
  double sum = 0;
  for (int w = 0; w < WallBox::n_walls; ++w) sum += walls->normal_stress(w);
  return sum / WallBox::n_walls;
}

double System::height() const { return cell ? cell->H()(2, 2) : walls->extent()[2]; }

Vec3 System::branch(const ParticlePair& p) const {
  Vec3 r = particles.x[p.i] - particles.x[p.j];
  if (p.image) r -= cell->H() * p.shift.cast<double>();
  return r;
}

Mat3 System::contact_stress() const {
  // sigma = (1/V) sum over contacts of f (x) (x_contact - x_centre), summed over both
  // particles of a pair: -f_ij (x) r_ij; against a wall the contact point is on the plane.
  Mat3 sum = Mat3::Zero();
  for (const ParticlePair& p : pairs_)
    if (p.touching) sum -= p.force * branch(p).transpose();
  if (walls)
    for (const WallPair& p : wall_pairs_)
      if (p.touching) sum += p.force * wall_lever(p).transpose();
  return sum / volume();
}

Mat3 System::stress() const {
  Mat3 kinetic = Mat3::Zero();
  for (std::size_t i = 0; i < particles.size(); ++i)
    kinetic += particles.mass[i] * particles.v[i] * particles.v[i].transpose();
  return contact_stress() - kinetic / volume();
}

double System::contact_power() const {
  const Particles& P = particles;
  const Mat3 L = cell ? cell->L() : Mat3::Zero();
  double power = 0;
  for (const ParticlePair& p : pairs_) {
    if (!p.touching) continue;
    const Vec3 r = branch(p);
    const Vec3 n = r.normalized();
    const double ai = P.radius[p.i] - 0.5 * p.delta, aj = P.radius[p.j] - 0.5 * p.delta;
    const Vec3 v_c = P.v[p.i] - P.v[p.j] + L * r - (ai * P.omega[p.i] + aj * P.omega[p.j]).cross(n);
    power -= p.force.dot(v_c);
  }
  return power;
}

double System::elastic_energy() const {
  double e = 0;
  const auto& a = particles.radius;
  for (const ParticlePair& p : pairs_)
    if (p.touching) e += contact_energy(particle_law, p.history, p.delta, a[p.i], a[p.j]);
  for (const WallPair& p : wall_pairs_)
    if (p.touching)
      e += contact_energy(wall_law, p.history, p.delta, a[p.i], std::numeric_limits<double>::infinity());
  return e;
}

double System::shortest_contact_duration() const {
  double m_min = std::numeric_limits<double>::infinity();
  for (double m : particles.mass) m_min = std::min(m_min, m);
  const auto k_of = [](const ContactLaw& law) {
    // The steepest slope of the normal law (k2*, or kc on the adhesive branch), and the
    // tangential spring: a solid sphere's tangential oscillation is sqrt(7/2) times faster
    // than a normal one of the same stiffness.
    return std::max({law.normal.k1, law.normal.k2_max, law.normal.kc, 3.5 * law.sliding.k});
  };
  double tc = std::numbers::pi * std::sqrt(0.5 * m_min / k_of(particle_law));
  if (walls) tc = std::min(tc, std::numbers::pi * std::sqrt(m_min / k_of(wall_law)));
  return tc;
}

void System::begin_stage(const Growth& g, const std::array<WallMotion, WallBox::n_walls>* wall_motion,
                         const CellControl* cell_control) {
  growth = g;
  growing = g.rate != 0 &&
            (!g.until_volume_fraction || volume_fraction() < *g.until_volume_fraction);
  if (walls) {
    for (int w = 0; w < WallBox::n_walls; ++w)
      walls->wall(w).motion = wall_motion ? (*wall_motion)[w] : WallMotion{};
    walls->begin_stage(time);
  }
  if (cell) cell->begin_stage(time, cell_control ? *cell_control : CellControl{});
}

void System::initialize() {
  FE2DEM_CHECK(walls.has_value() != cell.has_value(),
               "the system needs exactly one boundary: walls or a periodic cell");
  FE2DEM_CHECK(dt > 0, "time step must be positive, got " << dt);
  FE2DEM_CHECK(particles.size() > 0, "the system has no particles");
  rebuild_lists();
  compute_forces();
}

void System::wrap_positions() {
  if (!cell) return;
  const Mat3& Hi = cell->H_inv();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Vec3 s = Hi * particles.x[i];
    const Int3 k(static_cast<int>(std::floor(s[0])), static_cast<int>(std::floor(s[1])),
                 static_cast<int>(std::floor(s[2])));
    if (k != Int3::Zero()) {
      particles.x[i] -= cell->H() * k.cast<double>();
      particles.image[i] += k;
    }
  }
}

bool System::needs_rebuild() const {
  double d2 = 0, da = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    d2 = std::max(d2, (particles.x[i] - ref_.x_ref[i]).squaredNorm());
    da = std::max(da, particles.radius[i] - ref_.a_ref[i]);
  }
  double bound = 2.0 * std::sqrt(d2) + 2.0 * da;
  if (cell) bound += std::sqrt(3.0) * (cell->H() - ref_.H_ref).norm();
  if (walls) {
    double dw = 0;
    for (int w = 0; w < WallBox::n_walls; ++w)
      dw = std::max(dw, std::abs(walls->wall(w).position - ref_.wall_ref[w]));
    bound += dw;
  }
  return bound > skin;
}

void System::split_particles(const std::vector<std::pair<std::size_t, Vec3>>& splits) {
  if (splits.empty()) return;
  Particles& P = particles;
  // The parents' contacts, keyed by the parent, the partner and the image-invariant shift
  // as seen from the partner: both fragments lie inside the parent, so each continues
  // these contacts with the parent's histories (overlaps can only be smaller).
  using Key = std::tuple<std::uint32_t, std::uint32_t, int, int, int>;  // parent, partner, K
  std::unordered_map<std::uint32_t, std::uint32_t> fragment_of;         // parent -> new index
  std::uint32_t next = static_cast<std::uint32_t>(P.size());
  for (const auto& [i, e] : splits) {
    FE2DEM_CHECK(i < P.size(), "split_particles: no particle " << i);
    FE2DEM_CHECK(fragment_of.emplace(static_cast<std::uint32_t>(i), next++).second,
                 "split_particles: particle " << i << " given twice");
  }
  std::map<Key, ContactHistory> parent;
  for (const ParticlePair& p : pairs_) {
    if (!p.touching) continue;
    const Int3 K = p.shift + P.image[p.i] - P.image[p.j];
    if (fragment_of.count(p.i)) parent[{p.i, p.j, -K[0], -K[1], -K[2]}] = p.history;
    if (fragment_of.count(p.j)) parent[{p.j, p.i, K[0], K[1], K[2]}] = p.history;
  }
  std::map<std::pair<std::uint32_t, int>, ContactHistory> parent_wall;
  for (const WallPair& p : wall_pairs_)
    if (p.touching && fragment_of.count(p.i)) parent_wall[{p.i, p.wall}] = p.history;
  std::unordered_map<std::uint32_t, std::uint32_t> parent_of;  // new index -> parent
  std::unordered_map<std::uint32_t, double> sibling_overlap;
  for (const auto& [i, e] : splits) {
    const double a = P.radius[i], af = a * std::cbrt(0.5), d = a - af;
    const Vec3 x = P.x[i], v = P.v[i], w = P.omega[i];
    const Vec3 u = e.normalized();
    const double m = P.mass[i];
    P.x[i] = x + d * u;
    P.set_radius(i, af, density);
    P.mass[i] = 0.5 * m;  // exactly half, whatever the rounding of af^3
    P.inertia[i] = 0.4 * P.mass[i] * af * af;
    P.add(x - d * u, af, density);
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
  rebuild_lists();
  // A partner that split too is looked up as its parent (its own fragment inherits the
  // same contact).
  const auto as_parent = [&](std::uint32_t k) {
    const auto it = parent_of.find(k);
    return it == parent_of.end() ? k : it->second;
  };
  for (ParticlePair& p : pairs_) {
    const auto it = parent_of.find(p.j);
    if (it == parent_of.end()) continue;
    const std::uint32_t i = it->second;
    const Int3 K = p.shift + P.image[p.i] - P.image[p.j];
    if (p.i == i && K == Int3::Zero()) {
      // The two fragments: their overlap 2 a_f - 2 d is absorbed.
      p.touching = true;
      p.history = ContactHistory{};
      p.history.offset = sibling_overlap.at(p.j);
    } else if (auto h = parent.find({i, as_parent(p.i), K[0], K[1], K[2]}); h != parent.end()) {
      p.touching = true;
      p.history = h->second;
    }
  }
  for (WallPair& p : wall_pairs_) {
    const auto it = parent_of.find(p.i);
    if (it == parent_of.end()) continue;
    if (auto h = parent_wall.find({it->second, p.wall}); h != parent_wall.end()) {
      p.touching = true;
      p.history = h->second;
    }
  }
}

void System::rebuild_lists() {
  ++n_rebuilds_;
  // Histories of the contacts that were touching, keyed before wrapping changes the images.
  std::unordered_map<PairKey, ContactHistory, PairKeyHash> old;
  old.reserve(pairs_.size());
  for (const ParticlePair& p : pairs_) {
    if (!p.touching) continue;
    const Int3 K = p.shift + particles.image[p.i] - particles.image[p.j];
    old.emplace(PairKey{p.i, p.j, K[0], K[1], K[2]}, p.history);
  }
  std::unordered_map<PairKey, ContactHistory, PairKeyHash> old_wall;
  for (const WallPair& p : wall_pairs_)
    if (p.touching) old_wall.emplace(PairKey{p.i, 0, p.wall, 0, 0}, p.history);

  wrap_positions();
  const std::size_t n = particles.size();
  double a_max = 0;
  for (double a : particles.radius) a_max = std::max(a_max, a);
  const double reach = 2.0 * a_max + skin;

  // Bins in (fractional) box coordinates.
  Vec3 origin = Vec3::Zero(), extent;
  Int3 nb;
  if (cell) {
    const Vec3 w = cell->perpendicular_widths();
    for (int d = 0; d < 3; ++d) {
      FE2DEM_CHECK(w[d] >= 2.0 * reach,
                   "periodic cell too small: width " << w[d] << " m along cell vector " << d
                       << " is below twice the interaction reach " << reach << " m");
      nb[d] = std::max(1, static_cast<int>(std::floor(w[d] / reach)));
    }
  } else {
    origin = walls->lo();
    extent = walls->extent();
    for (int d = 0; d < 3; ++d) {
      FE2DEM_CHECK(extent[d] > 0, "wall box collapsed along axis " << d);
      nb[d] = std::max(1, static_cast<int>(std::floor(extent[d] / reach)));
    }
  }
  const auto frac = [&](const Vec3& x) -> Vec3 {
    if (cell) return cell->H_inv() * x;
    return (x - origin).cwiseQuotient(extent);
  };
  const int n_bins = nb[0] * nb[1] * nb[2];
  std::vector<int> bin_of(n);
  std::vector<int> count(n_bins + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 s = frac(particles.x[i]);
    int b[3];
    for (int d = 0; d < 3; ++d)
      b[d] = std::clamp(static_cast<int>(std::floor(s[d] * nb[d])), 0, nb[d] - 1);
    bin_of[i] = (b[0] * nb[1] + b[1]) * nb[2] + b[2];
    ++count[bin_of[i] + 1];
  }
  for (int b = 0; b < n_bins; ++b) count[b + 1] += count[b];
  std::vector<std::uint32_t> sorted(n);
  {
    std::vector<int> fill(count.begin(), count.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sorted[fill[bin_of[i]]++] = static_cast<std::uint32_t>(i);
  }

  std::vector<ParticlePair> pairs;
  pairs.reserve(pairs_.size() + n);
  for (std::size_t ii = 0; ii < n; ++ii) {
    const std::uint32_t i = static_cast<std::uint32_t>(ii);
    const int b = bin_of[i];
    const int bx = b / (nb[1] * nb[2]), by = (b / nb[2]) % nb[1], bz = b % nb[2];
    for (int ox = -1; ox <= 1; ++ox)
      for (int oy = -1; oy <= 1; ++oy)
        for (int oz = -1; oz <= 1; ++oz) {
          int c[3] = {bx + ox, by + oy, bz + oz};
          Int3 shift = Int3::Zero();
          bool skip = false;
          for (int d = 0; d < 3; ++d) {
            if (c[d] < 0 || c[d] >= nb[d]) {
              if (!cell) { skip = true; break; }
              shift[d] = c[d] < 0 ? -1 : 1;
              c[d] -= shift[d] * nb[d];
            }
          }
          if (skip) continue;
          // With one or two bins along a direction, several offsets reach the same bin
          // with different shifts; each is a distinct image and is tested on its own.
          const int nbin = (c[0] * nb[1] + c[1]) * nb[2] + c[2];
          const Vec3 offset = cell ? Vec3(cell->H() * shift.cast<double>()) : Vec3::Zero();
          for (int s = count[nbin]; s < count[nbin + 1]; ++s) {
            const std::uint32_t j = sorted[s];
            if (j <= i) continue;
            const Vec3 r = particles.x[i] - particles.x[j] - offset;
            const double cut = particles.radius[i] + particles.radius[j] + skin;
            if (r.squaredNorm() >= cut * cut) continue;
            ParticlePair p;
            p.i = i;
            p.j = j;
            p.shift = shift;
            p.image = shift != Int3::Zero();
            const Int3 K = shift + particles.image[i] - particles.image[j];
            auto it = old.find(PairKey{i, j, K[0], K[1], K[2]});
            if (it != old.end()) {
              p.history = it->second;
              p.touching = true;
            }
            pairs.push_back(p);
          }
        }
  }
  // Deterministic order independent of the binning: by (i, j, shift).
  std::sort(pairs.begin(), pairs.end(), [](const ParticlePair& a, const ParticlePair& b) {
    if (a.i != b.i) return a.i < b.i;
    if (a.j != b.j) return a.j < b.j;
    return std::lexicographical_compare(a.shift.data(), a.shift.data() + 3, b.shift.data(),
                                        b.shift.data() + 3);
  });
  pairs_ = std::move(pairs);

  wall_pairs_.clear();
  if (walls) {
    const Vec3 lo = walls->lo(), hi = walls->hi();
    for (std::size_t ii = 0; ii < n; ++ii) {
      const std::uint32_t i = static_cast<std::uint32_t>(ii);
      const Vec3& x = particles.x[i];
      const double a = particles.radius[i];
      for (int d = 0; d < 3; ++d)
        FE2DEM_CHECK(x[d] > lo[d] - a && x[d] < hi[d] + a,
                     "particle " << i << " escaped the wall box along axis " << d << " at t = "
                                 << time << " s (x = " << x[d] << " m, box [" << lo[d] << ", "
                                 << hi[d] << "]); reduce the time step or the velocities");
      for (int w = 0; w < WallBox::n_walls; ++w) {
        if (walls->wall(w).distance(x) - a >= skin) continue;
        WallPair p;
        p.i = i;
        p.wall = w;
        auto it = old_wall.find(PairKey{i, 0, w, 0, 0});
        if (it != old_wall.end()) {
          p.history = it->second;
          p.touching = true;
        }
        wall_pairs_.push_back(p);
      }
    }
  }

  ref_.x_ref = particles.x;
  ref_.a_ref = particles.radius;
  if (cell) ref_.H_ref = cell->H();
  if (walls)
    for (int w = 0; w < WallBox::n_walls; ++w) ref_.wall_ref[w] = walls->wall(w).position;
}

void System::compute_forces() {
  Particles& P = particles;
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    P.f[i] = P.mass[i] * gravity - gamma_b * P.v[i];
    P.torque[i] = -gamma_br * P.radius[i] * P.radius[i] * P.omega[i];
  }
  const Mat3 H = cell ? cell->H() : Mat3::Zero();
  const Mat3 L = cell ? cell->L() : Mat3::Zero();
  const ContactSwitches on_particle(particle_law), on_wall(wall_law);

  for (ParticlePair& p : pairs_) {
    Vec3 r = P.x[p.i] - P.x[p.j];
    if (p.image) r -= H * p.shift.cast<double>();
    const double sum = P.radius[p.i] + P.radius[p.j];
    const double d2 = r.squaredNorm();
    if (d2 >= sum * sum) {
      p.release();
      continue;
    }
    const double d = std::sqrt(d2);
    ContactKinematics k;
    k.n = r / d;
    k.delta = sum - d;
    k.a_i = P.radius[p.i];
    k.a_j = P.radius[p.j];
    k.v_ij = P.v[p.i] - P.v[p.j];
    if (cell) k.v_ij += L * r;
    k.omega_i = P.omega[p.i];
    k.omega_j = P.omega[p.j];
    const ContactForce c = evaluate_contact<false>(particle_law, on_particle, k, dt, p.history);
    p.store(k.delta, c);
    P.f[p.i] += c.force;
    P.f[p.j] -= c.force;
    P.torque[p.i] += c.torque_i;
    P.torque[p.j] += c.torque_j;
  }

  if (walls) {
    for (int w = 0; w < WallBox::n_walls; ++w) walls->wall(w).force.setZero();
    for (WallPair& p : wall_pairs_) {
      Wall& wl = walls->wall(p.wall);
      const double delta = P.radius[p.i] - wl.distance(P.x[p.i]);
      if (delta <= 0) {
        p.release();
        continue;
      }
      ContactKinematics k;
      k.n = wl.inward_normal();
      k.delta = delta;
      k.a_i = P.radius[p.i];
      k.a_j = std::numeric_limits<double>::infinity();
      k.v_ij = P.v[p.i];
      k.v_ij[wl.axis] -= wl.velocity;
      k.omega_i = P.omega[p.i];
      k.omega_j = Vec3::Zero();
      const ContactForce c = evaluate_contact<true>(wall_law, on_wall, k, dt, p.history);
      p.store(delta, c);
      P.f[p.i] += c.force;
      P.torque[p.i] += c.torque_i;
      wl.force -= c.force;
    }
  }
}

void System::advance() {
  Particles& P = particles;
  const std::size_t n = P.size();
  const double h = 0.5 * dt;
  for (std::size_t i = 0; i < n; ++i) {
    P.v[i] += (h / P.mass[i]) * P.f[i];
    P.omega[i] += (h / P.inertia[i]) * P.torque[i];
  }
  if (cell) {
    const Mat3 L = cell->advance(time, dt, cell->needs_stress() ? stress() : Mat3::Zero());
    for (std::size_t i = 0; i < n; ++i) P.x[i] += dt * (P.v[i] + L * P.x[i]);
  } else {
    walls->advance(time, dt);
    for (std::size_t i = 0; i < n; ++i) P.x[i] += dt * P.v[i];
  }
  if (growing) {
    const double factor = std::exp(growth.rate * dt);
    for (std::size_t i = 0; i < n; ++i) P.set_radius(i, P.radius[i] * factor, density);
    if (growth.until_volume_fraction && volume_fraction() >= *growth.until_volume_fraction)
      growing = false;
  }
  time += dt;
  ++step;
  if (needs_rebuild()) rebuild_lists();
  compute_forces();
  for (std::size_t i = 0; i < n; ++i) {
    P.v[i] += (h / P.mass[i]) * P.f[i];
    P.omega[i] += (h / P.inertia[i]) * P.torque[i];
  }
}

void System::restore(std::vector<ParticlePair> pairs, std::vector<WallPair> wall_pairs,
                     ListState ref, std::int64_t n_rebuilds) {
  pairs_ = std::move(pairs);
  for (ParticlePair& p : pairs_) p.image = p.shift != Int3::Zero();
  wall_pairs_ = std::move(wall_pairs);
  ref_ = std::move(ref);
  n_rebuilds_ = n_rebuilds;
}

}  // namespace fe2dem
