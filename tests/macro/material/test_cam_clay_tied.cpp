// SPDX-License-Identifier: MIT
// Porous elasticity tied to the plastic state (p_t = chi p_c, kappa_hat ~ p_c^(1 - m)):
// isotropic load-unload cycles to two peaks against their closed form (each branch one
// Abaqus porous law with the constants of its peak, the bulk modulus at the peak as p_c^m),
// the stress as the potential's gradient with its plastic-strain derivative, the consistent
// tangent against central differences, and the refusals of the deck and of validate().
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "base/error.h"
#include "base/input.h"
#include "macro/material/cam_clay_material.h"
#include "tests/macro/material/cam_clay_helpers.h"

namespace fe2dem {
namespace {

using namespace cam_clay_test;

constexpr double kChi = 0.5, kM = 0.4, kRef = 1e5;

/// Table 7 with porous elasticity (kappa = 0.02 at p_c = 1e5 Pa, e0 = 0.8) tied to p_c.
std::shared_ptr<CamClayParams> tied_params(double G = 0) {
  auto p = porous_params(G, 0.8);
  p->porous->tensile_limit = 0;
  p->porous->tensile_limit_ratio = kChi;
  p->porous->modulus_exponent = kM;
  p->porous->reference_pressure = kRef;
  p->validate("test");
  return p;
}

TEST(CamClayTied, IsotropicCyclesToTwoPeaksMatchTheirClosedForm) {
  // With e_c = -ln J and e_pl the largest plastic strain so far, kh = kappa_hat(p_c(e_pl))
  // and p_t = chi p_c(e_pl): inside the surface p = p_t (exp((e_c - e_pl) / kh) - 1); on
  // it p = p_c and e_c = e_pl + kh ln(1 + 1/chi), solved by bisection.
  for (const double G : {0.0, 3e5}) {
    SCOPED_TRACE(testing::Message() << "G " << G);
    auto p = tied_params(G);
    const auto kh = [&](double e_pl) {
      return p->porous->kappa_hat() * std::pow(p->hardening.p_c(e_pl) / kRef, 1 - kM);
    };
    const auto on_surface = [&](double ec) {
      double lo = 0, hi = ec;
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (mid + kh(mid) * std::log(1 + 1 / kChi) < ec ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    };
    // Load to e_c = 0.12, unload to a tenth of the peak, reload to 0.2, unload to zero.
    const double pl1 = on_surface(0.12), pl2 = on_surface(0.2);
    const double pc1 = p->hardening.p_c(pl1), pc2 = p->hardening.p_c(pl2);
    const auto unloaded_to = [&](double e_pl, double pc, double frac) {
      return e_pl + kh(e_pl) * std::log((frac * pc + kChi * pc) / (kChi * pc));
    };
    std::vector<double> path;
    const double tenth = unloaded_to(pl1, pc1, 0.1), zero = unloaded_to(pl2, pc2, 0);
    for (int i = 1; i <= 120; ++i) path.push_back(0.12 * i / 120);
    for (int i = 1; i <= 50; ++i) path.push_back(0.12 + (tenth - 0.12) * i / 50);
    for (int i = 1; i <= 150; ++i) path.push_back(tenth + (0.2 - tenth) * i / 150);
    for (int i = 1; i <= 50; ++i) path.push_back(0.2 + (zero - 0.2) * i / 50);
    HenckyCamClay m(p);
    double e_pl = 0, worst = 0;
    std::vector<double> K_peak;  // the tangent bulk modulus dp/d(e_c) at each unloading's start
    for (std::size_t k = 0; k < path.size(); ++k) {
      const double ec = path[k];
      const Mat3 F = std::exp(-ec / 3) * Mat3::Identity();
      const MaterialResponse r = m.trial(F, 1);
      m.commit();
      const double pc = p->hardening.p_c(e_pl);
      double expect = kChi * pc * (std::exp((ec - e_pl) / kh(e_pl)) - 1);
      if (expect > pc) {
        e_pl = on_surface(ec);
        expect = p->hardening.p_c(e_pl);
      }
      const double pk = pressure(kirchhoff(r, F));
      worst = std::max(worst, std::abs(pk - expect) / (expect + kChi * p->hardening.p_c(e_pl)));
      EXPECT_NEAR(r.plastic_volumetric_strain, e_pl, 1e-9);
      if (k == 120 || k == 320) K_peak.push_back((1 + kChi) * pc / kh(e_pl));
    }
    EXPECT_LT(worst, 1e-8);
    EXPECT_NEAR(e_pl, pl2, 1e-9);
    // The two branches are porous laws with their peak's constants: the second's modulus at
    // its peak is (p_c2 / p_c1)^m times the first's (not p_c2 / p_c1, as a fixed kappa_hat and
    // p_t ~ p_c would give, nor (p_c2 + p_t) / (p_c1 + p_t), as Abaqus's law would).
    ASSERT_EQ(K_peak.size(), 2u);
    EXPECT_GT(pc2 / pc1, 2);
    EXPECT_NEAR(K_peak[1] / K_peak[0], std::pow(pc2 / pc1, kM), 1e-9);
    // Unloaded to zero stress, the sample keeps the plastic strain only.
    const Mat3 F0 = std::exp(-zero / 3) * Mat3::Identity();
    EXPECT_NEAR(pressure(kirchhoff(m.trial(F0, 1), F0)), 0, 1e-6 * pc2);
  }
}

TEST(CamClayTied, StressIsThePotentialsGradientAtItsPlasticStrain) {
  const Vec3 e(-0.011, -0.008, -0.004);
  for (const double G : {0.0, 3e6}) {
    auto p = tied_params(G);
    for (const double k : {0.02, 0.09}) {
      const CamClayParams::Elastic el = p->elastic(e, k);
      for (int a = 0; a < 3; ++a) {
        Vec3 ep = e, em = e;
        ep[a] += 1e-7;
        em[a] -= 1e-7;
        const double d = (p->elastic_energy(ep, k) - p->elastic_energy(em, k)) / 2e-7;
        EXPECT_NEAR(d, el.tau[a], 1e-6 * el.tau.norm()) << "G " << G << " k " << k << " a " << a;
      }
      // d tau / d eps_vol_pl at fixed e, inside a segment of the hardening table.
      const double h = 1e-7;
      const Vec3 fd = (p->elastic(e, k + h).tau - p->elastic(e, k - h).tau) / (2 * h);
      EXPECT_LT((fd - el.dtau_dk).norm(), 1e-6 * fd.norm()) << "G " << G << " k " << k;
      EXPECT_GT(fd.norm(), 0);
    }
  }
}

TEST(CamClayTied, TangentMatchesFiniteDifferences) {
  // Elastic, plastic on the wet side and plastic on the dry side after an unloading.
  for (const double G : {0.0, 3e6}) {
    SCOPED_TRACE(testing::Message() << "G " << G);
    auto p = tied_params(G);
    HenckyCamClay m(p);
    const Mat3 F_el = deformation(2e-4, 1e-5, 0.3);
    EXPECT_FALSE(m.trial(F_el, 1).plastic);
    EXPECT_LT(tangent_error(m, F_el), 1e-6);
    // The loose state's elastic range is kappa_hat(p_c(0)) ln 3 = 0.002: compact in steps.
    const auto compact = [](HenckyCamClay& point, double to) {
      for (int i = 1; i <= 50; ++i) {
        point.trial(deformation(to * i / 50, 0, 0), 1);
        point.commit();
      }
    };
    compact(m, 0.05);
    const Mat3 F_wet = deformation(0.08, 0.004, 0.5);
    const MaterialResponse rw = m.trial(F_wet, 1);
    ASSERT_TRUE(rw.plastic);
    EXPECT_GT(pressure(kirchhoff(rw, F_wet)), p->a(rw.plastic_volumetric_strain));
    EXPECT_LT(tangent_error(m, F_wet), 1e-6);
    HenckyCamClay d(p);
    compact(d, 0.12);
    const double k = d.plastic_volumetric_strain(), pc = p->hardening.p_c(k);
    const CamClayParams::PorousConstants c = p->porous_constants(k);
    EXPECT_NEAR(c.tensile_limit, kChi * pc, 1e-9 * pc);
    const double back = c.kappa_hat * std::log((pc + c.tensile_limit) / (0.1 * pc + c.tensile_limit));
    const Mat3 F_un = std::exp((-0.12 + back) / 3) * Mat3::Identity();
    ASSERT_FALSE(d.trial(F_un, 1).plastic);
    d.commit();
    const Mat3 F_dry = F_un * deformation(0.0, 0.03, 0.2);
    const MaterialResponse rd = d.trial(F_dry, 1);
    ASSERT_TRUE(rd.plastic);
    EXPECT_LT(pressure(kirchhoff(rd, F_dry)), p->a(rd.plastic_volumetric_strain));
    EXPECT_LT(tangent_error(d, F_dry), 1e-6);
  }
}

TEST(CamClayTied, BadValuesAreRefusedNamingTheKey) {
  const auto refuses = [](auto edit, const char* what) {
    CamClayParams q = *tied_params();
    edit(q);
    try {
      q.validate("deck.yaml: material");
      ADD_FAILURE() << "accepted " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refuses([](CamClayParams& q) { q.porous->modulus_exponent = 1.5; }, "modulus_exponent = 1.5");
  refuses([](CamClayParams& q) { q.porous->reference_pressure = 0; }, "reference_pressure = 0 Pa");
  refuses([](CamClayParams& q) { q.porous->tensile_limit_ratio = -1; }, "tensile_limit_ratio = -1");
  refuses([](CamClayParams& q) { q.plastic = false; }, "needs a plastic material");

  // The deck: one of tensile_limit and tensile_limit_ratio; the reference pressure with m.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fe2dem_cam_clay_tied";
  std::filesystem::create_directories(dir);
  const auto read = [&](const std::string& elasticity) {
    const std::string f = (dir / "material.yaml").string();
    std::ofstream(f) << "material: {model: cam_clay, M: 0.6, elasticity: {model: porous, kappa: 0.02, e0: 0.8, "
                     << elasticity << ", nu: 0.3}, hardening: {points: [[0, 5.0e3], [0.1, 2.0e6]]}}\n";
    InputMap file = InputMap::load(f);
    InputMap m = file.map("material");
    m.string("model");
    return read_cam_clay_params(m, dir, true);
  };
  const auto p = read("tensile_limit_ratio: 0.5, modulus_exponent: 0.3, reference_pressure: 1.0e6");
  EXPECT_EQ(p->porous->tensile_limit_ratio, 0.5);
  EXPECT_EQ(p->porous->modulus_exponent, 0.3);
  EXPECT_EQ(p->porous->reference_pressure, 1e6);
  const auto fails = [&](const std::string& elasticity, const char* what) {
    try {
      read(elasticity);
      ADD_FAILURE() << "accepted " << elasticity;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails("tensile_limit: 1.0e5, tensile_limit_ratio: 0.5", "tensile_limit_ratio");
  fails("tensile_limit_ratio: 0.5, modulus_exponent: 0.3", "reference_pressure");
  fails("tensile_limit_ratio: 0.5, modulus_exponent: 1.2, reference_pressure: 1.0e6", "modulus_exponent");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fe2dem
