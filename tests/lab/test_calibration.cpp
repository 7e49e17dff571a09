// SPDX-License-Identifier: MIT
// Cam Clay calibration (lab/calibration.h) given Cam Clay "measurements": the hydrostatic
// and triaxial tests of porous-elastic Cam Clay points, recorded as the DEM records them,
// analysed by the laboratory's analyses and calibrated; the parameters must come back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "lab/calibration.h"
#include "lab/protocols.h"
#include "tests/lab/camclay_measurements.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / "fe2dem_calibration";
  fs::create_directories(d);
  return d / name;
}

// One "seed" of Cam Clay measurements: its hydrostatic test and its drained triaxials at
// runs.pressures, analysed as the DEM's are (files tagged `tag`).
void add_camclay_seed(CalibrationRuns& runs, const std::shared_ptr<CamClayParams>& c, const std::string& tag) {
  runs.triaxial.resize(runs.pressures.size());
  runs.hydrostatic.push_back(analyse_hydrostatic(test::camclay_hydrostatic(c, 0.25), 41, scratch("h" + tag + ".csv"),
                                                 scratch("t" + tag + ".csv"), scratch("tp" + tag + ".csv")));
  for (std::size_t i = 0; i < runs.pressures.size(); ++i)
    runs.triaxial[i].push_back(analyse_triaxial(test::camclay_triaxial(c, runs.pressures[i], 0.6, 300),
                                                scratch("x" + tag + std::to_string(i) + ".csv")));
}

// Two "seeds" that differ in kappa (0.010 and 0.011; p_t = 20 kPa, G = 30 MPa), M = 0.9, triaxials at
// 3e5, 6e5 and 1e6 Pa: kappa's mean and scatter, p_t, e0, the hardening table, and the
// critical state line (M, no cohesion) must be those of the models.
TEST(Calibration, RecoversCamClayFromItsOwnTests) {
  const double M = 0.9;
  const std::vector<double> kappas = {0.010, 0.011}, pressures = {3e5, 6e5, 1e6};
  CalibrationRuns runs;
  runs.pressures = pressures;
  for (std::size_t s = 0; s < kappas.size(); ++s)
    add_camclay_seed(runs, test::porous_cam_clay(kappas[s], M, 2e4, 3e7), std::to_string(s));
  // A further hydrostatic test (a stiffer sample, kappa = 0.005 in both seeds) makes a
  // material of its own with the same critical state.
  runs.further_hydrostatic.emplace_back("stiff", std::vector<nlohmann::json>{});
  for (int s = 0; s < 2; ++s)
    runs.further_hydrostatic.back().second.push_back(
        analyse_hydrostatic(test::camclay_hydrostatic(test::porous_cam_clay(0.005, M, 2e4, 3e7), 0.25), 41,
                            scratch("fh.csv"), scratch("ft.csv"), scratch("ftp.csv")));
  const nlohmann::json j = calibrate_cam_clay(runs, CalibrationOptions{0.3, 11});
  ASSERT_EQ(j["further_hydrostatic"].size(), 1u);
  const nlohmann::json& fh = j["further_hydrostatic"][0];
  EXPECT_EQ(fh["name"], "stiff");
  EXPECT_NEAR(fh["material"]["elasticity"]["kappa"].get<double>(), 0.005, 1e-8);
  EXPECT_EQ(fh["material"]["M"], j["material"]["M"]);
  EXPECT_EQ(fh["material"]["tensile_strength"], j["material"]["tensile_strength"]);
  const nlohmann::json& pe = j["porous_elasticity"];
  EXPECT_NEAR(pe["kappa"]["mean"].get<double>(), 0.0105, 1e-7);
  EXPECT_NEAR(pe["kappa"]["sd"].get<double>(), 0.001 / std::sqrt(2.0), 1e-7);
  EXPECT_NEAR(pe["e0"]["mean"].get<double>(), 0.8, 1e-9);
  EXPECT_NEAR(pe["tensile_limit_Pa"]["mean"].get<double>(), 2e4, 20);
  // The critical state line: M within 0.5 %, the cohesion below 0.5 % of the confinements
  // (the last quarter of 0.6 axial strain is not quite at the critical state).
  const nlohmann::json& cs = j["critical_state"];
  EXPECT_NEAR(cs["M"]["mean"].get<double>(), M, 5e-3 * M);
  EXPECT_LT(std::abs(cs["cohesion_Pa"]["mean"].get<double>()), 5e-3 * pressures[0]);
  for (const auto& p : cs["per_confinement"]) {
    EXPECT_NEAR(p["M_love_weber"]["mean"].get<double>(), M, 5e-3 * M) << p["confinement_Pa"];
    EXPECT_NEAR(p["M_walls"]["mean"].get<double>(), M, 5e-3 * M) << p["confinement_Pa"];
  }
  // The material's hardening: the models' p_c at the grid's plastic strains, within what
  // resampling a seed's 41-row table across Table 7's kinks costs (1.0 % at worst here).
  const nlohmann::json& mat = j["material"];
  EXPECT_EQ(mat["elasticity"]["model"], "porous");
  const auto c = test::porous_cam_clay(0.01, M, 2e4);
  const nlohmann::json& pts = mat["hardening"]["points"];
  ASSERT_EQ(pts.size(), 11u);
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double e = pts[k][0].get<double>(), expect = c->hardening.p_c(e);
    EXPECT_NEAR(pts[k][1].get<double>(), expect, 1.5e-2 * expect) << "point " << k + 1;
  }
  // The material is one that Cam Clay accepts.
  CamClayParams q;
  q.porous = PorousElasticity{mat["elasticity"]["kappa"].get<double>(), mat["elasticity"]["e0"].get<double>(),
                              mat["elasticity"]["tensile_limit"].get<double>(),
                              mat["elasticity"]["shear_modulus"].get<double>()};
  q.M = mat["M"].get<double>();
  std::vector<double> eps, pc;
  for (const auto& r : pts) {
    eps.push_back(r[0].get<double>());
    pc.push_back(r[1].get<double>());
  }
  q.hardening = HardeningTable(eps, pc, "calibrated");
  EXPECT_NO_THROW(q.validate("calibrated"));
}

// Yield probes of two "seeds" of a Cam Clay with beta = 0.6, K = 0.85 and a plastic potential
// of slope flow_M = 1.4 (M = 0.9, Table 7's hardening) beside its hydrostatic and triaxial
// tests: the material gets their beta, K and flow_M (each seed's surface fitted with that
// seed's M from the critical state line; flow_M 3-4 % low at 24 steps a probe,
// tests/lab/test_yield_surface.cpp), no longer "not identified"; a probe that stops before
// yielding is counted as not found.
// Two "seeds" whose porous law is tied to the yield pressure (p_t/p_c = 0.5 and 0.6, m = 0.4,
// kappa = 0.02 at 1 MPa), hydrostatic tests with two cycles: with `elasticity: tied` the
// material carries chi's mean, m and kappa at the seeds' reference pressure, and the
// hardening table is the models' p_c.
TEST(Calibration, RecoversAnElasticityTiedToTheYieldPressure) {
  CalibrationRuns runs;
  runs.pressures = {6e5};
  runs.triaxial.resize(1);
  for (const double chi : {0.5, 0.6}) {
    auto c = test::porous_cam_clay(0.02, 0.9);
    c->porous->tensile_limit = 0;
    c->porous->tensile_limit_ratio = chi;
    c->porous->modulus_exponent = 0.4;
    c->porous->reference_pressure = 1e6;
    c->validate("test");
    const std::string tag = "tied" + std::to_string(chi);
    runs.hydrostatic.push_back(analyse_hydrostatic(test::camclay_hydrostatic(c, 0.25, {0.10, 0.18}), 41,
                                                   scratch("h" + tag + ".csv"), scratch("t" + tag + ".csv"),
                                                   scratch("tp" + tag + ".csv")));
    runs.triaxial[0].push_back(analyse_triaxial(test::camclay_triaxial(c, 6e5, 0.6, 300), scratch("x" + tag + ".csv")));
  }
  CalibrationOptions opt{0.3, 11};
  opt.tied_elasticity = true;
  const nlohmann::json j = calibrate_cam_clay(runs, opt);
  const nlohmann::json& t = j["tied_elasticity"];
  EXPECT_NEAR(t["tensile_limit_ratio"]["mean"].get<double>(), 0.55, 1e-3);
  EXPECT_NEAR(t["modulus_exponent"]["mean"].get<double>(), 0.4, 1e-3);
  const double p_ref = t["reference_pressure_Pa"].get<double>();
  EXPECT_NEAR(t["kappa"]["mean"].get<double>(), 0.02 * std::pow(p_ref / 1e6, 0.6), 1e-3 * 0.02);
  const nlohmann::json& el = j["material"]["elasticity"];
  EXPECT_EQ(el["tensile_limit_ratio"], t["tensile_limit_ratio"]["mean"]);
  EXPECT_EQ(el["reference_pressure"], p_ref);
  EXPECT_FALSE(el.contains("tensile_limit"));
  const auto c = test::porous_cam_clay(0.02, 0.9);
  const nlohmann::json& pts = j["material"]["hardening"]["points"];
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double e = pts[k][0].get<double>(), expect = c->hardening.p_c(e);
    EXPECT_NEAR(pts[k][1].get<double>(), expect, 1.5e-2 * expect) << "point " << k + 1;
  }
  // Without cycles there is no tied fit, and the calibration says why.
  CalibrationRuns plain = runs;
  plain.hydrostatic[0] = analyse_hydrostatic(test::camclay_hydrostatic(test::porous_cam_clay(0.02, 0.9), 0.25), 41,
                                             scratch("hplain.csv"), scratch("tplain.csv"), scratch("tpplain.csv"));
  try {
    calibrate_cam_clay(plain, opt);
    ADD_FAILURE() << "a tied calibration without cycles was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a factor 2 apart"), std::string::npos) << e.what();
  }
}

TEST(Calibration, YieldProbesGiveTheMaterialItsBetaKAndFlow) {
  const double M = 0.9;
  const std::vector<double> kappas = {0.010, 0.011}, pressures = {3e5, 1e6};
  const std::vector<std::pair<double, double>> targets = {{3.6e6, 0}, {3.0e6, 0.9e6}, {2.4e6, 1.6e6}, {2.4e6, -1.3e6},
                                                          {1.3e6, 1.0e5}};
  CalibrationRuns runs;
  runs.pressures = pressures;
  runs.yield_targets = targets;
  runs.yield_probes.resize(targets.size());
  for (std::size_t s = 0; s < kappas.size(); ++s) {
    auto c = test::porous_cam_clay(kappas[s], M, 2e4, 3e7);
    c->beta = 0.6;
    c->flow_stress_ratio = 0.85;
    c->flow_M = 1.4;
    const std::string tag = "y" + std::to_string(s);
    add_camclay_seed(runs, c, tag);
    const auto curves = test::camclay_yield_probes(*c, 2.4e6, 1.2e6, targets, 24, scratch("probes" + tag));
    for (std::size_t i = 0; i < targets.size(); ++i) runs.yield_probes[i].push_back(curves[i]);
  }
  const nlohmann::json j = calibrate_cam_clay(runs, CalibrationOptions{0.3, 11});
  const nlohmann::json& ys = j["yield_surface"];
  EXPECT_EQ(ys["seeds_fitted"], 2);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(ys["probes"][i]["found"], 2) << i;
  EXPECT_EQ(ys["probes"][4]["found"], 0);  // (1.3, 0.1) MPa is inside the surface
  EXPECT_NEAR(ys["beta"]["mean"].get<double>(), 0.6, 0.03 * 0.6);
  EXPECT_NEAR(ys["K"]["mean"].get<double>(), 0.85, 0.01 * 0.85);
  EXPECT_NEAR(ys["p_c_Pa"]["mean"].get<double>(), 2.4e6, 0.01 * 2.4e6);
  EXPECT_EQ(j["material"]["beta"], ys["beta"]["mean"]);
  EXPECT_EQ(j["material"]["K"], ys["K"]["mean"]);
  EXPECT_NEAR(ys["flow_M"]["mean"].get<double>(), 1.4, 0.06 * 1.4);
  EXPECT_NEAR(ys["flow_M_over_M"]["mean"].get<double>(), 1.4 / 0.9, 0.06 * 1.4 / 0.9);
  EXPECT_EQ(j["material"]["flow_M"], ys["flow_M"]["mean"]);
  for (const auto& f : ys["fits"]) EXPECT_LT(f["flow_rms_angle_deg"].get<double>(), 0.1 * f["flow_rms_angle_associated_deg"].get<double>());
  for (const auto& n : j["not_identified"]) EXPECT_EQ(n.get<std::string>().rfind("nu", 0), 0u) << n;
}

// A calibration file with two named hydrostatic tests and yield probes: the cases' names and
// overrides (the seed put into `seed_override`, each target into the probe segment's p and
// q; every target but the first reads its seed's sample from the first's run), and the errors of a repeated name and of a seed override without {seed}.
TEST(Calibration, AFileWithTwoHydrostaticTestsAndYieldProbesMakesTheirRuns) {
  const fs::path d = scratch("file");
  fs::create_directories(d);
  for (const char* f : {"h.yaml", "hp.yaml", "t.yaml"}) std::ofstream(d / f) << "# deck\n";
  std::ofstream(d / "probe.yaml") << "rve: {deck: h.yaml}\n";  // a DEM RVE's probe: its seeds' samples are shared
  const std::string head = "hydrostatic:\n  - {name: walls, deck: h.yaml}\n  - {name: periodic, deck: hp.yaml, set: [a=1]}\n"
                           "triaxial: {deck: t.yaml, confinement_keys: [c], confinements: [1, 2]}\n"
                           "seeds: {key: seed, values: [4, 5]}\nset: [n=3]\n";
  std::ofstream(d / "c.yaml") << head << "yield_points: {deck: probe.yaml, seed_override: 'rve.set[0]=s={seed}', "
                                         "segment: 3, targets: [[2.0e6, 0], [1.5e6, -5.0e5]]}\n";
  const CalibrationSpec spec = read_calibration((d / "c.yaml").string());
  EXPECT_EQ(spec.hydrostatic_name, "walls");
  ASSERT_EQ(spec.hydrostatic.size(), 2u);
  EXPECT_EQ(spec.hydrostatic[1].name, "hydrostatic_seed5");
  ASSERT_EQ(spec.further_hydrostatic.size(), 1u);
  EXPECT_EQ(spec.further_hydrostatic[0].first, "periodic");
  EXPECT_EQ(spec.further_hydrostatic[0].second[0].name, "hydrostatic_periodic_seed4");
  EXPECT_EQ(spec.further_hydrostatic[0].second[0].overrides, (std::vector<std::string>{"a=1", "n=3", "seed=4"}));
  ASSERT_EQ(spec.yield_probes.size(), 2u);
  const SweepCase& y = spec.yield_probes[1][1];
  EXPECT_EQ(y.name, "yield_2_seed5");
  EXPECT_EQ(y.command, "probe");
  EXPECT_EQ(y.overrides, (std::vector<std::string>{"rve.set[0]=s=5", "path[2].p=1500000", "path[2].q=-500000"}));
  // It reads the sample its seed's first probe prepared and kept.
  EXPECT_EQ(y.after, "yield_1_seed5");
  EXPECT_EQ(y.late_overrides, (std::vector<std::string>{"rve.sample={cases}/yield_1_seed5/rve_sample.h5"}));
  EXPECT_TRUE(spec.yield_probes[0][1].after.empty());
  const auto refused = [&](const std::string& text, const std::string& needle) {
    std::ofstream(d / "bad.yaml") << text;
    try {
      (void)read_calibration((d / "bad.yaml").string());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused("hydrostatic:\n  - {name: a, deck: h.yaml}\n  - {name: a, deck: hp.yaml}\n"
          "triaxial: {deck: t.yaml, confinement_keys: [c], confinements: [1]}\nseeds: {key: seed, values: [1]}\n",
          "hydrostatic[1].name");
  refused(head + "yield_points: {deck: probe.yaml, seed_override: 'seed=1', segment: 3, targets: [[2.0e6, 0], [1.5e6, 0]]}\n",
          "seed_override");
}

// A calibration without an unloading branch says so, naming the run.
TEST(Calibration, AHydrostaticRunWithoutUnloadingIsNamed) {
  CalibrationRuns runs;
  runs.hydrostatic.push_back({{"bulk_modulus_unloading_Pa", nullptr}});
  runs.pressures = {1e5};
  runs.triaxial = {{nlohmann::json::object()}};
  try {
    (void)calibrate_cam_clay(runs, {});
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("hydrostatic run 1 has no unloading branch"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fe2dem
