// SPDX-License-Identifier: MIT
// FE2: the macro solver with a DEM RVE at every Gauss point, against `probe` on the same
// RVE and path.
#include <gtest/gtest.h>

#include <fstream>

#include "coupling/probe.h"
#include "macro/fe/deck.h"
#include "macro/fe/run.h"
#include "micro/io/csv_table.h"
#include "tests/coupling/rve_helpers.h"
#include "tests/macro/fe/macro_helpers.h"

namespace fe2dem {
namespace {

std::vector<std::string> rve_sets(const std::string& prefix) {
  (void)test::small_sample();
  return {prefix + ".sample=" + (test::small_sample_dir() / "final.h5").string(),
          prefix + ".set=[\"sample.generate.count=100\",\"boundary.periodic.box=[0.032,0.032,0.032]\"]"};
}

// One element in a frictionless rigid mold (every dof prescribed): each Gauss point goes
// through F = diag(1, 1, 1 - eps) exactly as the probe's oedometric path, so the macro
// stress is the probe's.
TEST(Fe2, OneElementCompactionGivesTheProbesStress) {
  const std::string src = FE2DEM_SOURCE_DIR;
  auto sets = rve_sets("material");
  sets.push_back("steps.end_time=0.1");
  const MacroDeck deck = load_macro_deck(src + "/inputs/examples/fe2_one_element.yaml", sets);
  MacroRunOptions opt;
  opt.out = test::scratch("fe2_one_element");
  const nlohmann::json m = run_macro(deck, opt, PETSC_COMM_WORLD);
  EXPECT_EQ(m["rve"]["particles"].get<int>(), 100);

  auto psets = rve_sets("rve");
  psets.insert(psets.end(), {"path.strain=0.02", "path.steps=2", "tangent_check_every=0"});
  const ProbeDeck pd = load_probe_deck(src + "/inputs/rve/probe_oedometric.yaml", psets);
  const auto pout = test::scratch("fe2_probe");
  run_probe(pd, pout, nullptr);

  const CsvTable macro = CsvTable::read((opt.out / "curve.csv").string());
  const CsvTable probe = CsvTable::read((pout / "probe.csv").string());
  ASSERT_EQ(macro.rows().size(), 3u);
  ASSERT_EQ(probe.rows().size(), 3u);
  for (const char* c : {"sxx", "syy", "szz", "sxy"}) {
    const int cm = macro.column(c), cp = probe.column(c);
    for (std::size_t k = 0; k < 3; ++k) {
      const double a = macro.number(macro.rows()[k], cm, -1e12, 1e12);
      const double b = probe.number(probe.rows()[k], cp, -1e12, 1e12);
      EXPECT_NEAR(a, b, 1e-6 * std::abs(b) + 1e-3) << c << " at step " << k;
    }
  }
}

}  // namespace
}  // namespace fe2dem
