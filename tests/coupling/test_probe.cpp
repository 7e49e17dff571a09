// SPDX-License-Identifier: MIT
// `fe2dem probe` on a continuum material point: Hencky elasticity in simple shear against
// its closed form, segments composed as a periodic cell's stages, porous Cam Clay
// consolidated to a pressure and then held at a lateral stress (the controls' targets
// against the closed-form porous law), isotropic load-unload cycles under stress control,
// axisymmetric stress probes of Hencky elasticity, and the deck's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "base/csv_table.h"
#include "base/error.h"
#include "coupling/probe.h"
#include "tests/macro/fe/macro_helpers.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;

struct ProbeRun {
  CsvTable table;
  nlohmann::json summary;
  double at(std::size_t row, const std::string& col) const {
    return std::stod(table.cell(table.rows().at(row), table.column(col)));
  }
};

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fe2dem_probe_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

ProbeRun run(const std::string& name, const std::string& text) {
  const fs::path d = scratch(name);
  std::ofstream(d / "probe.yaml") << text;
  const ProbeDeck deck = load_probe_deck((d / "probe.yaml").string());
  ProbeRun r{CsvTable(), run_probe(deck, d / "out", nullptr)};
  r.table = CsvTable::read((d / "out" / "probe.csv").string());
  return r;
}

constexpr double kE = 1e7, kNu = 0.25;

// Simple shear F = I + gamma e_x (x) e_z of Hencky elasticity: b = F F^T has det 1 and
// ln lambda_+ = 2 asinh(gamma / 2), so e = 1/2 ln b is deviatoric with
// e_xz = 2 asinh(gamma/2) / sqrt(gamma^2 + 4) and e_xx = -e_zz = gamma e_xz / 2; the Cauchy
// stress (J = 1) is 2 mu e.
TEST(Probe, HenckyElasticityInSimpleShearMatchesItsClosedForm) {
  const ProbeRun r = run("hencky", "material: {model: elastic, E: 1.0e7, nu: 0.25}\n"
                                   "path: {kind: simple_shear, strain: 0.6, steps: 6}\n");
  const double mu = kE / (2 * (1 + kNu));
  ASSERT_EQ(r.table.rows().size(), 7u);
  for (std::size_t k = 1; k <= 6; ++k) {
    const double g = 0.1 * double(k), exz = 2 * std::asinh(g / 2) / std::sqrt(g * g + 4);
    EXPECT_NEAR(r.at(k, "sxz"), 2 * mu * exz, 1e-9 * mu) << "gamma " << g;
    EXPECT_NEAR(r.at(k, "sxx"), mu * g * exz, 1e-9 * mu) << "gamma " << g;
    EXPECT_NEAR(r.at(k, "szz"), -mu * g * exz, 1e-9 * mu) << "gamma " << g;
    EXPECT_NEAR(r.at(k, "p"), 0, 1e-9 * mu);
    EXPECT_NEAR(r.at(k, "segment_shear_strain_xz"), g, 1e-14);
  }
  EXPECT_EQ(r.summary["point"], "elastic");
  EXPECT_FALSE(r.summary.contains("particles"));
}

// Two segments compose as the stages of a periodic cell: after a uniaxial strain eps the
// shear segment's F multiplies the compacted one, F_xz = gamma (1 - eps), and the
// segment's own shear strain is gamma.
TEST(Probe, SegmentsComposeAsACellsStages) {
  const ProbeRun r = run("segments", "material: {model: elastic, E: 1.0e7, nu: 0.25}\n"
                                     "path:\n  - {kind: oedometric, strain: 0.1, steps: 2}\n"
                                     "  - {kind: simple_shear, strain: 0.2, steps: 4}\n");
  ASSERT_EQ(r.table.rows().size(), 7u);
  EXPECT_EQ(r.at(2, "segment"), 1);
  EXPECT_NEAR(r.at(2, "eps_axial"), 0.1, 1e-14);
  EXPECT_NEAR(r.at(2, "segment_axial_strain"), 0.1, 1e-14);
  EXPECT_EQ(r.at(6, "segment"), 2);
  EXPECT_NEAR(r.at(6, "F13"), 0.2 * 0.9, 1e-14);
  EXPECT_NEAR(r.at(6, "F33"), 0.9, 1e-14);
  EXPECT_NEAR(r.at(6, "segment_shear_strain_xz"), 0.2, 1e-14);
  EXPECT_NEAR(r.at(6, "segment_axial_strain"), 0, 1e-14);
  EXPECT_NEAR(r.at(6, "eps_vol"), 0.1, 1e-14);  // simple shear keeps the volume
  EXPECT_EQ(r.summary["steps"], 6);
}

// A porous Cam Clay (kappa_hat = 0.025, p_t = 1e5 Pa) whose yield surface starts at 2e5 Pa.
constexpr const char* kPorousCamClay = R"(material:
  model: cam_clay
  elasticity: {model: porous, kappa: 0.05, e0: 1.0, tensile_limit: 1.0e5, shear_modulus: 2.0e6}
  M: 0.9
  initial_yield_pressure: 2.0e5
  hardening: {points: [[0, 1.0e4], [0.1, 1.0e6], [0.3, 1.0e8]]}
)";

// Porous elasticity, Kirchhoff p = p_t ((J)^(-1/kappa_hat) - 1) on the hydrostatic axis, so
// the Cauchy mean stress is p_t (J^(-1/kappa_hat) - 1) / J: the consolidated stretch must
// give the asked pressure through it. Its yield surface starts at that pressure, so the
// consolidation is elastic; the triaxial segment then holds the lateral stress.
TEST(Probe, PorousCamClayIsConsolidatedAndHeldAtItsLateralStress) {
  const ProbeRun r = run("porous", std::string(kPorousCamClay) + R"(consolidate: {pressure: 2.0e5, steps: 4}
path: {kind: triaxial, strain: 0.05, steps: 5, lateral_stress: 2.0e5}
)");
  const nlohmann::json& c = r.summary["consolidation"];
  const double J = std::pow(c["stretch"].get<double>(), 3), kappa_hat = 0.05 / 2;
  EXPECT_NEAR(1e5 * (std::pow(J, -1 / kappa_hat) - 1) / J, 2e5, 1e-6);
  EXPECT_NEAR(c["pressure_Pa"].get<double>(), 2e5, 1e-3);
  EXPECT_NEAR(r.at(0, "p"), 2e5, 1e-3);
  EXPECT_NEAR(r.at(0, "eps_vol"), 0, 1e-14);  // the path starts at the consolidated state
  for (std::size_t k = 1; k <= 5; ++k) {
    EXPECT_NEAR(-0.5 * (r.at(k, "sxx") + r.at(k, "syy")), 2e5, 1e-3) << k;
    EXPECT_NEAR(r.at(k, "eps_axial"), 0.01 * double(k), 1e-14);
  }
  EXPECT_GT(r.at(5, "q"), 0.5 * 0.9 * r.at(5, "p"));  // it yields towards the critical state
  EXPECT_GT(r.at(5, "plastic_volumetric_strain"), r.at(0, "plastic_volumetric_strain"));
}

// Isotropic load-unload cycles under stress control on the same porous Cam Clay: every step
// at its mean stress (linear in the step within a segment); the unloading from 8e5 to 2e5 Pa
// elastic, J_trough / J_peak = ((1 + tau_trough / p_t) / (1 + tau_peak / p_t))^-kappa_hat in
// the Kirchhoff pressure tau = J p; the reloading to the same peak back on the same J (a
// yield surface remembers its peak: no strain accumulates from one cycle to the next).
TEST(Probe, IsotropicCyclesUnderStressControlFollowThePorousLawAndDoNotRatchet) {
  const ProbeRun r = run("cycles", std::string(kPorousCamClay) + R"(consolidate: {pressure: 2.0e5, steps: 2}
path:
  - {kind: isotropic, pressure: 8.0e5, steps: 3}
  - {kind: isotropic, pressure: 2.0e5, steps: 3}
  - {kind: isotropic, pressure: 8.0e5, steps: 3}
  - {kind: isotropic, pressure: 2.0e5, steps: 3}
)");
  ASSERT_EQ(r.table.rows().size(), 13u);
  for (std::size_t k = 1; k <= 12; ++k) {
    const int i = int(k - 1) % 3 + 1, seg = int(k - 1) / 3;  // step i of segment seg
    const double from = seg % 2 ? 8e5 : 2e5, to = seg % 2 ? 2e5 : 8e5;
    EXPECT_NEAR(r.at(k, "p"), from + (to - from) * i / 3, 1e-3) << k;
    EXPECT_NEAR(r.at(k, "q"), 0, 1e-6) << k;
  }
  const double kappa_hat = 0.05 / 2, pt = 1e5;
  // J from the undeformed state: the consolidation's times the path's.
  const double Jc = std::pow(r.summary["consolidation"]["stretch"].get<double>(), 3);
  const auto J = [&](std::size_t k) { return Jc * (1 - r.at(k, "eps_vol")); };
  const double tau_peak = 8e5 * J(3), tau_trough = 2e5 * J(6);
  EXPECT_NEAR(J(6) / J(3), std::pow((1 + tau_trough / pt) / (1 + tau_peak / pt), -kappa_hat), 1e-9);
  EXPECT_GT(r.at(3, "plastic_volumetric_strain"), r.at(0, "plastic_volumetric_strain") + 0.01);
  EXPECT_NEAR(r.at(6, "plastic_volumetric_strain"), r.at(3, "plastic_volumetric_strain"), 1e-12);
  EXPECT_NEAR(J(9), J(3), 1e-9);
  EXPECT_NEAR(J(12), J(6), 1e-9);
}

// Axisymmetric stress probes of Hencky elasticity (bulk modulus Kb, shear modulus mu): from
// the unstressed state to (p, q) = (2e5, 1e5) Pa, then to (1e5, -5e4) (extension), three
// steps each: every step at its (p, q) target (linear in the step), F = diag(l, l, a), and
// the stretches Hencky's, J p = -Kb ln J and J q = 2 mu (ln l - ln a).
TEST(Probe, StressProbesReachTheirTargetsWithHenckysStretches) {
  const ProbeRun r = run("stress", "material: {model: elastic, E: 1.0e7, nu: 0.25}\n"
                                   "path:\n  - {kind: stress, p: 2.0e5, q: 1.0e5, steps: 3}\n"
                                   "  - {kind: stress, p: 1.0e5, q: -5.0e4, steps: 3}\n");
  const double Kb = kE / (3 * (1 - 2 * kNu)), mu = kE / (2 * (1 + kNu));
  ASSERT_EQ(r.table.rows().size(), 7u);
  for (std::size_t k = 1; k <= 6; ++k) {
    const double p = k <= 3 ? 2e5 * double(k) / 3 : 2e5 - 1e5 * double(k - 3) / 3;
    const double q = k <= 3 ? 1e5 * double(k) / 3 : 1e5 - 1.5e5 * double(k - 3) / 3;
    EXPECT_NEAR(r.at(k, "p"), p, 1e-3) << k;
    EXPECT_NEAR(0.5 * (r.at(k, "sxx") + r.at(k, "syy")) - r.at(k, "szz"), q, 1e-3) << k;
    EXPECT_NEAR(r.at(k, "sxx"), r.at(k, "syy"), 1e-6) << k;
    EXPECT_EQ(r.at(k, "F12"), 0);
    EXPECT_NEAR(r.at(k, "F11"), r.at(k, "F22"), 1e-14);
    const double l = r.at(k, "F11"), a = r.at(k, "F33"), J = l * l * a;
    EXPECT_NEAR(J * p, -Kb * std::log(J), 1e-2) << k;  // the control stops within 1e-9 of 2e5 Pa
    EXPECT_NEAR(J * q, 2 * mu * (std::log(l) - std::log(a)), 1e-2) << k;
  }
}

// A table segment from a CSV file (a macro run's history.csv of one point, say): every row
// a step, F relative to the first row.
TEST(Probe, ATableSegmentFromAFileIsRelativeToItsFirstRow) {
  const fs::path d = scratch("table_file");
  std::ofstream(d / "h.csv") << "step,F11,F12,F13,F21,F22,F23,F31,F32,F33,p\n"
                                "0,1,0,0,0,1,0,0,0,0.9,1\n1,1,0,0.09,0,1,0,0,0,0.9,1\n2,1,0,0.09,0,1,0,0,0,0.81,1\n";
  std::ofstream(d / "probe.yaml") << "material: {model: elastic, E: 1.0e7, nu: 0.25}\n"
                                     "path: {kind: table, file: h.csv}\n";
  run_probe(load_probe_deck((d / "probe.yaml").string()), d / "out", nullptr);
  const CsvTable t = CsvTable::read((d / "out/probe.csv").string());
  ASSERT_EQ(t.rows().size(), 3u);
  const auto at = [&](std::size_t r, const char* c) { return std::stod(t.cell(t.rows()[r], t.column(c))); };
  EXPECT_NEAR(at(1, "F13"), 0.1, 1e-14);
  EXPECT_NEAR(at(1, "F33"), 1, 1e-14);
  EXPECT_NEAR(at(2, "F13"), 0.1, 1e-14);
  EXPECT_NEAR(at(2, "F33"), 0.9, 1e-14);
  std::ofstream(d / "bad.csv") << "F11,F12,F13,F21,F22,F23,F31,F32,F33\n1,0,0,0,1,0,0,0,1\n1,0,0,0,1,0,0,0,-1\n";
  std::ofstream(d / "probe.yaml") << "material: {model: elastic, E: 1.0e7, nu: 0.25}\n"
                                     "path: {kind: table, file: bad.csv}\n";
  try {
    (void)load_probe_deck((d / "probe.yaml").string());
    ADD_FAILURE() << "a history with det F < 0 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
}

TEST(Probe, ADeckWithTwoPointsOrAnRveCheckOnAMaterialIsRefused) {
  const fs::path d = scratch("bad");
  const auto refused = [&](const std::string& text, const std::string& needle) {
    std::ofstream(d / "bad.yaml") << text;
    try {
      (void)load_probe_deck((d / "bad.yaml").string());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  };
  const std::string path = "path: {kind: isotropic, strain: 0.01, steps: 1}\n";
  refused("material: {model: elastic, E: 1.0e7, nu: 0.25}\nrve: {deck: x.yaml}\n" + path, "rve");
  refused("material: {model: elastic, E: 1.0e7, nu: 0.25}\ntangent_check_every: 2\n" + path, "tangent_check_every");
  refused("material: {model: elastic, E: 1.0e7, nu: 0.25}\nconsolidate: {pressure: -1}\n" + path, "consolidate.pressure");
  refused("material: {include: none.yaml}\n" + path, "none.yaml");
  refused("material: {model: elastic, E: 1.0e7, nu: 0.25}\npath: [{kind: shear, strain: 0.1, steps: 1}]\n", "path[0].kind");
}

// A probe of a DEM RVE keeps the sample it prepared (rve_sample.h5) as it read it, before
// initialising it, so that a probe given that file as `sample:` repeats the first bit for
// bit (fe2dem calibrate runs every target but the first from its seed's kept sample). The
// initialised state, which was kept before, carries one more evaluation of the contacts
// (their tangential springs moved on by a step), and the packing's response departed:
// 2e-5 of p at the first record, 4 % of the axial strain at the last (500 particles).
TEST(Probe, AKeptRveSampleRepeatsTheProbeThatPreparedIt) {
  const fs::path d = scratch("kept_sample");
  const std::string deck = std::string(FE2DEM_SOURCE_DIR) + "/inputs/rve/probe_yield.yaml";
  const std::vector<std::string> small = {
      "rve.set=[\"sample.generate.seed=1\",\"sample.generate.count=100\",\"boundary.periodic.box=[0.05,0.05,0.05]\","
      "\"stages[0].duration=1\",\"stages[1].duration=0.5\",\"stages[2].duration=0.5\",\"stages[3].duration=1\","
      "\"stages[4].duration=1\"]",
      "rve.inertial_number=0.1", "rve.hold.max_steps=1000", "path[0].pressure=9.0e5", "path[0].steps=1",
      "path[1].pressure=7.0e5", "path[2].steps=2"};
  const nlohmann::json first = run_probe(load_probe_deck(deck, small), d / "first", nullptr);
  ASSERT_TRUE(fs::exists(d / "first/rve_sample.h5"));
  std::vector<std::string> again = small;
  again.push_back("rve.sample=" + (d / "first/rve_sample.h5").string());
  const nlohmann::json second = run_probe(load_probe_deck(deck, again), d / "second", nullptr);
  EXPECT_TRUE(first["sample_prepared_here"].get<bool>());
  EXPECT_FALSE(second["sample_prepared_here"].get<bool>());
  const std::string a = test::slurp(d / "first/probe.csv"), b = test::slurp(d / "second/probe.csv");
  EXPECT_GT(a.size(), 500u);  // a header and 5 records
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace fe2dem
