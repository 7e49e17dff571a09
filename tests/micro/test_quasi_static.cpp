// The quasi-static criteria as defined (micro/quasi_static.h) on arrangements whose values
// follow by hand, and FIRE against the closed-form equilibrium of a lattice.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "micro/quasi_static.h"
#include "micro/system.h"

namespace fe2dem {
namespace {

ContactLaw linear_law(double k) {
  ContactLaw law;
  law.normal.k1 = law.normal.k2_max = k;
  return law;
}

// Three equal spheres on the x axis, each pair overlapping by delta, far from the walls.
System chain(double a, double delta, double k) {
  System s;
  s.density = 2000;
  s.particle_law = s.wall_law = linear_law(k);
  s.walls = WallBox(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  for (int i = -1; i <= 1; ++i) s.particles.add(Vec3(i * (2 * a - delta), 0, 0), a, s.density);
  s.dt = 1e-6;
  s.skin = 0.2 * a;
  s.initialize();
  return s;
}

// n^3 equal spheres on a simple cubic lattice of spacing 2a - delta in a periodic cell.
System compressed_lattice(int n, double a, double delta, double k) {
  System s;
  s.density = 2000;
  s.particle_law = s.wall_law = linear_law(k);
  const double h = 2 * a - delta, L = n * h;
  s.cell = PeriodicCell(Mat3(Vec3(L, L, L).asDiagonal()));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l) s.particles.add(h * Vec3(i + 0.5, j + 0.5, l + 0.5), a, s.density);
  s.dt = 0.02 * M_PI * std::sqrt(0.5 * s.particles.mass[0] / k);
  s.skin = 0.2 * a;
  return s;
}

// A face-centred cubic lattice of n^3 unit cells, nearest neighbours at d = 2a - delta
// (12 contacts per sphere: rigid without friction).
System compressed_fcc(int n, double a, double delta, double k) {
  System s;
  s.density = 2000;
  s.particle_law = s.wall_law = linear_law(k);
  const double d = 2 * a - delta, c = std::sqrt(2.0) * d, L = n * c;
  s.cell = PeriodicCell(Mat3(Vec3(L, L, L).asDiagonal()));
  const Vec3 basis[4] = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l)
        for (const Vec3& b : basis) s.particles.add(c * (Vec3(i + 0.25, j + 0.25, l + 0.25) + b), a, s.density);
  s.dt = 0.02 * M_PI * std::sqrt(0.5 * s.particles.mass[0] / k);
  s.skin = 0.2 * a;
  return s;
}

TEST(QuasiStatic, UnbalancedForceOfHandBuiltArrangements) {
  const double a = 0.01, delta = 1e-4, k = 1e5;
  // Chain: both contacts carry k delta; the middle sphere is balanced, each end carries
  // k delta unbalanced -> mean resultant 2 k delta / 3 over mean contact force k delta.
  System c = chain(a, delta, k);
  EXPECT_NEAR(unbalanced_force_ratio(c), 2.0 / 3.0, 1e-12);
  // A uniformly compressed lattice is in equilibrium: every sphere balanced.
  System l = compressed_lattice(4, a, delta, k);
  l.initialize();
  int touching = 0;
  for (const ParticlePair& p : l.pairs()) touching += p.touching;
  ASSERT_EQ(touching, 3 * 64);
  EXPECT_LT(unbalanced_force_ratio(l), 1e-12);
  // Gravity is a load (background damping is not):
  System g = chain(a, delta, k);
  g.gravity = Vec3(0, 0, -9.81);
  const double m = g.particles.mass[0], f = k * delta;
  // Now the ends carry (k delta, m g) and the middle (0, m g).
  const double expected = (2 * std::hypot(f, m * 9.81) + m * 9.81) / 3 / f;
  EXPECT_NEAR(unbalanced_force_ratio(g), expected, 1e-12);
}

TEST(QuasiStatic, EnergyRatioIsKineticOverContactEnergy) {
  const double a = 0.01, delta = 1e-4, k = 1e5;
  System c = chain(a, delta, k);
  c.particles.v[0] = Vec3(0.1, 0, 0);
  c.particles.omega[2] = Vec3(0, 0, 3.0);
  const double kinetic = 0.5 * c.particles.mass[0] * 0.01 + 0.5 * c.particles.inertia[2] * 9.0;
  const double elastic = 2 * 0.5 * k * delta * delta;
  EXPECT_NEAR(kinetic_elastic_ratio(c) / (kinetic / elastic), 1.0, 1e-12);
}

TEST(QuasiStatic, FireRelaxesAPerturbedLatticeToItsClosedFormStressFaster) {
  const double a = 0.005, delta = 5e-5, k = 1e6;
  const auto perturbed = [&] {
    System s = compressed_fcc(3, a, delta, k);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (Vec3& x : s.particles.x) x += 0.3 * delta * Vec3(u(rng), u(rng), u(rng));
    s.gamma_b = 1e-4 * std::sqrt(k * s.particles.mass[0]);  // light damping
    s.initialize();
    return s;
  };
  QuasiStaticRule rule;
  rule.criterion = QuasiStaticRule::Criterion::UnbalancedForce;
  rule.tolerance = 1e-6;
  rule.window = 20;
  rule.max_steps = 20000;
  System plain = perturbed(), fire = perturbed();
  const HoldRecord r_plain = hold_until_static(plain, rule);
  rule.relaxation = QuasiStaticRule::Relaxation::Fire;
  const double dt = fire.dt;
  const HoldRecord r_fire = hold_until_static(fire, rule);
  EXPECT_EQ(fire.dt, dt);  // restored
  int touching = 0;
  for (const ParticlePair& p : fire.pairs()) touching += p.touching;
  EXPECT_EQ(touching, 6 * 108);

  ASSERT_TRUE(r_fire.converged);
  EXPECT_LE(r_fire.measure, 1e-6);
  // sigma = -(1/V) sum_c f_c d n n: 6 contacts per sphere (counted once), <n_i n_i> = 1/3,
  // V = c^3 / 4 per sphere with c = sqrt(2) d: sigma_ii = -2 sqrt(2) k delta / d^2.
  const double d = 2 * a - delta, expected = -2 * std::sqrt(2.0) * k * delta / (d * d);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(fire.stress()(i, i) / expected, 1.0, 1e-5) << i;
  // FIRE: 200 steps. The lightly damped dynamics do not get there in 100 times as many.
  EXPECT_LE(r_fire.steps, 2000);
  EXPECT_FALSE(r_plain.converged) << "plain dynamics converged in " << r_plain.steps << " steps";
}

}  // namespace
}  // namespace fe2dem
