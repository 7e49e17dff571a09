// The Maxwell mastic against its closed forms: constant overlap rate and relaxation at
// fixed overlap; its part of a contact's normal force; the Arrhenius shift.
#include "micro/contact/mastic.h"

#include <gtest/gtest.h>

#include <cmath>

#include "micro/contact/contact_law.h"

namespace fe2dem {
namespace {

TEST(Mastic, ConstantRateThenRelaxationFollowTheClosedForms) {
  const MasticParams p{3e6, 2e-3};
  MasticHistory h;
  const double rate = 0.05, dt = 1e-5;
  // Loading at a constant overlap rate: f(t) = k tau rate (1 - e^{-t/tau}), exact per step.
  for (int i = 1; i <= 600; ++i) {
    const double f = maxwell_force(p, rate, dt, h);
    const double t = i * dt;
    EXPECT_NEAR(f, p.k * p.tau * rate * (1 - std::exp(-t / p.tau)), 1e-9 * p.k * p.tau * rate);
  }
  // Held: f(t) = f0 e^{-t/tau}.
  const double f0 = h.force;
  for (int i = 1; i <= 600; ++i) {
    const double f = maxwell_force(p, 0.0, dt, h);
    EXPECT_NEAR(f, f0 * std::exp(-i * dt / p.tau), 1e-12 * f0);
  }
  // A time step of any size keeps the constant-rate limit k tau rate.
  MasticHistory g;
  for (int i = 0; i < 5; ++i) maxwell_force(p, rate, 10 * p.tau, g);
  EXPECT_NEAR(g.force, p.k * p.tau * rate, 1e-12 * p.k * p.tau * rate);
}

TEST(Mastic, AddsToTheNormalForceOfAContactAndStoresItsSpringEnergy) {
  ContactLaw law;
  law.normal.k1 = law.normal.k2_max = 1e6;  // linear spring, no dashpot
  ContactKinematics k;
  k.n = Vec3(0, 0, 1);
  k.delta = 1e-5;
  k.a_i = k.a_j = 2e-3;
  k.v_ij = Vec3(0, 0, -0.01);  // approaching: d(delta)/dt = 0.01
  ContactHistory h;
  const ContactForce without = evaluate_contact(law, k, 1e-4, h);
  EXPECT_DOUBLE_EQ(without.fn, 10.0);
  law.mastic = {2e6, 1e-4};
  ContactHistory hm;
  const ContactForce with = evaluate_contact(law, k, 1e-4, hm);
  const double fm = 2e6 * 1e-4 * 0.01 * (1 - std::exp(-1.0));
  EXPECT_NEAR(with.fn, 10.0 + fm, 1e-12);
  EXPECT_NEAR(with.force.z(), 10.0 + fm, 1e-12);
  EXPECT_NEAR(contact_energy(law, hm, k.delta, k.a_i, k.a_j),
              0.5 * 1e6 * 1e-10 + 0.5 * fm * fm / 2e6, 1e-15);
}

TEST(Mastic, ArrheniusShiftIsOneAtTheReferenceAndFallsWithTemperature) {
  EXPECT_DOUBLE_EQ(arrhenius_shift(293.15, 293.15, 1e5), 1.0);
  // ln a_T = Ea/R (1/T - 1/Tref): 100 kJ/mol from 20 to 40 C.
  const double lna = 1e5 / 8.314462618 * (1 / 313.15 - 1 / 293.15);
  EXPECT_NEAR(std::log(arrhenius_shift(313.15, 293.15, 1e5)), lna, 1e-12);
  EXPECT_LT(arrhenius_shift(313.15, 293.15, 1e5), 0.1);
  EXPECT_GT(arrhenius_shift(273.15, 293.15, 1e5), 10.0);
}

}  // namespace
}  // namespace fe2dem
