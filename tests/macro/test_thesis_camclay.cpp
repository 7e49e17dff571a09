// SPDX-License-Identifier: MIT
// The thesis's Abaqus study (section 6.4, Figs. 40-42) with inputs/thesis/camclay_one_element.yaml:
// a higher M gives higher stress, a lower beta higher stress, K has no effect on the
// uniaxial-strain loading path, and E sets the unloading slope (the confined modulus).
#include <gtest/gtest.h>

#include <petscsys.h>

#include <filesystem>

#include "macro/fe/deck.h"
#include "macro/fe/run.h"
#include "base/csv_table.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;

struct Result {
  double peak = 0;
  double unloading_slope = 0;  ///< d(-szz)/d(eps_vol) over the first unloading steps
};

Result run(const std::vector<std::string>& overrides, const std::string& name) {
  const std::string deck_file = std::string(FE2DEM_SOURCE_DIR) + "/inputs/thesis/camclay_one_element.yaml";
  const MacroDeck deck = load_macro_deck(deck_file, overrides);
  MacroRunOptions opt;
  opt.out = fs::temp_directory_path() / ("fe2dem_thesis_camclay_" + name);
  fs::remove_all(opt.out);
  const nlohmann::json s = run_macro(deck, opt, PETSC_COMM_WORLD);
  Result r;
  r.peak = s["peak_compressive_stress_Pa"].get<double>();
  const CsvTable t = CsvTable::read((opt.out / "curve.csv").string());
  const int ct = t.column("time"), cs = t.column("szz"), ce = t.column("eps_vol");
  // Rows at t = 1 (end of loading) and t = 1.01 (first unloading step).
  const CsvTable::Row *a = nullptr, *b = nullptr;
  for (const auto& row : t.rows()) {
    const double time = t.number(row, ct, -1, 1e9);
    if (std::abs(time - 1.0) < 1e-9) a = &row;
    if (std::abs(time - 1.01) < 1e-9) b = &row;
  }
  EXPECT_TRUE(a && b);
  if (a && b)
    r.unloading_slope = (t.number(*a, cs, -1e300, 1e300) - t.number(*b, cs, -1e300, 1e300)) /
                        (t.number(*b, ce, -1, 1) - t.number(*a, ce, -1, 1));
  fs::remove_all(opt.out);
  return r;
}

TEST(ThesisCamClay, HigherMGivesHigherStress) {
  const double p06 = run({"material.M=0.6"}, "M06").peak, p10 = run({"material.M=1.0"}, "M10").peak,
               p14 = run({"material.M=1.4"}, "M14").peak;
  EXPECT_LT(p06, p10);
  EXPECT_LT(p10, p14);
  EXPECT_GT(p14 / p06, 1.05);
}

TEST(ThesisCamClay, LowerBetaGivesHigherStress) {
  const double b05 = run({"material.beta=0.5"}, "b05").peak, b10 = run({"material.beta=1.0"}, "b10").peak,
               b15 = run({"material.beta=1.5"}, "b15").peak;
  EXPECT_GT(b05, b10);
  EXPECT_GT(b10, b15);
}

TEST(ThesisCamClay, KHasNoEffectOnTheUniaxialPath) {
  // Uniaxial compression is triaxial compression, where g(K) = 1.
  const double k08 = run({"material.K=0.8"}, "K08").peak, k10 = run({"material.K=1.0"}, "K10").peak;
  EXPECT_NEAR(k08, k10, 1e-9 * k10);
}

TEST(ThesisCamClay, ESetsTheUnloadingSlope) {
  // Elastic unloading in a confined element: Kirchhoff stress tau = Mc ln(lambda) with the
  // confined modulus Mc = E (1 - nu)/((1 + nu)(1 - 2 nu)), Cauchy sigma = tau / J and
  // J = lambda = 1 - eps, so d sigma / d eps = Mc / J^2 (+ tau / J^2, small): at the
  // turning point J = 0.8, a factor 1/0.64 whatever E.
  const double nu = 0.3;
  std::vector<double> ratio;
  for (const double E : {3e8, 1e9, 3e9}) {
    const Result r = run({"material.E=" + std::to_string(E)}, "E" + std::to_string(int(E / 1e8)));
    const double Mc = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
    ratio.push_back(r.unloading_slope / Mc);
  }
  for (double q : ratio) EXPECT_NEAR(q, 1 / 0.64, 0.03 / 0.64);
}

}  // namespace
}  // namespace fe2dem
