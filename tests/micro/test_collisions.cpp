// Two-particle (and particle-wall) head-on collisions against the closed forms of the
// linear spring-dashpot, the constant-k2 plastic law and Luding's variable k2.
// Tolerance: the time step is tc/2000, so the contact duration is resolved to one step
// (5e-4 relative) and the restitution coefficient to 2e-3 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "micro/system.h"
#include "tests/micro/helpers.h"

namespace fe2dem {
namespace {

struct Outcome {
  double restitution = 0;
  double duration = 0;
  double delta_max = 0;
};

Outcome collide(System s) {
  s.initialize();
  const double v0 = s.particles.v[0][0] - s.particles.v[1][0];
  int touching_steps = 0;
  double dmax = 0;
  for (int step = 0; step < 1000000; ++step) {
    s.advance();
    bool touching = false;
    for (const auto& p : s.pairs())
      if (p.touching) {
        touching = true;
        dmax = std::max(dmax, p.history.normal.delta_max);
      }
    if (touching) ++touching_steps;
    if (!touching && touching_steps > 0) break;
  }
  const double v1 = s.particles.v[0][0] - s.particles.v[1][0];
  return {-v1 / v0, touching_steps * s.dt, dmax};
}

constexpr double a1 = 0.004, a2 = 0.003, rho = 2000;
double reduced_mass() {
  const double m1 = rho * 4.0 / 3.0 * std::numbers::pi * a1 * a1 * a1;
  const double m2 = rho * 4.0 / 3.0 * std::numbers::pi * a2 * a2 * a2;
  return m1 * m2 / (m1 + m2);
}

TEST(Collision, LinearSpringDashpotRestitutionAndDuration) {
  ContactLaw law;
  law.normal.k1 = law.normal.k2_max = 1e7;
  law.normal.gamma = 0.3;
  const double mij = reduced_mass();
  const double eta = law.normal.gamma / (2 * mij);
  const double omega = std::sqrt(law.normal.k1 / mij - eta * eta);
  const double tc = std::numbers::pi / omega;
  const Outcome o = collide(test::head_on(law, a1, a2, 1.0, rho, tc / 2000));
  EXPECT_NEAR(o.duration / tc, 1.0, 1e-3);
  EXPECT_NEAR(o.restitution / std::exp(-eta * tc), 1.0, 2e-3);
  EXPECT_LT(o.restitution, 0.99);  // the dashpot did dissipate
}

TEST(Collision, PlasticConstantK2RestitutionIsSqrtK1OverK2) {
  ContactLaw law;
  law.normal.k1 = 2e6;
  law.normal.k2_max = 1e7;
  law.normal.constant_k2 = true;
  const double tc1 = std::numbers::pi * std::sqrt(reduced_mass() / law.normal.k1);
  const Outcome o = collide(test::head_on(law, a1, a2, 1.0, rho, tc1 / 2000));
  EXPECT_NEAR(o.restitution / std::sqrt(0.2), 1.0, 2e-3);
  // A quarter period along k1 up to delta_max, a quarter period along k2 down to the
  // plastic overlap delta_0 = delta_max (1 - k1/k2), then force-free separation over
  // delta_0 at the rebound speed e v.
  const double mij = reduced_mass();
  const double tc2 = std::numbers::pi * std::sqrt(mij / law.normal.k2_max);
  const double free_flight = std::sqrt(mij / law.normal.k1) * (1 - 0.2) / std::sqrt(0.2);
  EXPECT_NEAR(o.duration / (0.5 * tc1 + 0.5 * tc2 + free_flight), 1.0, 2e-3);
}

TEST(Collision, LudingVariableK2RestitutionFollowsDeltaMax) {
  ContactLaw law;
  law.normal.k1 = 2e6;
  law.normal.k2_max = 1e7;
  law.normal.phi = 0.1;
  const double mij = reduced_mass();
  const double dstar = law.normal.delta_star(a1, a2);
  for (double fraction : {0.2, 0.5, 0.8}) {
    // 1/2 m v^2 = 1/2 k1 delta_max^2 sets the speed for delta_max = fraction delta*.
    const double v = fraction * dstar * std::sqrt(law.normal.k1 / mij);
    const double tc1 = std::numbers::pi * std::sqrt(mij / law.normal.k1);
    const Outcome o = collide(test::head_on(law, a1, a2, v, rho, tc1 / 2000));
    const double k2 = law.normal.k1 + (law.normal.k2_max - law.normal.k1) * fraction;
    EXPECT_NEAR(o.delta_max / (fraction * dstar), 1.0, 2e-3) << fraction;
    EXPECT_NEAR(o.restitution / std::sqrt(law.normal.k1 / k2), 1.0, 2e-3) << fraction;
  }
}

TEST(Collision, ParticleWallLinearRestitution) {
  ContactLaw law;
  law.normal.k1 = law.normal.k2_max = 1e7;
  law.normal.gamma = 0.5;
  System s;
  s.density = rho;
  s.particle_law = s.wall_law = law;
  s.walls = WallBox(Vec3(0, 0, 0), Vec3(1, 1, 1));
  s.particles.add(Vec3(0.5, 0.5, a1 * 1.05), a1, rho);
  s.particles.v[0] = Vec3(0, 0, -1.0);
  const double m = s.particles.mass[0];
  const double eta = law.normal.gamma / (2 * m);
  const double tc = std::numbers::pi / std::sqrt(law.normal.k1 / m - eta * eta);
  s.dt = tc / 2000;
  s.skin = 0.5 * a1;
  s.initialize();
  int touching_steps = 0;
  for (int step = 0; step < 100000; ++step) {
    s.advance();
    const bool touching = !s.wall_pairs().empty() && s.wall_pairs()[0].touching;
    if (touching) ++touching_steps;
    if (!touching && touching_steps > 0) break;
  }
  EXPECT_NEAR(s.particles.v[0][2] / std::exp(-eta * tc), 1.0, 2e-3);
  EXPECT_NEAR(touching_steps * s.dt / tc, 1.0, 1e-3);
}

}  // namespace
}  // namespace fe2dem
