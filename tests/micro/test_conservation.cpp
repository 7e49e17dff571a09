// Integrator checks on a dense random periodic gas: energy without dissipation (bounded
// drift, second-order in dt) and momentum with every law switched on (round-off).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/micro/helpers.h"

namespace fe2dem {
namespace {

ContactLaw elastic_law() {
  ContactLaw law;
  law.normal.k1 = law.normal.k2_max = 1e6;
  return law;
}

// Largest relative deviation of the total energy over n_steps.
double energy_error(double dt, long n_steps) {
  System s = test::periodic_gas(5, 0.04, 0.0025, 0.0038, 1.0, elastic_law(), 2000, dt, 7);
  s.initialize();
  const double e0 = test::total_energy(s);
  double worst = 0;
  for (long k = 0; k < n_steps; ++k) {
    s.advance();
    worst = std::max(worst, std::abs(test::total_energy(s) - e0) / e0);
  }
  return worst;
}

// Shortest contact duration of the gas: pi sqrt(m_min / (2 k)).
double contact_time() {
  const double m = 2000 * 4.0 / 3.0 * M_PI * std::pow(0.0025, 3);
  return M_PI * std::sqrt(0.5 * m / 1e6);
}

TEST(Conservation, EnergyDriftWithoutDampingOver1e5Steps) {
  const double dt = contact_time() / 50;
  const double err = energy_error(dt, 100000);
  // Velocity Verlet keeps the energy error bounded (no secular drift): with 50 steps per
  // contact (about 1600 collisions here) the worst deviation stays below 2.5e-4 of the
  // total (measured 6.4e-5; 4.1e-4 with 25 steps per contact).
  EXPECT_LT(err, 2.5e-4);
}

TEST(Conservation, EnergyErrorIsSecondOrderInDt) {
  const double dt = contact_time() / 25;
  const double e1 = energy_error(dt, 4000);
  const double e2 = energy_error(dt / 2, 8000);
  const double order = std::log2(e1 / e2);
  EXPECT_GT(order, 1.6) << e1 << " " << e2;
  EXPECT_LT(order, 2.6) << e1 << " " << e2;
}

TEST(Conservation, MomentumWithAllLawsToRoundOff) {
  ContactLaw law;
  law.normal = {2e5, 1e6, 2e5, 0.1, 0.05};
  law.sliding = {2e5, 0.3, 0.2, 0.1};
  law.rolling = {2e4, 0.05, 0.05, 0.01};
  law.torsion = {2e4, 0.05, 0.05, 0.01};
  System s = test::periodic_gas(5, 0.04, 0.0025, 0.0038, 1.0, law, 2000, contact_time() / 50, 3);
  s.initialize();
  double scale = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    scale += s.particles.mass[i] * s.particles.v[i].norm();
  int contacts_seen = 0;
  for (int k = 0; k < 20000; ++k) {
    s.advance();
    for (const auto& p : s.pairs()) contacts_seen += p.touching;
  }
  EXPECT_GT(contacts_seen, 1000);
  EXPECT_LT(test::total_momentum(s).norm(), 1e-13 * scale);
}

}  // namespace
}  // namespace fe2dem
