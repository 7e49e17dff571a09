// SPDX-License-Identifier: MIT
// The macro solver on 1 and 2 MPI ranks (mpiexec on the fe2dem binary): the same curves,
// reactions and volume averages, to a tolerance set by the Newton tolerance (the ranks sum
// the residual in a different order, so the iterates differ at round-off).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "micro/io/csv_table.h"

namespace {

namespace fs = std::filesystem;

fs::path run_ranks(int n) {
  const fs::path out = fs::temp_directory_path() / ("fe2dem_ranks_" + std::to_string(n));
  fs::remove_all(out);
  const std::string deck = std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/macro_tilted_platen.yaml";
  const std::string cmd =
      // A clean environment: this test process is itself an MPI singleton (PETSc), whose
      // variables would make mpiexec fail.
      "env -i PATH=\"$PATH\" HOME=\"$HOME\" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
      std::string(FE2DEM_MPIEXEC) +
      " --oversubscribe -np " + std::to_string(n) + " " + FE2DEM_BINARY + " macro '" + deck +
      "' --out '" + out.string() + "' --quiet --set 'mesh.box.cells=[4,4,3]' --set steps.end_time=0.5 > '" +
      out.string() + ".log' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return out;
}

TEST(MacroRanks, OneAndTwoRanksGiveTheSameCurves) {
  const fs::path a = run_ranks(1), b = run_ranks(2);
  std::ifstream sb(b / "summary.json");
  ASSERT_TRUE(sb.good());
  EXPECT_EQ(nlohmann::json::parse(sb)["mesh"]["ranks"].get<int>(), 2);
  const fe2dem::CsvTable ta = fe2dem::CsvTable::read((a / "curve.csv").string());
  const fe2dem::CsvTable tb = fe2dem::CsvTable::read((b / "curve.csv").string());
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
  ASSERT_GT(fmax, 0);
  ASSERT_GT(smax, 0);
  for (std::size_t j = 0; j < ta.header().size(); ++j) {
    const std::string& c = ta.header()[j];
    if (c == "iterations") continue;  // may differ by one where a step ends at the tolerance
    for (std::size_t i = 0; i < ta.rows().size(); ++i) {
      const double x = std::stod(ta.cell(ta.rows()[i], int(j)));
      const double y = std::stod(tb.cell(tb.rows()[i], int(j)));
      const double scale = is_force(c) ? fmax : is_stress(c) ? smax : std::max(1.0, std::abs(x));
      EXPECT_NEAR(x, y, 1e-8 * scale) << c << " at row " << i;
    }
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
