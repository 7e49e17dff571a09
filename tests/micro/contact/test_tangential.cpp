// The tangential routine: Coulomb stick/slip with mu_s and mu_d, the spring kept in its
// subspace, and the rolling/torsion torque caps (Luding 2008).
#include "micro/contact/tangential.h"

#include <gtest/gtest.h>

#include <cmath>

#include "micro/contact/contact_law.h"

namespace fe2dem {
namespace {

TEST(Tangential, SlidingStartsAtMuStaticAndProceedsAtMuDynamic) {
  TangentialParams p;
  p.k = 1e5;
  p.mu_static = 0.5;
  p.mu_dynamic = 0.3;
  p.gamma = 0;
  TangentialHistory h;
  const Vec3 n(0, 0, 1), v(1e-3, 0, 0);
  const double fn = 10, dt = 1e-4;
  double peak = 0;
  int first_slip = -1;
  for (int step = 0; step < 2000; ++step) {
    const Vec3 f = tangential_force(p, v, fn, dt, n, SpringSpace::Plane, h);
    peak = std::max(peak, f.norm());
    EXPECT_LE(f.norm(), p.mu_static * fn * (1 + 1e-12));
    EXPECT_LE(f.dot(v), 0.0);  // opposes the motion
    if (h.sliding && first_slip < 0) {
      first_slip = step;
      EXPECT_NEAR(f.norm(), p.mu_dynamic * fn, 1e-12);
    }
    if (first_slip >= 0) EXPECT_NEAR(f.norm(), p.mu_dynamic * fn, 1e-12) << "step " << step;
  }
  // Stick until the spring force k v t reaches mu_s fn.
  const int expected_first_slip = static_cast<int>(std::ceil(p.mu_static * fn / (p.k * 1e-3 * dt)));
  EXPECT_NEAR(first_slip, expected_first_slip, 1);
  EXPECT_NEAR(peak, p.mu_static * fn, p.k * 1e-3 * dt);
}

TEST(Tangential, SpringFollowsTheTangentPlaneWithItsLength) {
  TangentialParams p;
  p.k = 1e5;
  p.mu_static = p.mu_dynamic = 10;  // always stick
  TangentialHistory h;
  h.spring = Vec3(2e-5, 0, 0);
  const Vec3 n = Vec3(0.3, 0.0, 1.0).normalized();
  tangential_force(p, Vec3::Zero(), 1.0, 1e-4, n, SpringSpace::Plane, h);
  EXPECT_NEAR(h.spring.dot(n), 0.0, 1e-20);
  EXPECT_NEAR(h.spring.norm(), 2e-5, 1e-18);
  TangentialHistory ht;
  ht.spring = Vec3(0, 0, 3e-5);
  tangential_force(p, Vec3::Zero(), 1.0, 1e-4, n, SpringSpace::Axis, ht);
  EXPECT_NEAR(ht.spring.cross(n).norm(), 0.0, 1e-20);
  EXPECT_NEAR(ht.spring.norm(), 3e-5, 1e-18);
}

// Rolling and torsion torques grow with the spring and saturate at mu fn a_red.
TEST(Tangential, RollingAndTorsionTorquesAreCapped) {
  ContactLaw law;
  law.normal.k1 = law.normal.k2_max = 1e6;
  law.rolling = {1e5, 0.1, 0.1, 0};
  law.torsion = {1e5, 0.05, 0.05, 0};
  ContactKinematics k;
  k.n = Vec3(0, 0, 1);
  k.delta = 1e-5;
  k.a_i = 0.004;
  k.a_j = 0.002;
  k.v_ij = Vec3::Zero();
  k.omega_i = Vec3(50, 0, 30);  // rolling about x, twisting about z
  k.omega_j = Vec3::Zero();
  ContactHistory h;
  const double ai = k.a_i - 0.5 * k.delta, aj = k.a_j - 0.5 * k.delta;
  const double a_red = ai * aj / (ai + aj);
  const double fn = 1e6 * k.delta;
  ContactForce c;
  for (int s = 0; s < 20000; ++s) c = evaluate_contact(law, k, 1e-5, h);
  const Vec3 tq = c.torque_i;
  EXPECT_NEAR(std::abs(tq[0]), 0.1 * fn * a_red, 1e-12);   // rolling about x
  EXPECT_NEAR(std::abs(tq[2]), 0.05 * fn * a_red, 1e-12);  // torsion about z
  EXPECT_LT(tq[0], 0.0);  // resists omega_x > 0
  EXPECT_LT(tq[2], 0.0);  // resists omega_z > 0
  EXPECT_NEAR((c.torque_i + c.torque_j).norm(), 0.0, 1e-15);
}

// Sliding on an adhesive contact: the Coulomb limit is mu (f_n + kc delta) by default
// (Luding 2008), mu f_n with coulomb_limit: repulsive.
TEST(Tangential, CoulombLimitWithAndWithoutAdhesion) {
  for (bool with_adhesion : {true, false}) {
    ContactLaw law;
    law.normal.k1 = 2e6;
    law.normal.k2_max = 1e7;
    law.normal.kc = 2e6;
    law.normal.phi = 0.1;
    law.sliding = {2e6, 0.2, 0.2, 0};
    law.adhesion_in_friction = with_adhesion;
    ContactKinematics k;
    k.n = Vec3(0, 0, 1);
    k.delta = 1e-5;
    k.a_i = k.a_j = 0.004;
    k.v_ij = Vec3(0.1, 0, 0);  // steady sliding along x
    k.omega_i = k.omega_j = Vec3::Zero();
    ContactHistory h;
    ContactForce c;
    for (int s = 0; s < 2000; ++s) c = evaluate_contact(law, k, 1e-6, h);
    const double fn = c.fn;  // on the loading branch: k1 delta
    EXPECT_NEAR(fn, 2e6 * 1e-5, 1e-9);
    const Vec3 ft = c.force - fn * k.n;
    EXPECT_NEAR(ft.norm(), 0.2 * (fn + (with_adhesion ? 2e6 * 1e-5 : 0.0)), 1e-9) << with_adhesion;
  }
}

}  // namespace
}  // namespace fe2dem
