// The deformable periodic cell: affine streaming of a contact-free gas, the stress of a
// regular lattice under imposed strain against the analytic value, and mixed control.
#include <gtest/gtest.h>

#include <cmath>

#include "micro/measurements.h"
#include "tests/micro/helpers.h"

namespace fe2dem {
namespace {

TEST(PeriodicCell, ContactFreeGasMovesAffinelyWithH) {
  ContactLaw law;
  law.normal.k1 = law.normal.k2_max = 1e6;
  System s = test::periodic_gas(4, 0.1, 0.001, 0.002, 0.0, law, 2000, 1e-5, 5);
  for (auto& w : s.particles.omega) w.setZero();
  s.initialize();
  std::vector<Vec3> x0 = s.particles.x;
  const Mat3 H0 = s.cell->H();
  CellControl c;
  c.velocity_gradient << 0.5, 2.0, 0.0, 0.0, -0.3, 0.0, 0.4, 0.0, 0.2;  // shear + stretch
  s.begin_stage(Growth{}, nullptr, &c);
  for (int k = 0; k < 20000; ++k) s.advance();
  const Mat3 F = s.cell->H() * H0.inverse();
  EXPECT_GT((F - Mat3::Identity()).norm(), 0.3);  // a large deformation
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const Vec3 unwrapped = s.particles.x[i] + s.cell->H() * s.particles.image[i].cast<double>();
    EXPECT_NEAR((unwrapped - F * x0[i]).norm(), 0.0, 1e-12) << i;
    EXPECT_EQ(s.particles.v[i].norm(), 0.0);
  }
}

// n^3 equal spheres of radius a on a simple cubic lattice of spacing 2a (just touching).
System lattice(int n, double a, double k, double gamma) {
  System s;
  s.density = 2000;
  s.particle_law.normal.k1 = s.particle_law.normal.k2_max = k;
  s.particle_law.normal.gamma = gamma;
  s.wall_law = s.particle_law;
  const double L = 2 * a * n;
  s.cell = PeriodicCell(Mat3(Vec3(L, L, L).asDiagonal()));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l) s.particles.add(2 * a * Vec3(i + 0.5, j + 0.5, l + 0.5), a, 2000);
  s.dt = 0.02 * M_PI * std::sqrt(0.5 * s.particles.mass[0] / k);
  s.skin = 0.2 * a;
  return s;
}

void run_stage(System& s, const CellControl& c, int steps) {
  s.begin_stage(Growth{}, nullptr, &c);
  for (int k = 0; k < steps; ++k) s.advance();
}

TEST(PeriodicCell, LatticeStressUnderUniaxialAndIsotropicStrain) {
  const double a = 0.005, k = 1e6, eps = 0.01;
  for (bool isotropic : {false, true}) {
    System s = lattice(4, a, k, 0.0);
    s.initialize();
    CellControl c;
    c.target_F = isotropic ? Mat3((1 - eps) * Mat3::Identity())
                           : Mat3(Vec3(1, 1, 1 - eps).asDiagonal());
    c.duration = 2000 * s.dt;
    run_stage(s, c, 2000);
    run_stage(s, CellControl{}, 10);  // hold: L = 0, no streaming term in the stress
    const Mat3 sigma = measure(s).stress;
    // Each contact: f = k delta along a lattice axis, branch = spacing; per particle one
    // contact per axis, volume per particle s_x s_y s_z: sigma_zz = -k delta_z / (s_x s_y).
    const double sz = 2 * a * (1 - eps), sx = isotropic ? sz : 2 * a;
    const double delta_z = 2 * a - sz;
    EXPECT_NEAR(sigma(2, 2) / (-k * delta_z / (sx * sx)), 1.0, 1e-9);
    const double expected_xx = isotropic ? -k * (2 * a - sx) / (sx * sz) : 0.0;
    EXPECT_NEAR(sigma(0, 0), expected_xx, 1e-9 * std::abs(sigma(2, 2)));
    EXPECT_NEAR(sigma(0, 1), 0.0, 1e-9 * std::abs(sigma(2, 2)));
  }
}

TEST(PeriodicCell, MixedControlHoldsLateralStress) {
  const double a = 0.005, k = 1e6, eps = 0.02, P = 2e3;
  System s = lattice(4, a, k, 0.05);
  s.gamma_b = 0.05;
  s.initialize();
  CellControl c;
  c.target_F = Mat3(Vec3(1, 1, 1 - eps).asDiagonal());
  c.duration = 40000 * s.dt;
  c.servo[0][0] = c.servo[1][1] = true;
  c.target_stress(0, 0) = c.target_stress(1, 1) = -P;
  c.servo_rate = 0.5;
  c.stress_scale = P;
  run_stage(s, c, 40000);
  CellControl hold = c;
  hold.target_F.reset();
  run_stage(s, hold, 20000);
  const Mat3 sigma = measure(s).stress;
  EXPECT_NEAR(sigma(0, 0) / -P, 1.0, 0.02);
  EXPECT_NEAR(sigma(1, 1) / -P, 1.0, 0.02);
  // Vertical stress from the lateral spacing the servo found.
  const double sx = s.cell->H()(0, 0) / 4, sz = s.cell->H()(2, 2) / 4;
  EXPECT_NEAR(sz, 2 * a * (1 - eps), 1e-12);
  EXPECT_NEAR(sigma(2, 2) / (-k * (2 * a - sz) / (sx * sx)), 1.0, 0.01);
}

}  // namespace
}  // namespace fe2dem

namespace fe2dem {
namespace {

// A periodic chain of three touching spheres along x (every contact persists: the cell is
// a little shorter than the chain), with relative tangential motion, carried by a common
// velocity across the boundaries (so the chain is wrapped and the list rebuilt many
// times), against the same chain at rest: the tangential springs - the contacts'
// history - must evolve identically (Galilean invariance).
TEST(PeriodicCell, ContactHistorySurvivesRebuildsAndWrapping) {
  const double a = 0.004, overlap = 2e-6;
  const auto run = [&](const Vec3& drift, int* rebuilds, int* wraps) {
    System s;
    s.density = 2000;
    s.particle_law.normal.k1 = s.particle_law.normal.k2_max = 1e6;
    s.particle_law.sliding = {2e5, 10.0, 10.0, 0.0};  // always sticks
    s.wall_law = s.particle_law;
    const double Lx = 3 * (2 * a - overlap), L = 0.05;
    s.cell = PeriodicCell(Mat3(Vec3(Lx, L, L).asDiagonal()));
    for (int k = 0; k < 3; ++k) s.particles.add(Vec3((k + 0.5) * Lx / 3, 0.5 * L, 0.5 * L), a, 2000);
    s.particles.v[0] = drift + Vec3(0, 0.01, 0);
    s.particles.v[1] = drift + Vec3(0, -0.01, 0.005);
    s.particles.v[2] = drift + Vec3(0, 0.0, -0.005);
    s.dt = 1e-6;
    s.skin = 0.05 * a;
    s.initialize();
    std::vector<std::array<Vec3, 3>> springs;  // by pair (0,1), (0,2), (1,2)
    for (int k = 0; k < 3000; ++k) {
      s.advance();
      std::array<Vec3, 3> now{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
      for (const auto& p : s.pairs()) {
        EXPECT_TRUE(p.touching) << "step " << k;
        now[p.i + p.j - 1] = p.history.sliding.spring;
      }
      springs.push_back(now);
    }
    *rebuilds = static_cast<int>(s.n_rebuilds());
    *wraps = 0;
    for (const auto& im : s.particles.image) *wraps += im.cwiseAbs().sum();
    return springs;
  };
  int r_rest = 0, r_moving = 0, w_rest = 0, w_moving = 0;
  const auto rest = run(Vec3::Zero(), &r_rest, &w_rest);
  const auto moving = run(Vec3(20.0, 15.0, 10.0), &r_moving, &w_moving);
  EXPECT_GT(r_moving, 100);
  EXPECT_GT(w_moving, 5);  // image crossings of the three particles
  ASSERT_EQ(rest.size(), moving.size());
  double scale = 0;
  for (const auto& a3 : rest)
    for (const Vec3& v : a3) scale = std::max(scale, v.norm());
  EXPECT_GT(scale, 1e-7);
  for (std::size_t k = 0; k < rest.size(); ++k)
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR((rest[k][c] - moving[k][c]).norm(), 0.0, 1e-6 * scale) << "step " << k << " pair " << c;
}

}  // namespace
}  // namespace fe2dem
