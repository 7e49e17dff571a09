// SPDX-License-Identifier: MIT
// Cam Clay with Hashiguchi's subloading surface (CamClayParams::subloading_u): isotropic
// loading against an independent integration of its ODE (dR/deps_pl = -u ln R / sqrt 3 on
// the p axis, p = R p_c), the ratchet and dissipation of a closed stress cycle inside the
// yield surface (none without the surface), the plain model recovered at large u, the
// consistent tangent against central differences, and the state's packing.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "base/error.h"
#include "tests/macro/material/cam_clay_helpers.h"

namespace fe2dem {
namespace {

using namespace cam_clay_test;

std::shared_ptr<CamClayParams> subloading_params(double u, double E = 1e8) {
  auto p = params(E, 0.3, 0.9, 1.0, 1.0);
  p->subloading_u = u;
  p->validate("test");
  return p;
}

/// Cauchy = Kirchhoff pressure at a log compaction ec of an isotropic stretch (trial, commit).
double isotropic_step(HenckyCamClay& m, double ec) {
  const Mat3 F = std::exp(-ec / 3) * Mat3::Identity();
  const MaterialResponse r = m.trial(F, 1);
  m.commit();
  return pressure(kirchhoff(r, F));
}

TEST(CamClaySubloading, IsotropicLoadingFollowsItsOde) {
  // On the p axis (beta = 1, no tensile strength) the surface through p has R = p / p_c and
  // the plastic strain increment is dk (1, 1, 1)/3, of norm dk / sqrt 3: dR/dk = -u ln R /
  // sqrt 3. Integrated by RK4 in k from R = 1e-6 (the unstressed state's floor), with e_c =
  // k + p / K_bulk (Hencky's linear law). The material point's backward Euler converges to
  // it at first order in the step.
  const double u = 5, E = 1e8, K = E / (3 * (1 - 2 * 0.3));
  auto p = subloading_params(u, E);
  std::vector<double> ode_ec, ode_p;
  double R = CamClayParams::kSubloadingRatioMin, k = 0;
  const auto f = [&](double r) { return -u * std::log(r) / std::sqrt(3.0); };
  while (k < 0.2) {
    ode_ec.push_back(k + R * p->hardening.p_c(k) / K);
    ode_p.push_back(R * p->hardening.p_c(k));
    const double h = k < 1e-3 ? 1e-8 : 1e-6;
    const double k1 = f(R), k2 = f(R + 0.5 * h * k1), k3 = f(R + 0.5 * h * k2), k4 = f(R + h * k3);
    R = std::min(1.0, R + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4));
    k += h;
  }
  const auto ode_at = [&](double ec) {
    const auto it = std::lower_bound(ode_ec.begin(), ode_ec.end(), ec);
    const std::size_t i = std::max<std::size_t>(1, it - ode_ec.begin());
    const double w = (ec - ode_ec[i - 1]) / (ode_ec[i] - ode_ec[i - 1]);
    return ode_p[i - 1] + w * (ode_p[i] - ode_p[i - 1]);
  };
  std::vector<double> worst;
  for (const int steps : {1000, 2000}) {
    HenckyCamClay m(p);
    double w = 0;
    for (int i = 1; i <= steps; ++i) {
      const double ec = 0.15 * i / steps, pk = isotropic_step(m, ec);
      if (ec > 0.01) w = std::max(w, std::abs(pk - ode_at(ec)) / ode_at(ec));
    }
    // Table 7 hardens faster than R can follow at u = 5: R settles near 0.5 (p = R p_c).
    EXPECT_LT(m.subloading_ratio(), 0.9);
    EXPECT_GT(m.subloading_ratio(), 0.3);
    worst.push_back(w);
  }
  EXPECT_LT(worst[1], 5e-3) << worst[0] << " " << worst[1];
  EXPECT_LT(worst[1], 0.65 * worst[0]) << "first order: " << worst[0] << " " << worst[1];
  // And below plain Cam Clay's pressure at the same compaction (a gradual yield).
  HenckyCamClay plain(subloading_params(0, E)), sub(p);
  double pp = 0, ps = 0;
  for (int i = 1; i <= 200; ++i) {
    pp = isotropic_step(plain, 0.05 * i / 200);
    ps = isotropic_step(sub, 0.05 * i / 200);
  }
  EXPECT_LT(ps, pp);
}

TEST(CamClaySubloading, AClosedStressCycleInsideTheYieldSurfaceRatchetsAndDissipates) {
  // Load to e_c = 0.08, then between the peak pressure and a tenth of it three times, the
  // strain solved for each target pressure: the plastic strain grows at every reloading
  // (by less each time) and the loops take work; plain Cam Clay comes back elastically.
  for (const double u : {0.0, 5.0}) {
    SCOPED_TRACE(testing::Message() << "u " << u);
    HenckyCamClay m(subloading_params(u));
    double ec = 0;
    for (int i = 1; i <= 400; ++i) isotropic_step(m, ec = 0.08 * i / 400);
    const double p_peak = isotropic_step(m, ec);
    const auto to_pressure = [&](double target, int steps, double& work) {
      for (int s = 1; s <= steps; ++s) {
        const double p0 = isotropic_step(m, ec), goal = p0 + (target - p0) / (steps - s + 1);
        double lo = ec - 0.05, hi = ec + 0.05;  // bisection on e_c (p increases with it)
        for (int b = 0; b < 100; ++b) {
          const double mid = 0.5 * (lo + hi);
          HenckyCamClay probe = m;
          (isotropic_step(probe, mid) < goal ? lo : hi) = mid;
        }
        const double e1 = 0.5 * (lo + hi), p1 = isotropic_step(m, e1);
        work += 0.5 * (p0 + p1) * (e1 - ec);
        ec = e1;
      }
    };
    std::vector<double> ratchet;
    for (int cycle = 0; cycle < 3; ++cycle) {
      const double k0 = m.plastic_volumetric_strain();
      double work = 0;
      to_pressure(0.1 * p_peak, 40, work);
      if (u > 0) EXPECT_LT(m.subloading_ratio(), 0.2);
      to_pressure(p_peak, 40, work);
      ratchet.push_back(m.plastic_volumetric_strain() - k0);
      if (u == 0) {
        EXPECT_LT(std::abs(ratchet.back()), 1e-12);
        EXPECT_LT(std::abs(work), 1e-6 * p_peak * 1e-3);
      } else {
        EXPECT_GT(ratchet.back(), 1e-4);
        EXPECT_GT(work, 0.05 * p_peak * ratchet.back());
      }
    }
    if (u > 0) EXPECT_LT(ratchet[2], ratchet[0]);
  }
}

TEST(CamClaySubloading, ALargeUIsCamClay) {
  // u = 1e5: R reaches 1 within a few 1e-5 of plastic strain; a hydrostatic compaction and
  // a shear after it give the plain model's stresses within 0.5 %.
  HenckyCamClay plain(subloading_params(0)), sub(subloading_params(1e5));
  for (int i = 1; i <= 200; ++i) {
    isotropic_step(plain, 0.1 * i / 200);
    isotropic_step(sub, 0.1 * i / 200);
  }
  const Mat3 F = std::exp(-0.1 / 3) * deformation(0.0, 0.02, 0.0);
  const Mat3 a = kirchhoff(plain.trial(F, 1), F), b = kirchhoff(sub.trial(F, 1), F);
  EXPECT_LT((a - b).norm(), 5e-3 * a.norm());
}

TEST(CamClaySubloading, TangentMatchesFiniteDifferences) {
  // First loading (R small), an unloading (elastic), a reloading inside the yield surface
  // and shear on the wet and the dry side, with linear and porous elasticity.
  for (const bool porous : {false, true}) {
    SCOPED_TRACE(testing::Message() << "porous " << porous);
    auto p = porous ? porous_params(3e6) : subloading_params(5);
    p->subloading_u = 5;
    p->validate("test");
    HenckyCamClay m(p);
    for (int i = 1; i <= 20; ++i) {
      m.trial(std::exp(-0.002 * i / 3) * Mat3::Identity(), 1);
      m.commit();
    }
    const Mat3 F1 = deformation(0.0025, 1e-4, 0.3);
    ASSERT_TRUE(m.trial(F1, 1).plastic);
    EXPECT_LT(tangent_error(m, F1), 1e-6);
    for (int i = 1; i <= 40; ++i) {
      m.trial(std::exp(-(0.002 + 0.06 * i / 40) / 3) * Mat3::Identity(), 1);
      m.commit();
    }
    const double R_loaded = m.subloading_ratio();
    const Mat3 F_un = std::exp(-0.0615 / 3) * Mat3::Identity();
    ASSERT_FALSE(m.trial(F_un, 1).plastic);
    EXPECT_LT(tangent_error(m, F_un), 1e-6);
    m.commit();
    EXPECT_LT(m.subloading_ratio(), R_loaded);
    const Mat3 F_re = std::exp(-0.0618 / 3) * Mat3::Identity();
    ASSERT_TRUE(m.trial(F_re, 1).plastic);
    EXPECT_LT(tangent_error(m, F_re), 1e-6);
    const Mat3 F_wet = std::exp(-0.0625 / 3) * deformation(0.0, 0.002, 0.5);
    ASSERT_TRUE(m.trial(F_wet, 1).plastic);
    EXPECT_LT(tangent_error(m, F_wet), 1e-6);
    const Mat3 F_dry = F_un * deformation(0.0, 0.02, 0.2);
    const MaterialResponse rd = m.trial(F_dry, 1);
    ASSERT_TRUE(rd.plastic);
    EXPECT_LT(tangent_error(m, F_dry), 1e-6);
  }
}

TEST(CamClaySubloading, ItsRatioIsPackedAndBadValuesAreRefused) {
  auto p = subloading_params(5);
  HenckyCamClay m(p);
  for (int i = 1; i <= 50; ++i) isotropic_step(m, 0.05 * i / 50);
  isotropic_step(m, 0.045);
  std::vector<double> buf;
  m.pack(buf);
  ASSERT_EQ(buf.size(), 11u);
  HenckyCamClay n(p);
  EXPECT_EQ(n.unpack(buf.data(), buf.data() + buf.size()), buf.data() + 11);
  EXPECT_EQ(n.subloading_ratio(), m.subloading_ratio());
  const Mat3 F = std::exp(-0.047 / 3) * Mat3::Identity();
  EXPECT_EQ((n.trial(F, 1).P - m.trial(F, 1).P).norm(), 0.0);
  EXPECT_THROW(n.unpack(buf.data(), buf.data() + 10), Error);
  CamClayParams q = *p;
  q.subloading_u = -1;
  try {
    q.validate("deck.yaml: material");
    ADD_FAILURE() << "accepted subloading_u = -1";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("subloading_u = -1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fe2dem
