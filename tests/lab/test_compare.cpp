// SPDX-License-Identifier: MIT
// Curve comparison (lab/compare.h) on curves with known answers: loading sigma = A e^2 to
// e = 0.2, linear unloading at slope S; a model 10 % stiffer on loading, on another grid,
// unloading at 2 S; curves of several stages with rebased strains; piecewise-linear
// load-unload cycles against the known loop work and ratchet; and the comparison file's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "lab/compare.h"

namespace fe2dem {
namespace {

Curve curve(double A, double S, double h) {
  Curve c;
  const int n = static_cast<int>(std::lround(0.2 / h));
  for (int i = 0; i <= n; ++i) {
    const double e = 0.2 * i / n;
    c.strain.push_back(e);
    c.stress.push_back(A * e * e);
  }
  const double top = A * 0.04;
  for (double e = 0.2 - h; e > 0.2 - top / S - 0.02; e -= h) {
    c.strain.push_back(e);
    c.stress.push_back(top - S * (0.2 - e));  // on through zero, as an adhesive sample pulls
  }
  return c;
}

TEST(Compare, StressesRmsAndResidualStrainsOfKnownCurves) {
  const double A = 2.5e8, S = 2e8;
  const std::vector<Curve> curves = {curve(A, S, 1e-3), curve(1.1 * A, 2 * S, 7e-4)};
  const std::vector<double> strains = {0.05, 0.1, 0.15, 0.2};
  const nlohmann::json t = compare_curves({"reference", "model"}, curves, 0, strains);
  ASSERT_EQ(t.size(), 2u);
  const nlohmann::json& r = t[0];
  const nlohmann::json& m = t[1];
  for (std::size_t k = 0; k < strains.size(); ++k) {
    const double e = strains[k];
    EXPECT_NEAR(r["stress_at_strains_Pa"][k].get<double>(), A * e * e, 1e-9 * A * e * e);
    // Linear interpolation of c e^2 on a grid of 7e-4: at most c h^2 / 4 off.
    EXPECT_NEAR(m["stress_at_strains_Pa"][k].get<double>(), 1.1 * A * e * e, 1.1 * A * 7e-4 * 7e-4 / 4);
    EXPECT_NEAR(m["relative_to_reference_at_strains"][k].get<double>(), 0.1, 1e-4);
  }
  EXPECT_NEAR(r["rms_over_reference_peak"].get<double>(), 0.0, 1e-12);
  // RMS of 0.1 A e_i^2 over the reference's loading records e_i = 0, 0.001, ..., 0.2.
  double s2 = 0;
  for (int i = 0; i <= 200; ++i) s2 += std::pow(0.1 * A * std::pow(0.001 * i, 2), 2);
  EXPECT_NEAR(m["rms_over_reference_peak"].get<double>(), std::sqrt(s2 / 201) / (A * 0.04), 1e-4);
  EXPECT_NEAR(m["rms_log_ratio"].get<double>(), std::log(1.1), 1e-3);
  // Residual strain: where the unloading line reaches 1e-3 of the peak.
  EXPECT_NEAR(r["residual_strain"].get<double>(), 0.2 - 0.999 * A * 0.04 / S, 1e-12);
  EXPECT_NEAR(m["residual_strain"].get<double>(), 0.2 - 0.999 * 1.1 * A * 0.04 / (2 * S), 1e-12);
  EXPECT_NEAR(m["stress_peak_Pa"].get<double>(), 1.1 * A * 0.04, 1e-6);
}

TEST(Compare, ACurveIsReadWithItsScales) {
  // A displacement column read as strain (x -1/height) and the mean of two stress columns.
  const auto csv = std::filesystem::temp_directory_path() / "fe2dem_compare_curve.csv";
  std::ofstream(csv) << "top_uz,s1,s2\n0,-1,-3\n-0.002,-5,-7\nnan,1,1\n-0.004,-9,-11\n";
  CurveSpec spec;
  spec.file = csv.filename().string();
  spec.strain = "top_uz";
  spec.stress = {"s1", "s2"};
  spec.scale = -1;
  spec.strain_scale = -1 / 0.1;
  const Curve c = read_curve(csv, spec);
  ASSERT_EQ(c.strain.size(), 3u);  // the row with a non-finite strain is skipped
  EXPECT_DOUBLE_EQ(c.strain[1], 0.02);
  EXPECT_DOUBLE_EQ(c.strain[2], 0.04);
  EXPECT_DOUBLE_EQ(c.stress[0], 2);
  EXPECT_DOUBLE_EQ(c.stress[2], 10);
}

TEST(Compare, ACurveIsReadOnTheRowsOfOneStageWithItsPressure) {
  // A DEM run's last stage: its rows only, the stress ratio at the largest strain.
  const auto csv = std::filesystem::temp_directory_path() / "fe2dem_compare_stage.csv";
  std::ofstream(csv) << "stage,g,t,p\n5,0,7,9\n6,0,0,2\n6,0.1,1,2\n6,0.2,1.5,3\n7,0.3,9,9\n";
  CurveSpec spec;
  spec.file = csv.filename().string();
  spec.strain = "g";
  spec.stress = {"t"};
  spec.pressure = "p";
  spec.where_column = "stage";
  spec.where_value = 6;
  const Curve c = read_curve(csv, spec);
  ASSERT_EQ(c.strain.size(), 3u);
  ASSERT_EQ(c.pressure.size(), 3u);
  EXPECT_DOUBLE_EQ(c.strain[2], 0.2);
  EXPECT_DOUBLE_EQ(c.pressure[1], 2);
  const nlohmann::json t = compare_curves({"a"}, {c}, 0, {0.1});
  EXPECT_DOUBLE_EQ(t[0]["stress_over_pressure_at_strain_max"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(t[0]["stress_at_strains_Pa"][0].get<double>(), 1);
  // A stage the file does not have leaves no curve, and says which rows were asked for.
  spec.where_value = 8;
  try {
    (void)read_curve(csv, spec);
    ADD_FAILURE() << "a curve from no rows";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("where stage = 8"), std::string::npos) << e.what();
  }
}

TEST(Compare, SeveralStagesAreReadFromTheFirstOnesStartWithRebasedStrains) {
  // Stages 6 and 7 of a run whose volumetric strain is from its own start: from stage 6's
  // first row, 1 - V/V6 = 1 - (1 - e) / (1 - e6).
  const auto csv = std::filesystem::temp_directory_path() / "fe2dem_compare_stages.csv";
  std::ofstream(csv) << "stage,e,s\n5,0.1,1\n6,0.2,2\n6,0.28,3\n7,0.36,4\n";
  CurveSpec spec;
  spec.file = csv.filename().string();
  spec.strain = "e";
  spec.stress = {"s"};
  spec.where_column = "stage";
  spec.where_value = 6;
  spec.where_from = true;
  spec.rebase = true;
  const Curve c = read_curve(csv, spec);
  ASSERT_EQ(c.strain.size(), 3u);
  EXPECT_DOUBLE_EQ(c.strain[0], 0);
  EXPECT_NEAR(c.strain[1], 0.1, 1e-15);
  EXPECT_NEAR(c.strain[2], 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(c.stress[2], 4);
}

// Piecewise-linear cycles (stresses in MPa, every 1e-5 of strain): loading at 100 to 1,
// unloading at 400 to 0.2, reloading at `reload` to 1, unloading at 400 to 0.2, then a
// ripple of +-0.01 about 0.2 (below the 5 % reversal: no branch). On straight segments the
// trapezoid rule is exact: the loop's work is 0.6 MPa x (0.8 / reload - 0.8 / 400) and its
// ratchet strain 0.8 / reload - 0.8 / 400.
Curve cycles(double reload) {
  Curve c;
  const auto segment = [&](double slope, double to) {
    const double from = c.stress.back(), e0 = c.strain.back();
    const int n = int(std::lround(std::abs(to - from) / slope / 1e-5));
    for (int i = 1; i <= n; ++i) {
      c.stress.push_back(from + (to - from) * i / n);
      c.strain.push_back(e0 + (to - from) / slope * i / n);
    }
  };
  c.strain = {0};
  c.stress = {0};
  segment(100, 1);
  segment(400, 0.2);
  segment(reload, 1);
  segment(400, 0.2);
  for (int i = 0; i < 40; ++i) {
    c.stress.push_back(0.2 + 0.01 * std::sin(0.5 * i));
    c.strain.push_back(c.strain.back());
  }
  return c;
}

TEST(Compare, CyclesAreSplitAtTheirTurningPointsWithLoopWorkAndRatchet) {
  const nlohmann::json t = compare_cycles({"ref", "elastic"}, {cycles(200), cycles(400)}, 0, 0.05);
  ASSERT_EQ(t.size(), 2u);
  const nlohmann::json& r = t[0]["branches"];
  const nlohmann::json& m = t[1]["branches"];
  ASSERT_EQ(r.size(), 4u);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(r[1]["direction"], "unloading");
  EXPECT_NEAR(r[0]["strain_change"].get<double>(), 0.01, 1e-12);
  EXPECT_NEAR(r[1]["secant_modulus_Pa"].get<double>(), 400, 1e-9);
  EXPECT_NEAR(r[2]["secant_modulus_Pa"].get<double>(), 200, 1e-9);
  EXPECT_TRUE(r[1]["ratchet_strain"].is_null());  // an unloading closes no loop
  EXPECT_NEAR(r[2]["ratchet_strain"].get<double>(), 0.004 - 0.002, 1e-12);
  EXPECT_NEAR(r[2]["loop_work_J_per_m3"].get<double>(), 0.6 * 0.002, 1e-12);
  EXPECT_NEAR(m[2]["ratchet_strain"].get<double>(), 0, 1e-12);  // an elastic loop
  EXPECT_NEAR(m[2]["loop_work_J_per_m3"].get<double>(), 0, 1e-12);
  EXPECT_NEAR(m[2]["strain_change_vs_reference"].get<double>(), -0.5, 1e-9);
  EXPECT_NEAR(m[1]["strain_change_vs_reference"].get<double>(), 0, 1e-9);
  EXPECT_NEAR(m[1]["rms_shape_over_reference_change"].get<double>(), 0, 1e-9);
  // The reloading's shape: (s - 0.2) / 400 - (s - 0.2) / 200 at the reference's records.
  const std::size_t n = 400;  // 0.8 / 200 / 1e-5 steps
  double s2 = 0;
  for (std::size_t i = 0; i <= n; ++i) s2 += std::pow(0.8 * double(i) / double(n) / 400, 2);
  EXPECT_NEAR(m[2]["rms_shape_over_reference_change"].get<double>(), std::sqrt(s2 / double(n + 1)) / 0.004, 1e-9);
}

TEST(Compare, AStudyFileIsValidated) {
  const auto dir = std::filesystem::temp_directory_path() / "fe2dem_compare_study";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "deck.yaml") << "# a deck\n";
  const auto refused = [&](const std::string& text, const std::string& needle) {
    std::ofstream(dir / "study.yaml") << text;
    try {
      (void)read_comparison((dir / "study.yaml").string());
      ADD_FAILURE() << "accepted " << needle;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("study.yaml"), std::string::npos) << e.what();
    }
  };
  const std::string model = "  - {name: a, deck: deck.yaml, curve: {file: c.csv, strain: e, stress: s}}\n";
  refused("title: t\nreference: b\nmodels:\n" + model, "reference");
  refused("title: t\nreference: a\nmodels:\n" + model + model, "used twice");
  refused("title: t\nreference: a\nmodels:\n  - {name: a, deck: none.yaml, curve: {file: c.csv, strain: e, stress: s}}\n",
          "none.yaml");
  refused("title: t\nreference: a\nmodels:\n  - {name: a, command: mix, deck: deck.yaml, curve: {file: c.csv, strain: e, stress: s}}\n",
          "command");
  refused("title: t\nreference: a\nmodels:\n  - {name: a, deck: deck.yaml, curve: {file: c.csv, strain: e, stress: s, where: {column: k}}}\n",
          "value");
  refused("title: t\nreference: a\nstrains: [0.1, x]\nmodels:\n" + model, "strains");
  refused("title: t\nreference: a, b\nmodels:\n  - {name: 'a, b', deck: deck.yaml, curve: {file: c.csv, strain: e, stress: s}}\n",
          "without commas");
  refused("title: t\nreference: a\nmodels:\n  - {name: a, deck: deck.yaml, curve: {file: c.csv, strain: e, stress: s, strain_scale: 0}}\n",
          "strain_scale");
}

}  // namespace
}  // namespace fe2dem
