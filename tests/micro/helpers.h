// Small systems built in code for the verification tests.
#pragma once
#include <cmath>
#include <numbers>
#include <random>

#include "micro/system.h"

namespace fe2dem::test {

/// Two particles on the x axis approaching each other with relative speed v_rel, in a
/// large wall box (walls far away).
inline System head_on(const ContactLaw& law, double a1, double a2, double v_rel, double density,
                      double dt) {
  System s;
  s.density = density;
  s.particle_law = law;
  s.wall_law = law;
  s.walls = WallBox(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const double gap = 0.1 * (a1 + a2);
  s.particles.add(Vec3(-0.5 * (a1 + a2 + gap), 0, 0), a1, density);
  s.particles.add(Vec3(0.5 * (a1 + a2 + gap), 0, 0), a2, density);
  // Equal and opposite momenta: the centre of mass is at rest.
  const double m1 = s.particles.mass[0], m2 = s.particles.mass[1];
  s.particles.v[0] = Vec3(v_rel * m2 / (m1 + m2), 0, 0);
  s.particles.v[1] = Vec3(-v_rel * m1 / (m1 + m2), 0, 0);
  s.dt = dt;
  s.skin = 0.2 * (a1 + a2);
  return s;
}

/// A random gas of n^3 spheres on a jittered lattice in a cubic periodic cell of side L.
inline System periodic_gas(int n, double L, double a_min, double a_max, double speed,
                           const ContactLaw& law, double density, double dt, unsigned seed) {
  System s;
  s.density = density;
  s.particle_law = law;
  s.wall_law = law;
  s.cell = PeriodicCell(Mat3(Vec3(L, L, L).asDiagonal()));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double h = L / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double a = a_min + (a_max - a_min) * u(rng);
        s.particles.add(Vec3((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h), a, density);
        s.particles.v.back() = speed * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
        s.particles.omega.back() = (speed / a) * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      }
  // Zero total momentum.
  Vec3 p = Vec3::Zero();
  double m = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    p += s.particles.mass[i] * s.particles.v[i];
    m += s.particles.mass[i];
  }
  for (auto& v : s.particles.v) v -= p / m;
  s.dt = dt;
  s.skin = 0.3 * a_min;
  return s;
}

inline double total_energy(const System& s) {
  double e = s.elastic_energy();
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    e += 0.5 * s.particles.mass[i] * s.particles.v[i].squaredNorm() +
         0.5 * s.particles.inertia[i] * s.particles.omega[i].squaredNorm();
  return e;
}

inline Vec3 total_momentum(const System& s) {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < s.particles.size(); ++i) p += s.particles.mass[i] * s.particles.v[i];
  return p;
}

}  // namespace fe2dem::test
