// SPDX-License-Identifier: MIT
// The macro solver on 1 and 2 MPI ranks (mpiexec on the fe2dem binary), Cam Clay and FE2:
// the same curves, reactions and volume averages, to a tolerance set by the Newton
// tolerance (the ranks sum the residual in a different order, so the iterates differ at
// round-off).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "base/csv_table.h"

namespace {

namespace fs = std::filesystem;

/// A clean environment for child runs: this test process is itself an MPI singleton
/// (PETSc), whose variables would make mpiexec (and fe2dem) fail.
std::string clean_env() {
  return "env -i PATH=\"$PATH\" HOME=\"$HOME\" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ";
}

/// Runs `fe2dem macro` on n ranks with the given deck (under inputs/examples) and --set
/// options (each already quoted for the shell).
fs::path run_ranks(int n, const std::string& example, const std::string& sets) {
  const fs::path out = fs::temp_directory_path() / ("fe2dem_ranks_" + example + "_" + std::to_string(n));
  fs::remove_all(out);
  const std::string deck = std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/" + example + ".yaml";
  const std::string cmd = clean_env() + FE2DEM_MPIEXEC +
      " --oversubscribe -np " + std::to_string(n) + " " + FE2DEM_BINARY + " macro '" + deck +
      "' --out '" + out.string() + "' --quiet " + sets + " > '" + out.string() + ".log' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return out;
}

/// Compares the curves of two runs (`file`: curve.csv or history.csv): every column but the
/// iteration counts to `rtol` of the run's largest force / stress (or of the value itself).
void expect_same_curves(const fs::path& a, const fs::path& b, double rtol, const std::string& file = "curve.csv") {
  std::ifstream sb(b / "summary.json");
  ASSERT_TRUE(sb.good());
  EXPECT_EQ(nlohmann::json::parse(sb)["mesh"]["ranks"].get<int>(), 2);
  const fe2dem::CsvTable ta = fe2dem::CsvTable::read((a / file).string());
  const fe2dem::CsvTable tb = fe2dem::CsvTable::read((b / file).string());
  ASSERT_EQ(ta.header(), tb.header());
  ASSERT_EQ(ta.rows().size(), tb.rows().size());
  // Scales: the largest force and the largest stress of the run (components that vanish by
  // symmetry are compared against these).
  double fmax = 0, smax = 0;
  const auto is_force = [](const std::string& c) { return c.find("_f") != std::string::npos; };
  const auto is_stress = [](const std::string& c) {
    return c == "sxx" || c == "syy" || c == "szz" || c == "syz" || c == "sxz" || c == "sxy" ||
           c == "p" || c == "q";
  };
  for (std::size_t j = 0; j < ta.header().size(); ++j)
    for (const auto& r : ta.rows()) {
      const double v = std::abs(std::stod(ta.cell(r, int(j))));
      if (is_force(ta.header()[j])) fmax = std::max(fmax, v);
      if (is_stress(ta.header()[j])) smax = std::max(smax, v);
    }
  if (file == "curve.csv") ASSERT_GT(fmax, 0);
  ASSERT_GT(smax, 0);
  for (std::size_t j = 0; j < ta.header().size(); ++j) {
    const std::string& c = ta.header()[j];
    if (c == "iterations") continue;  // may differ by one where a step ends at the tolerance
    for (std::size_t i = 0; i < ta.rows().size(); ++i) {
      const double x = std::stod(ta.cell(ta.rows()[i], int(j)));
      const double y = std::stod(tb.cell(tb.rows()[i], int(j)));
      const double scale = is_force(c) ? fmax : is_stress(c) ? smax : std::max(1.0, std::abs(x));
      if (std::isnan(x) && std::isnan(y)) continue;  // e.g. eps_vol_plastic of an RVE
      EXPECT_NEAR(x, y, rtol * scale) << c << " at row " << i;
    }
  }
}

/// Runs an example on 1 and 2 ranks and compares their curve.csv (and `file2` if given).
void expect_ranks_agree(const std::string& example, const std::string& sets, double rtol,
                        const std::string& file2 = "") {
  const fs::path a = run_ranks(1, example, sets), b = run_ranks(2, example, sets);
  expect_same_curves(a, b, rtol);
  if (!file2.empty()) expect_same_curves(a, b, rtol, file2);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(MacroRanks, OneAndTwoRanksGiveTheSameCurves) {
  // History points at opposite corners: their cells on different ranks.
  const std::string sets = "--set 'mesh.box.cells=[4,4,3]' --set steps.end_time=0.5 "
                           "--set 'history=[{name: a, at: [0, 0, 0]}, {name: b, at: [9, 9, 9]}]'";
  expect_ranks_agree("macro_tilted_platen", sets, 1e-8, "history.csv");
}

// F-bar couples each cell's points to its centre only: no more communication than the
// standard element's.
TEST(MacroRanks, FbarOnOneAndTwoRanksGivesTheSameCurves) {
  expect_ranks_agree("macro_tilted_platen", "--set 'mesh.box.cells=[4,4,3]' --set steps.end_time=0.5 --set element=fbar",
                     1e-8);
}

// A towed rough drum rolling over an elastic layer (the contact nodes split between the
// ranks, the drum's unknowns coupling them): the same curves to the Newton tolerance.
TEST(MacroRanks, DrumOnOneAndTwoRanksGivesTheSameCurves) {
  expect_ranks_agree("roller_elastic_layer", "--set drum.path.passes=1 --set steps.end_time=0.1", 1e-7);
}

// A drum with a mass, vibrating until it jumps (test_drum_inertia.cpp): its equation of
// motion from the ranks' sums, in contact and in flight.
TEST(MacroRanks, AJumpingDrumOnOneAndTwoRanksGivesTheSameCurves) {
  expect_ranks_agree("roller_elastic_layer",
                     "--set drum.path.passes=1 --set drum.friction=0 --set drum.mass=1500 "
                     "--set 'drum.vibration={force_amplitude: 40.0e3, frequency: 30}' "
                     "--set 'steps={end_time: 0.085, dt: 8.0e-4, dt_max: 8.0e-4}'",
                     1e-7);
}

// FE2 on two cells, each on its own rank with its 8 RVEs (the stick-state triaxial case of
// tests/coupling/test_fe2.cpp; the sample is read on rank 0 and broadcast). Newton stops
// within 3e-4 of the element forces (3 x the hold tolerance), and the ranks' iterates
// differ at round-off (MUMPS on 1 and 2 ranks), so the curves agree to that tolerance, not
// bitwise (measured: 3e-7 of the largest force).
TEST(MacroRanks, Fe2OnOneAndTwoRanksGivesTheSameCurves) {
  const fs::path sample = fs::temp_directory_path() / "fe2dem_ranks_fe2_sample";
  fs::remove_all(sample);
  const std::string prep = clean_env() + FE2DEM_BINARY + " dem '" + FE2DEM_SOURCE_DIR +
                           "/inputs/rve/sample.yaml' --out '" + sample.string() +
                           "' --quiet --set sample.generate.count=100 --set "
                           "'boundary.periodic.box=[0.032,0.032,0.032]'";
  ASSERT_EQ(std::system(prep.c_str()), 0) << prep;
  const std::string sets =
      "--set 'mesh.box.cells=[2,1,1]' --set material.sample='" + (sample / "final.h5").string() +
      "' --set 'material.set=[\"sample.generate.count=100\",\"boundary.periodic.box=[0.032,0.032,0.032]\","
      "\"species.particle.sliding.mu=1\"]' "
      "--set boundary[3].traction.x=-7e5 --set boundary[4].traction.y=-7e5 "
      "--set steps.end_time=0.025 --set steps.dt=0.025 --set 'material.adaptive={strain: 0}'";
  const fs::path a = run_ranks(1, "fe2_one_element_triaxial", sets);
  const fs::path b = run_ranks(2, "fe2_one_element_triaxial", sets);
  std::ifstream sb(b / "summary.json");
  ASSERT_TRUE(sb.good());
  const nlohmann::json jb = nlohmann::json::parse(sb);
  EXPECT_EQ(jb["mesh"]["ranks"].get<int>(), 2);
  EXPECT_EQ(jb["rve"]["particles"].get<int>(), 100);
  expect_same_curves(a, b, 1e-4);
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove_all(sample);
}

}  // namespace
