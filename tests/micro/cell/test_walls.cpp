// Walls: the prescribed sinusoid, the stress servo, and wall friction against the rigid-
// body result for a sphere sliding into rolling.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "micro/measurements.h"
#include "micro/system.h"

namespace fe2dem {
namespace {

TEST(Walls, SinusoidReachesAmplitudeAndReturns) {
  WallBox box(Vec3::Zero(), Vec3(0.1, 0.1, 0.1));
  WallMotion m;
  m.kind = WallMotion::Kind::Sinusoid;
  m.amplitude = 0.02;
  m.period = 1.0;
  box.wall(5).motion = m;
  box.begin_stage(0.0);
  const int n = 1000;
  const double dt = m.period / n;
  for (int k = 0; k < n / 2; ++k) box.advance(k * dt, dt);
  EXPECT_NEAR(box.wall(5).position, 0.1 - 0.02, 1e-15);
  // The wall velocity is the mean over the step: (d(T/2) - d(T/2 - dt)) / dt, inward.
  const auto d = [&](double t) { return 0.01 * (1 - std::cos(2 * std::numbers::pi * t)); };
  EXPECT_NEAR(box.wall(5).velocity, -(d(0.5) - d(0.5 - dt)) / dt, 1e-12);
  for (int k = n / 2; k < n; ++k) box.advance(k * dt, dt);
  EXPECT_NEAR(box.wall(5).position, 0.1, 1e-15);
  EXPECT_EQ(box.wall(4).position, 0.0);  // the bottom stays
}

// A column of particles between the bottom wall and a servo-controlled top wall.
TEST(Walls, ServoTopWallReachesTargetStress) {
  System s;
  s.density = 2000;
  s.particle_law.normal = {2e6, 1e7, 0, 0.1, 0.3};
  s.particle_law.sliding = {2e6, 0.2, 0.2, 0.3};
  s.wall_law = s.particle_law;
  s.gamma_b = 0.3;
  s.gamma_br = 0.3;
  const double a = 0.005;
  s.walls = WallBox(Vec3::Zero(), Vec3(6 * a, 6 * a, 6.6 * a));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) s.particles.add(Vec3(a + 2 * a * i, a + 2 * a * j, a * 1.05 + 2.2 * a * k), a, 2000);
  s.dt = 2e-6;
  s.skin = 0.2 * a;
  s.initialize();
  std::array<WallMotion, 6> motion{};
  motion[5].kind = WallMotion::Kind::Servo;
  motion[5].stress = 2e5;
  motion[5].rate = 2.0;
  s.begin_stage(Growth{}, &motion, nullptr);
  for (int k = 0; k < 150000; ++k) s.advance();
  const Measurement m = measure(s);
  EXPECT_NEAR(m.wall_stress[5] / 2e5, 1.0, 0.01);
  // No gravity: the bottom carries the same force on the same area.
  EXPECT_NEAR(m.wall_stress[4] / m.wall_stress[5], 1.0, 0.01);
  EXPECT_LT(m.kinetic_energy, 1e-6 * m.elastic_energy);
}

// A sphere on the bottom wall with gravity, launched sliding without spin: Coulomb
// friction decelerates it at mu g until it rolls without slip at 5/7 of its speed.
TEST(Walls, WallFrictionTurnsSlidingIntoRollingAtFiveSevenths) {
  System s;
  s.density = 2000;
  s.particle_law.normal.k1 = s.particle_law.normal.k2_max = 1e6;
  s.particle_law.normal.gamma = 0.5;
  s.wall_law = s.particle_law;
  const double mu = 0.3;
  s.wall_law.sliding = {1e6, mu, mu, 0.0};
  s.gravity = Vec3(0, 0, -9.81);
  const double a = 0.004;
  s.walls = WallBox(Vec3::Zero(), Vec3(10, 0.1, 0.1));
  s.particles.add(Vec3(0.01, 0.05, a), a, 2000);
  const double m = s.particles.mass[0];
  s.particles.x[0][2] = a - m * 9.81 / 1e6;  // resting overlap
  s.dt = 1e-6;
  s.skin = 0.5 * a;
  s.initialize();
  for (int k = 0; k < 20000; ++k) s.advance();  // settle
  const double v0 = 0.5;
  s.particles.v[0] = Vec3(v0, 0, 0);
  s.particles.omega[0].setZero();
  const double t_slip = 2 * v0 / (7 * mu * 9.81);
  const int n_half = static_cast<int>(0.5 * t_slip / s.dt);
  for (int k = 0; k < n_half; ++k) s.advance();
  const double v_half = s.particles.v[0][0];
  EXPECT_NEAR((v0 - v_half) / (mu * 9.81 * n_half * s.dt), 1.0, 0.01);
  for (int k = 0; k < 2 * n_half; ++k) s.advance();
  EXPECT_NEAR(s.particles.v[0][0] / (5.0 / 7.0 * v0), 1.0, 0.01);
  EXPECT_NEAR(s.particles.omega[0][1] * (a - s.wall_pairs()[0].delta) / s.particles.v[0][0], 1.0, 0.01);
}

}  // namespace
}  // namespace fe2dem
