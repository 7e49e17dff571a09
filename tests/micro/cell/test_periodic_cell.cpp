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
