// SPDX-License-Identifier: MIT
#include "micro/measurements.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>
#include <limits>

#include "micro/system.h"

namespace fe2dem {

double sphere_volume_below(double z, double a, double h) {
  const double t = std::clamp(h - (z - a), 0.0, 2.0 * a);  // cap height
  return std::numbers::pi * t * t * (3.0 * a - t) / 3.0;
}

Measurement measure(const System& s) {
  const Particles& P = s.particles;
  const std::size_t n = P.size();
  Measurement m;
  m.time = s.time;
  double mass = 0;
  m.kinetic_energy = s.kinetic_energy();
  for (std::size_t i = 0; i < n; ++i) {
    m.centre_of_mass += P.mass[i] * P.x[i];
    m.momentum += P.mass[i] * P.v[i];
    mass += P.mass[i];
  }
  m.centre_of_mass /= mass;
  m.elastic_energy = s.elastic_energy();
  m.energy_ratio = m.elastic_energy > 0 ? m.kinetic_energy / m.elastic_energy
                                        : std::numeric_limits<double>::infinity();
  int stone = 0;
  std::vector<int> per(n, 0);
  for (const ParticlePair& p : s.pairs()) {
    if (!p.touching) continue;
    ++m.contacts_particle;
    ++per[p.i];
    ++per[p.j];
    const double dstar = s.particle_law.normal.delta_star(P.radius[p.i], P.radius[p.j]);
    if (p.delta >= dstar) ++stone;
  }
  for (const WallPair& p : s.wall_pairs())
    if (p.touching) {
      ++m.contacts_wall;
      ++per[p.i];
    }
  {
    long long sum = 0, n0 = 0, n1 = 0;
    for (int c : per) {
      sum += c;
      n0 += c == 0;
      n1 += c == 1;
    }
    const long long kept = static_cast<long long>(n) - n0 - n1;
    m.coordination_nonrattler = kept > 0 ? double(sum - n1) / double(kept) : 0.0;
  }
  m.coordination = (2.0 * m.contacts_particle + m.contacts_wall) / static_cast<double>(n);
  m.contacts_per_particle = (m.contacts_particle + m.contacts_wall) / static_cast<double>(n);
  m.stone_fraction = m.contacts_particle > 0 ? stone / static_cast<double>(m.contacts_particle) : 0;
  m.volume = s.volume();
  const double solid = P.solid_volume();
  m.volume_fraction = solid / m.volume;
  m.stress = s.stress();
  m.pressure = -m.stress.trace() / 3.0;
  const Mat3 sym = 0.5 * (m.stress + m.stress.transpose());
  const Mat3 dev = sym - (sym.trace() / 3.0) * Mat3::Identity();
  m.deviatoric = std::sqrt(1.5 * dev.squaredNorm());
  if (s.walls) {
    double sum = 0;
    for (int w = 0; w < WallBox::n_walls; ++w) {
      m.wall_stress[w] = s.walls->normal_stress(w);
      m.wall_position[w] = s.walls->wall(w).position;
      sum += m.wall_stress[w];
    }
    m.mean_wall_stress = sum / WallBox::n_walls;
    const Vec3 lo = s.walls->lo(), hi = s.walls->hi();
    const double mid = 0.5 * (lo[2] + hi[2]);
    double below = 0;
    for (std::size_t i = 0; i < n; ++i) below += sphere_volume_below(P.x[i][2], P.radius[i], mid);
    const double half = 0.5 * m.volume;
    m.volume_fraction_bottom_half = below / half;
    m.volume_fraction_top_half = (solid - below) / half;
  }
  return m;
}

// ---- System's measurements of its own state ----

double System::boundary_pressure() const {
  if (cell) return -stress().trace() / 3.0;
  double sum = 0;
  for (int w = 0; w < WallBox::n_walls; ++w) sum += walls->normal_stress(w);
  return sum / WallBox::n_walls;
}

Mat3 System::contact_stress() const {
  // sigma = (1/V) sum over contacts of f (x) (x_contact - x_centre), summed over both
  // particles of a pair: -f_ij (x) r_ij; against a wall the contact point is on the plane.
  Mat3 sum = Mat3::Zero();
  for (const ParticlePair& p : lists_.pairs())
    if (p.touching) sum -= p.force * branch(p).transpose();
  if (walls)
    for (const WallPair& p : lists_.wall_pairs())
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
  for (const ParticlePair& p : lists_.pairs()) {
    if (!p.touching) continue;
    const Vec3 r = branch(p);
    const Vec3 n = r.normalized();
    const ContactLevers a = contact_levers<false>(P.radius[p.i], P.radius[p.j], p.delta);
    const Vec3 v_c = contact_point_velocity(P.v[p.i] - P.v[p.j] + L * r, P.omega[p.i], P.omega[p.j], a, n);
    power -= p.force.dot(v_c);
  }
  return power;
}

double System::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    e += 0.5 * particles.mass[i] * particles.v[i].squaredNorm() +
         0.5 * particles.inertia[i] * particles.omega[i].squaredNorm();
  return e;
}

double System::elastic_energy() const {
  double e = 0;
  const auto& a = particles.radius;
  for (const ParticlePair& p : lists_.pairs())
    if (p.touching) e += contact_energy(particle_law, p.history, p.delta, a[p.i], a[p.j]);
  for (const WallPair& p : lists_.wall_pairs())
    if (p.touching)
      e += contact_energy(wall_law, p.history, p.delta, a[p.i], std::numeric_limits<double>::infinity());
  return e;
}

double System::shortest_contact_duration() const {
  double m_min = std::numeric_limits<double>::infinity();
  for (double m : particles.mass) m_min = std::min(m_min, m);
  const auto k_of = [](const ContactLaw& law) {
    // The steepest slope of the normal law (k2*, or kc on the adhesive branch) with the
    // mastic's Maxwell spring in parallel (its stiffness at times short against tau), and
    // the tangential spring: a solid sphere's tangential oscillation is sqrt(7/2) times
    // faster than a normal one of the same stiffness.
    const double k_normal = std::max({law.normal.k1, law.normal.k2_max, law.normal.kc});
    return std::max(k_normal + (law.mastic.active() ? law.mastic.k : 0.0), 3.5 * law.sliding.k);
  };
  double tc = std::numbers::pi * std::sqrt(0.5 * m_min / k_of(particle_law));
  if (walls) tc = std::min(tc, std::numbers::pi * std::sqrt(m_min / k_of(wall_law)));
  return tc;
}

}  // namespace fe2dem
