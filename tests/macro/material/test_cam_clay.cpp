// SPDX-License-Identifier: MIT
// Cam Clay (Abaqus form) at one material point: consistent tangent against central finite
// differences, the hydrostatic test returning the hardening table, the drained triaxial
// critical state, oedometric compaction against an independent p-q stress-path ODE, and
// porous elasticity: an isotropic load-unload-reload cycle against its closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "base/error.h"
#include "tests/macro/material/cam_clay_helpers.h"

namespace fe2dem {
namespace {

using namespace cam_clay_test;

TEST(CamClay, TangentMatchesFiniteDifferencesElasticAndPlastic) {
  struct Case {
    double M, beta, K;
  };
  for (const Case c : {Case{1.0, 1.0, 1.0}, Case{0.6, 0.5, 0.8}, Case{1.2, 2.0, 0.9}}) {
    auto p = params(1e8, 0.3, c.M, c.beta, c.K);
    SCOPED_TRACE(testing::Message() << "M " << c.M << " beta " << c.beta << " K " << c.K);
    HenckyCamClay m(p);
    // Elastic: a small strain from the virgin state (compaction stays inside the surface).
    const Mat3 F_el = deformation(1e-5, 2e-7, 0.3);
    EXPECT_FALSE(m.trial(F_el, 1).plastic);
    EXPECT_LT(tangent_error(m, F_el), 1e-6);
    // Wet side: compaction well beyond the committed surface, with shear.
    const Mat3 F1 = deformation(0.05, 0.0, 0.0);
    m.trial(F1, 1);
    m.commit();
    const Mat3 F_wet = deformation(0.08, 0.004, 0.5);
    const MaterialResponse rw = m.trial(F_wet, 1);
    ASSERT_TRUE(rw.plastic);
    const Mat3 tw = kirchhoff(rw, F_wet);
    EXPECT_GT(pressure(tw), p->a(rw.plastic_volumetric_strain));
    EXPECT_LT(tangent_error(m, F_wet), 1e-6);
    // Dry side: unload the compacted sample to a low pressure, then shear it.
    HenckyCamClay d(p);
    d.trial(deformation(0.12, 0, 0), 1);
    d.commit();
    const double J_unload = std::exp(-0.12 + 2.2e-2);  // elastic unloading to p << a
    const Mat3 F_un = std::cbrt(J_unload) * Mat3::Identity();
    ASSERT_FALSE(d.trial(F_un, 1).plastic);
    d.commit();
    const Mat3 F_dry = F_un * deformation(0.0, 0.02, 0.2);
    const MaterialResponse rd = d.trial(F_dry, 1);
    ASSERT_TRUE(rd.plastic);
    const Mat3 td = kirchhoff(rd, F_dry);
    EXPECT_LT(pressure(td), p->a(rd.plastic_volumetric_strain));
    EXPECT_LT(rd.plastic_volumetric_strain, d.plastic_volumetric_strain());  // dilation
    EXPECT_LT(tangent_error(d, F_dry), 1e-6);
  }
}

TEST(CamClay, TangentMatchesFiniteDifferencesWithPorousElasticity) {
  // The same three states as above with a pressure-dependent elasticity.
  for (const double G : {0.0, 3e6}) {
    for (const double K : {1.0, 0.85}) {
      SCOPED_TRACE(testing::Message() << "G " << G << " K " << K);
      auto p = porous_params(G, 0.8, K);
      HenckyCamClay m(p);
      const Mat3 F_el = deformation(5e-3, 1e-4, 0.3);
      EXPECT_FALSE(m.trial(F_el, 1).plastic);
      EXPECT_LT(tangent_error(m, F_el), 1e-6);
      m.trial(deformation(0.05, 0.0, 0.0), 1);
      m.commit();
      const Mat3 F_wet = deformation(0.08, 0.004, 0.5);
      const MaterialResponse rw = m.trial(F_wet, 1);
      ASSERT_TRUE(rw.plastic);
      EXPECT_GT(pressure(kirchhoff(rw, F_wet)), p->a(rw.plastic_volumetric_strain));
      EXPECT_LT(tangent_error(m, F_wet), 1e-6);
      HenckyCamClay d(p);
      d.trial(deformation(0.12, 0, 0), 1);
      d.commit();
      // Unload to a tenth of p_c: the elastic volume change is kappa_hat ln(11 / 1.1) or so.
      const double pc = p->hardening.p_c(d.plastic_volumetric_strain());
      const double kh = p->porous->kappa_hat(), pt = p->porous->tensile_limit;
      const double back = kh * std::log((pc + pt) / (0.1 * pc + pt));
      const Mat3 F_un = std::exp((-0.12 + back) / 3) * Mat3::Identity();
      ASSERT_FALSE(d.trial(F_un, 1).plastic);
      d.commit();
      const Mat3 F_dry = F_un * deformation(0.0, 0.03, 0.2);
      const MaterialResponse rd = d.trial(F_dry, 1);
      ASSERT_TRUE(rd.plastic);
      EXPECT_LT(pressure(kirchhoff(rd, F_dry)), p->a(rd.plastic_volumetric_strain));
      EXPECT_LT(tangent_error(d, F_dry), 1e-6);
      HenckyCamClay o(p);
      EXPECT_LT(tangent_error(o, Vec3(1, 1, std::exp(-0.06)).asDiagonal()), 1e-6);
    }
  }
}

TEST(CamClay, PorousElasticityIsotropicCycleMatchesItsClosedForm) {
  // Hydrostatic load to a log volume strain of 0.2, unload to p = 0, reload to 0.3. With
  // e_c the compaction (-ln J) and e_pl the largest plastic strain so far, elasticity gives
  // p = p_t (exp((e_c - e_pl) / kappa_hat) - 1); on the yield surface p = p_c(e_pl) and
  // e_c = e_pl + kappa_hat ln((p_c(e_pl) + p_t) / p_t), solved here by bisection.
  for (const double G : {0.0, 3e5}) {
    SCOPED_TRACE(testing::Message() << "G " << G);
    auto p = porous_params(G);
    const double kh = p->porous->kappa_hat(), pt = p->porous->tensile_limit;
    const auto loading_plastic_strain = [&](double ec) {
      double lo = 0, hi = ec;
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (mid + kh * std::log((p->hardening.p_c(mid) + pt) / pt) < ec ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    };
    std::vector<double> path;
    for (int i = 1; i <= 200; ++i) path.push_back(0.2 * i / 200);
    // Unload to the closed form's zero-pressure strain (the plastic strain at 0.2).
    const double e_pl_peak = loading_plastic_strain(0.2);
    for (int i = 1; i <= 100; ++i) path.push_back(0.2 - (0.2 - e_pl_peak) * i / 100);
    for (int i = 1; i <= 200; ++i) path.push_back(e_pl_peak + (0.3 - e_pl_peak) * i / 200);
    HenckyCamClay m(p);
    double e_pl = 0, worst = 0;
    std::vector<std::pair<double, double>> unloading;  // (ln J, ln(p + p_t))
    for (std::size_t k = 0; k < path.size(); ++k) {
      const double ec = path[k];
      const Mat3 F = std::exp(-ec / 3) * Mat3::Identity();
      const MaterialResponse r = m.trial(F, 1);
      m.commit();
      double expect = pt * (std::exp((ec - e_pl) / kh) - 1);
      if (expect > p->hardening.p_c(e_pl)) {
        e_pl = loading_plastic_strain(ec);
        expect = p->hardening.p_c(e_pl);
      }
      const double pk = pressure(kirchhoff(r, F));
      worst = std::max(worst, std::abs(pk - expect) / (expect + pt));
      EXPECT_NEAR(r.plastic_volumetric_strain, e_pl, 1e-9);
      if (k >= 200 && k < 300) unloading.emplace_back(-ec, std::log(pk + pt));
    }
    EXPECT_LT(worst, 1e-8);
    // Residual strain after unloading: the plastic strain; the unloading line in
    // ln V - ln(p + p_t) has slope -kappa / (1 + e0).
    EXPECT_NEAR(unloading.back().first, -e_pl_peak, 1e-12);
    EXPECT_NEAR(unloading.back().second, std::log(pt), 1e-8);
    const auto& [x0, y0] = unloading.front();
    const auto& [x1, y1] = unloading[90];
    EXPECT_NEAR(-(x1 - x0) / (y1 - y0) * (1 + p->porous->e0), p->porous->kappa, 1e-8);
  }
}

TEST(CamClay, PorousElasticityDerivesFromItsPotential) {
  // tau is the gradient of the stored energy (central differences), and the shear modulus
  // is G, or c p_t exp(-e_v / kappa_hat) / kappa_hat at constant nu.
  const Vec3 e(-0.031, -0.026, -0.020);
  for (const double G : {0.0, 3e6}) {
    auto p = porous_params(G);
    const Vec3 tau = p->elastic(e, 0).tau;
    for (int a = 0; a < 3; ++a) {
      Vec3 ep = e, em = e;
      ep[a] += 1e-7;
      em[a] -= 1e-7;
      const double d = (p->elastic_energy(ep, 0) - p->elastic_energy(em, 0)) / 2e-7;
      EXPECT_NEAR(d, tau[a], 1e-6 * tau.norm()) << "G " << G << " a " << a;
    }
    const double kh = p->porous->kappa_hat();
    const double expect = G > 0 ? G : 1.5 * (1 - 2 * 0.3) / 1.3 * 2e3 * std::exp(-e.sum() / kh) / kh;
    EXPECT_NEAR((tau[0] - tau[2]) / (2 * (e[0] - e[2])), expect, 1e-9 * expect) << "G " << G;
  }
}

TEST(CamClay, TangentWithEqualPrincipalStretches) {
  // Oedometric and hydrostatic states have repeated principal values: the divided
  // differences take their limits there.
  // On the hydrostatic axis itself the surface is C1 but, for K < 1, not C2 (the
  // deviatoric section's shape depends on the Lode angle of the perturbation), so the
  // hydrostatic point is checked with K = 1.
  for (const double K : {1.0, 0.85}) {
    HenckyCamClay m(params(1e8, 0.3, 1.0, 1.0, K));
    const Mat3 F_oed = Vec3(1, 1, std::exp(-0.06)).asDiagonal();
    EXPECT_LT(tangent_error(m, F_oed), 1e-6) << "K " << K;
  }
  HenckyCamClay m(params(1e8, 0.3, 1.0, 1.0, 1.0));
  const Mat3 F_hyd = std::exp(-0.02) * Mat3::Identity();
  EXPECT_LT(tangent_error(m, F_hyd), 1e-6);
}

TEST(CamClay, ClosedFormYieldDerivativesMatchAutoDiff) {
  // K = 1 has closed-form derivatives; they must equal the nested AutoDiff ones.
  for (const double beta : {0.6, 1.0, 1.7}) {
    auto p = params(1e8, 0.3, 0.9, beta, 1.0);
    for (const Vec3& tau : {Vec3(-3e5, -1e5, -2.2e5), Vec3(-1e4, -5e4, 2e3), Vec3(-4e5, -4e5, -4e5)})
      for (const double a : {5e4, 2e5}) {
        const YieldDerivatives x = cam_clay_yield(*p, tau, a), y = cam_clay_yield(*p, tau, a, true);
        const double scale = std::abs(y.F) + a;
        EXPECT_NEAR(x.F, y.F, 1e-12 * scale);
        EXPECT_NEAR(x.F_a, y.F_a, 1e-12);
        EXPECT_LT((x.n - y.n).norm(), 1e-12);
        EXPECT_LT((x.H - y.H).norm(), 1e-12 * y.H.norm() + 1e-20);
        EXPECT_LT((x.h - y.h).norm(), 1e-12 * y.h.norm() + 1e-20);
      }
  }
}

TEST(CamClay, TensileStrengthShiftsTheSurfaceAsAbaqusTensionHardening) {
  // Abaqus's form with p_t = -X: (1/b^2)((p - p_t)/a - 1)^2 + (t/(M a))^2 = 1,
  // a = (p_c - p_t)/(1 + beta). The ellipse then meets the p axis at -X and p_c, and at
  // p = 0 (dry side, b = 1) its deviatoric reach is t = M sqrt(X p_c).
  for (const double beta : {1.0, 0.6}) {
    auto p = params(1e8, 0.3, 0.6, beta, 1.0);
    const double X = 2e4, pc = p->hardening.p_c(0);
    p->tensile_strength = X;
    const double a = p->a(0);
    EXPECT_NEAR(a, (pc + X) / (1 + beta), 1e-9 * a);
    const auto F = [&](double pr, double t) {  // t along tau = pr (-1,-1,-1) + deviator
      const Vec3 tau = -pr * Vec3::Ones() + t / 3 * Vec3(2, -1, -1);
      return cam_clay_yield(*p, tau, a).F;
    };
    EXPECT_NEAR(F(-X, 0), 0, 1e-9 * a) << "beta " << beta;
    EXPECT_NEAR(F(pc, 0), 0, 1e-9 * a) << "beta " << beta;
    EXPECT_LT(F(0, 0), 0);  // the unstressed state is elastic, not on the surface
    if (beta == 1.0) {  // the p = 0 point is on the dry side for beta = 1 only
      EXPECT_NEAR(F(0, 0.6 * std::sqrt(X * pc)), 0, 1e-9 * a);
    }
    // The AutoDiff path (any K) agrees with the closed form on the shifted surface.
    const Vec3 tau(-3e3, 2e3, -1.2e4);
    EXPECT_NEAR(cam_clay_yield(*p, tau, a, true).F, cam_clay_yield(*p, tau, a).F, 1e-9 * a);
  }
  // Hydrostatic dilation of a virgin sample: elastic (p = -K ln J) until p = -X, then it
  // flows at the tension tip, p = -X, however far it is stretched.
  auto p = params(1e9, 0.3, 0.6, 1.0, 1.0);
  p->tensile_strength = 2e4;
  const double K = 1e9 / (3 * (1 - 2 * 0.3));
  const auto dilate = [&](double lnJ) {
    HenckyCamClay m(p);
    const Mat3 F = std::exp(lnJ / 3) * Mat3::Identity();
    const MaterialResponse r = m.trial(F, 1);
    return std::pair{pressure(kirchhoff(r, F)), r.plastic};
  };
  const auto [p_el, pl_el] = dilate(1e-5);
  EXPECT_FALSE(pl_el);
  EXPECT_NEAR(p_el, -K * 1e-5, 1e-9 * K * 1e-5);
  for (const double lnJ : {1e-4, 1e-2}) {
    const auto [p_pl, pl] = dilate(lnJ);
    EXPECT_TRUE(pl);
    EXPECT_NEAR(p_pl, -2e4, 1e-6 * 2e4) << "ln J " << lnJ;
  }
  // The consistent tangent on the dry side of the shifted surface: a virgin sample sheared
  // at low pressure.
  HenckyCamClay d(p);
  const Mat3 F_dry = deformation(-2e-5, 2e-4, 0.3);
  ASSERT_TRUE(d.trial(F_dry, 1).plastic);
  EXPECT_LT(tangent_error(d, F_dry), 1e-6);
}

TEST(CamClay, HydrostaticCompressionReturnsTheHardeningTable) {
  // With stiff elasticity the plastic strain is the whole volumetric log strain and the
  // Kirchhoff pressure the table's p_c; on the yield surface p = p_c exactly, whatever E.
  auto p = params(1e13, 0.3, 1.0, 1.0, 1.0);
  p->hardening = HardeningTable::from_engineering_cauchy(kTable7Eps, kTable7Pc, "table 7");
  HenckyCamClay m(p);
  const auto& eps = p->hardening.strains();
  const auto& pc = p->hardening.stresses();
  for (int step = 1; step <= 400; ++step) {
    const double ev = 0.33 * step / 400;
    const Mat3 F = std::exp(-ev / 3) * Mat3::Identity();
    const MaterialResponse r = m.trial(F, 1);
    m.commit();
    const double pk = pressure(kirchhoff(r, F));
    ASSERT_TRUE(r.plastic);
    EXPECT_NEAR(pk, p->hardening.p_c(r.plastic_volumetric_strain), 1e-9 * pk);
    EXPECT_NEAR(r.plastic_volumetric_strain, ev, 1e-5);
  }
  // Compare with the table's points (the table in the model's measures).
  for (std::size_t i = 1; i < eps.size(); ++i) {
    HenckyCamClay h(p);
    const Mat3 F = std::exp(-eps[i] / 3) * Mat3::Identity();
    const MaterialResponse r = h.trial(F, 1);
    EXPECT_NEAR(pressure(kirchhoff(r, F)), pc[i], 2e-3 * pc[i]) << "point " << i + 1;
    // ... and back in the table's own measures (engineering strain, Cauchy pressure).
    const double J = F.determinant();
    EXPECT_NEAR(1 - J, kTable7Eps[i], 1e-12);
    EXPECT_NEAR(pressure(kirchhoff(r, F)) / J, kTable7Pc[i], 2e-3 * kTable7Pc[i]);
  }
}

TEST(CamClay, PorousElasticityWithALargeTensileLimitYieldsNearZeroStress) {
  // p_t = 1.6e8 Pa over a surface of 5 kPa (a calibration's nearly linear porous law): the
  // stress p_t (exp(-e_v/kappa_hat) - 1) at elastic strains of 1e-5 keeps its digits (by
  // expm1), so the return mapping meets its tolerance there, and on the hydrostatic axis
  // the Kirchhoff pressure is the table's p_c at every step.
  auto p = params(1, 0.3, 0.87, 1.0, 1.0);
  p->youngs_modulus = 0;
  p->porous = PorousElasticity{1.088, 0.787, 1.6256e8, 1.24e8};
  p->tensile_strength = 2739;
  p->hardening = HardeningTable({0, 0.0264, 0.0528, 0.0793}, {5.4e3, 1.593e5, 4.043e5, 1.055e6}, "periodic");
  p->validate("test");
  HenckyCamClay m(p);
  for (int step = 1; step <= 50; ++step) {
    const double ev = 1e-3 * step;
    const Mat3 F = std::exp(-ev / 3) * Mat3::Identity();
    MaterialResponse r;
    ASSERT_NO_THROW(r = m.trial(F, 1)) << "step " << step;
    m.commit();
    ASSERT_TRUE(r.plastic) << "step " << step;
    const double pk = pressure(kirchhoff(r, F));
    EXPECT_NEAR(pk, p->hardening.p_c(r.plastic_volumetric_strain), 1e-9 * pk) << "step " << step;
  }
}

TEST(CamClay, AnInitialYieldPressureStartsTheSurfaceThere) {
  // The preconsolidation pressure 6e5 Pa on Table 7 (read in the model's measures): the
  // initial plastic strain is the linear inverse on the segment 0.028-0.061; an isotropic
  // compression then stays elastic up to 6e5 Pa and yields there.
  const HardeningTable t(kTable7Eps, kTable7Pc, "table 7");
  const double e0 = 0.028 + 0.033 * (6e5 - 3.202e5) / (8.315e5 - 3.202e5);
  EXPECT_NEAR(t.strain_at(6e5, "t"), e0, 1e-15);
  EXPECT_NEAR(t.p_c(t.strain_at(6e5, "t")), 6e5, 1e-9);
  EXPECT_EQ(t.strain_at(5.084e3, "t"), 0.0);
  EXPECT_THROW((void)t.strain_at(4e3, "t"), Error);
  EXPECT_THROW((void)t.strain_at(3e7, "t"), Error);
  auto p = params(1e9, 0.3, 1.0, 1.0, 1.0);
  p->initial_plastic_strain = e0;
  const double K = 1e9 / (3 * (1 - 2 * 0.3));
  for (const double f : {0.9, 1.1}) {
    HenckyCamClay m(p);
    const double ev = f * 6e5 / K;
    const Mat3 F = std::exp(-ev / 3) * Mat3::Identity();
    const MaterialResponse r = m.trial(F, 1);
    EXPECT_EQ(r.plastic, f > 1) << f;
    if (f > 1) EXPECT_NEAR(pressure(kirchhoff(r, F)), 6e5, 0.01 * 6e5);
  }
}

TEST(CamClay, DrainedTriaxialReachesTheCriticalState) {
  // Constant lateral stress sigma3 = p0 after isotropic consolidation to p0; K = beta = 1.
  // Critical state: p_f = 3 p0 / (3 - M), q_f = M p_f (Kirchhoff stresses).
  for (const double M : {0.6, 1.0, 1.4}) {
    auto p = params(1e9, 0.3, M, 1.0, 1.0);
    HenckyCamClay m(p);
    const double p0 = 1e6;
    // Isotropic consolidation to p0 (Newton on the volume).
    double lam = 1;
    for (int it = 0; it < 50; ++it) {
      const Mat3 F = lam * Mat3::Identity();
      const MaterialResponse r = trial_with_tangent(m, F);
      const double pk = pressure(kirchhoff(r, F));
      if (std::abs(pk - p0) < 1e-10 * p0) break;
      // dp/dlam from the tangent: d tau = dP F^T + P dF^T
      double dp = 0;
      for (int i = 0; i < 3; ++i) {
        dp -= r.P(i, i) / 3;
        for (int k = 0; k < 3; ++k) dp -= r.dPdF(voigt9(i, i), voigt9(k, k)) * lam / 3;
      }
      lam -= (pk - p0) / dp;
    }
    m.commit();
    double lat = lam, ax = lam;
    double pf = 0, qf = 0;
    for (int step = 0; step < 2000; ++step) {
      ax *= std::exp(-4e-4);
      for (int it = 0; it < 30; ++it) {  // lateral stretch holding tau_11 = tau_22 = -p0
        const Mat3 F = Vec3(lat, lat, ax).asDiagonal();
        const MaterialResponse r = trial_with_tangent(m, F);
        const double t11 = r.P(0, 0) * lat;
        const double dt =
            (r.dPdF(voigt9(0, 0), voigt9(0, 0)) + r.dPdF(voigt9(0, 0), voigt9(1, 1))) * lat +
            r.P(0, 0);
        if (std::abs(t11 + p0) < 1e-10 * p0) break;
        lat -= (t11 + p0) / dt;
      }
      const Mat3 F = Vec3(lat, lat, ax).asDiagonal();
      const MaterialResponse r = m.trial(F, 1);
      m.commit();
      const Mat3 t = kirchhoff(r, F);
      ASSERT_NEAR(t(0, 0), -p0, 1e-8 * p0);
      pf = pressure(t);
      qf = mises(t);
    }
    const double p_expected = 3 * p0 / (3 - M);
    EXPECT_NEAR(pf, p_expected, 1e-3 * p_expected) << "M " << M;
    EXPECT_NEAR(qf, M * p_expected, 1e-3 * M * p_expected) << "M " << M;
  }
}

/// Oedometric compaction integrated as an ODE in the p-q plane (K = 1), written from the
/// rate equations and independent of the return mapping: elastic rates with bulk modulus
/// Kb and shear modulus G, flow along the potential's gradient in (p, q) (the yield
/// surface's where flow_M is 0), consistency condition for the plastic multiplier;
/// classical RK4 in the axial log strain.
struct PQState {
  double p = 0, q = 0, eps_vol_pl = 0;
};
PQState oedometric_ode(const CamClayParams& c, double eps_end, int n) {
  const double Kb = c.youngs_modulus / (3 * (1 - 2 * c.nu)), G = c.youngs_modulus / (2 * (1 + c.nu));
  const auto rate = [&](const PQState& s) {
    const double a = c.a(s.eps_vol_pl), ap = c.hardening.slope(s.eps_vol_pl) / (1 + c.beta);
    const double b = s.p > a ? c.beta : 1.0;
    const double F = (s.p - a) * (s.p - a) / (b * b) + s.q * s.q / (c.M * c.M) - a * a;
    const double Fp = 2 * (s.p - a) / (b * b), Fq = 2 * s.q / (c.M * c.M);
    const double Fa = -2 * (s.p - a) / (b * b) - 2 * a;
    // The flow's direction: the potential's gradient (the same ellipse with flow_M).
    const double Mg = c.flow_M > 0 ? c.flow_M : c.M;
    const double Gp = Fp, Gq = 2 * s.q / (Mg * Mg);
    const double ev = 1, eq = 2.0 / 3.0;  // per unit axial compression
    double dl = 0;
    if (F >= -1e-9 * a * a) {
      dl = (Fp * Kb * ev + Fq * 3 * G * eq) / (Kb * Fp * Gp + 3 * G * Fq * Gq - Fa * ap * Gp);
      dl = std::max(dl, 0.0);
    }
    return PQState{Kb * (ev - dl * Gp), 3 * G * (eq - dl * Gq), dl * Gp};
  };
  PQState s{0, 0, c.initial_plastic_strain};
  const double h = eps_end / n;
  const auto axpy = [](const PQState& x, double t, const PQState& d) {
    return PQState{x.p + t * d.p, x.q + t * d.q, x.eps_vol_pl + t * d.eps_vol_pl};
  };
  for (int i = 0; i < n; ++i) {
    const PQState k1 = rate(s), k2 = rate(axpy(s, h / 2, k1)), k3 = rate(axpy(s, h / 2, k2)),
                  k4 = rate(axpy(s, h, k3));
    s.p += h / 6 * (k1.p + 2 * k2.p + 2 * k3.p + k4.p);
    s.q += h / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
    s.eps_vol_pl += h / 6 * (k1.eps_vol_pl + 2 * k2.eps_vol_pl + 2 * k3.eps_vol_pl + k4.eps_vol_pl);
  }
  return s;
}

TEST(CamClay, OedometricCompactionMatchesStressPathOde) {
  struct Case {
    double beta, flow_M;
  };
  for (const Case c : {Case{1.0, 0.0}, Case{0.5, 0.0}, Case{1.0, 1.6}, Case{0.5, 0.7}}) {
    const double beta = c.beta;
    auto p = params(1e9, 0.3, 1.0, beta, 1.0);
    p->flow_M = c.flow_M;
    p->initial_plastic_strain = 1e-5;
    HenckyCamClay m(p);
    const int steps = 1000;
    const double eps_end = 0.25;
    for (int i = 1; i <= steps; ++i) {
      const double e = eps_end * i / steps;
      const Mat3 F = Vec3(1, 1, std::exp(-e)).asDiagonal();
      const MaterialResponse r = m.trial(F, 1);
      m.commit();
      if (i % 250 != 0) continue;
      const Mat3 t = kirchhoff(r, F);
      const PQState ode = oedometric_ode(*p, e, 20000);
      SCOPED_TRACE(testing::Message() << "beta " << beta << " flow_M " << c.flow_M << " eps " << e);
      EXPECT_NEAR(pressure(t), ode.p, 2e-3 * ode.p);
      EXPECT_NEAR(mises(t), ode.q, 2e-3 * ode.p);
      EXPECT_NEAR(r.plastic_volumetric_strain, ode.eps_vol_pl, 2e-3 * ode.eps_vol_pl);
    }
  }
}

TEST(CamClay, NonAssociatedFlowTangentMatchesFiniteDifferences) {
  for (const double flow_M : {1.6, 0.5}) {
    auto p = params(1e8, 0.3, 1.0, 1.0, 1.0);
    p->flow_M = flow_M;
    SCOPED_TRACE(testing::Message() << "flow_M " << flow_M);
    HenckyCamClay m(p);
    m.trial(deformation(0.05, 0.0, 0.0), 1);
    m.commit();
    const Mat3 F_wet = deformation(0.08, 0.004, 0.5);
    ASSERT_TRUE(m.trial(F_wet, 1).plastic);
    EXPECT_LT(tangent_error(m, F_wet), 1e-6);
    HenckyCamClay d(p);
    d.trial(deformation(0.12, 0, 0), 1);
    d.commit();
    const Mat3 F_un = std::cbrt(std::exp(-0.12 + 2.2e-2)) * Mat3::Identity();
    ASSERT_FALSE(d.trial(F_un, 1).plastic);
    d.commit();
    const Mat3 F_dry = F_un * deformation(0.0, 0.02, 0.2);
    ASSERT_TRUE(d.trial(F_dry, 1).plastic);
    EXPECT_LT(tangent_error(d, F_dry), 1e-6);
  }
}

TEST(CamClay, NonAssociatedFlowLowersTheMoldsLateralStress) {
  // In a mold the lateral plastic strain vanishes: a potential steeper in q (flow_M > M)
  // puts more of the flow into shear at a given stress ratio, so the stress ratio of the
  // compaction rises and the lateral stress falls; flow_M = M is the associated model.
  double previous = 2;
  for (const double flow_M : {0.5, 1.0, 2.0}) {
    auto p = params(1e9, 0.3, 1.0, 1.0, 1.0);
    p->flow_M = flow_M;
    p->initial_plastic_strain = 1e-5;
    HenckyCamClay m(p);
    Mat3 t = Mat3::Zero();
    for (int i = 1; i <= 200; ++i) {
      const Mat3 F = Vec3(1, 1, std::exp(-0.2 * i / 200)).asDiagonal();
      t = kirchhoff(m.trial(F, 1), F);
      m.commit();
    }
    const double k0 = t(0, 0) / t(2, 2);
    EXPECT_LT(k0, previous) << "flow_M " << flow_M;
    previous = k0;
  }
  auto assoc = params(1e9, 0.3, 1.0, 1.0, 1.0), same = params(1e9, 0.3, 1.0, 1.0, 1.0);
  same->flow_M = 1.0;
  HenckyCamClay a(assoc), b(same);
  const Mat3 F = deformation(0.1, 0.01, 0.3);
  EXPECT_EQ((a.trial(F, 1).P - b.trial(F, 1).P).norm(), 0.0);
}

TEST(CamClay, InvalidParametersAreRefused) {
  auto p = params(1e9, 0.3, 1.0, 1.0, 1.0);
  const auto refuses = [&](auto edit, const char* what) {
    CamClayParams q = *p;
    edit(q);
    try {
      q.validate("deck.yaml: material");
      ADD_FAILURE() << "accepted " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refuses([](CamClayParams& q) { q.flow_stress_ratio = 0.7; }, "K = 0.7");
  refuses([](CamClayParams& q) { q.M = 0; }, "M = 0");
  refuses([](CamClayParams& q) { q.beta = -1; }, "beta = -1");
  refuses([](CamClayParams& q) { q.flow_M = -0.5; }, "flow_M = -0.5");
  refuses([](CamClayParams& q) { q.nu = 0.5; }, "nu = 0.5");
  refuses([](CamClayParams& q) { q.tensile_strength = -1; }, "tensile_strength = -1 Pa");
  refuses([](CamClayParams& q) { q.porous = PorousElasticity{0.02, 0.8, 0, 0}; }, "tensile_limit = 0 Pa");
  refuses([](CamClayParams& q) { q.porous = PorousElasticity{0, 0.8, 1e3, 0}; }, "kappa = 0");
  EXPECT_THROW(HardeningTable({0.01, 0.02}, {1, 2}, "t"), Error);
  EXPECT_THROW(HardeningTable({0.0, 0.02, 0.02}, {1, 2, 3}, "t"), Error);
  EXPECT_THROW(HardeningTable({0.0, 0.02}, {1, -2}, "t"), Error);
  // A table in engineering/Cauchy measures is checked as given, before conversion.
  try {
    (void)HardeningTable::from_engineering_cauchy({0.0, 0.1}, {1, -2}, "t");
    ADD_FAILURE() << "accepted a negative p_c";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("p_c = -2,"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fe2dem
