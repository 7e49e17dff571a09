// SPDX-License-Identifier: MIT
// `fe2dem macro` runs: restart from a checkpoint continues bit for bit, cut-backs recover
// from failed Newton solves, and bad decks are refused with the file, key and value.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "macro/fe/deck.h"
#include "macro/fe/run.h"
#include "base/csv_table.h"
#include "base/error.h"
#include "base/hdf5_file.h"
#include "tests/macro/fe/macro_helpers.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;

const std::string kDeck = std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/macro_tilted_platen.yaml";

nlohmann::json run(const std::vector<std::string>& sets, const fs::path& out,
                   const fs::path& restart = {}) {
  MacroRunOptions opt;
  opt.out = out;
  opt.restart = restart;
  return run_macro(load_macro_deck(kDeck, sets), opt, PETSC_COMM_WORLD);
}

TEST(MacroRun, RestartContinuesBitForBit) {
  const fs::path d = test::scratch("restart");
  const std::vector<std::string> sets = {"mesh.box.cells=[3,3,2]", "steps.end_time=0.6",
                                         "steps.checkpoint_every=4",
                                         "history=[{name: corner, at: [0, 0, 0]}, {name: far, at: [9, 9, 9]}]"};
  run(sets, d / "full");
  ASSERT_TRUE(fs::exists(d / "full/checkpoint_000004.h5"));
  // A killed run's staging folder in the restarted run's DIR goes once the run commits.
  const fs::path stale = d / "restarted" / (".partial-" + std::to_string(std::numeric_limits<int>::max()) + "-1");
  fs::create_directories(stale);
  test::write_file(stale / "curve.csv", "step\n");
  run(sets, d / "restarted", d / "full/checkpoint_000004.h5");
  EXPECT_EQ(test::slurp(d / "full/curve.csv"), test::slurp(d / "restarted/curve.csv"));
  EXPECT_EQ(test::slurp(d / "full/newton.csv"), test::slurp(d / "restarted/newton.csv"));  // the whole record
  EXPECT_EQ(test::slurp(d / "full/history.csv"), test::slurp(d / "restarted/history.csv"));
  EXPECT_FALSE(fs::exists(stale));
  // Another deck cannot continue it (the key and both values named); a later end time can.
  try {
    std::vector<std::string> other = sets;
    other.push_back("material.M=0.7");
    run(other, d / "other", d / "full/checkpoint_000004.h5");
    ADD_FAILURE() << "a restart with another M was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("material.M (checkpoint: "), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(d / "other" / "curve.csv"));
  std::vector<std::string> longer = sets;
  longer[1] = "steps.end_time=0.8";
  EXPECT_NO_THROW(run(longer, d / "longer", d / "full/checkpoint_000004.h5"));
  H5File a((d / "full/final.h5").string(), H5File::Mode::Read), b((d / "restarted/final.h5").string(), H5File::Mode::Read);
  for (const char* k : {"displacement", "material_state"})
    EXPECT_EQ(a.root().open_group("macro").read_doubles(k), b.root().open_group("macro").read_doubles(k)) << k;
}

TEST(MacroRun, CutBacksRecoverFromFailedSolves) {
  // Four Newton iterations are too few for the deck's steps (they take five): steps are
  // cut back until they converge; nothing of a failed attempt is kept, so the end state is that of a run with
  // small steps throughout (to the step-size dependence of the plastic path).
  const fs::path d = test::scratch("cutback");
  const std::vector<std::string> base = {"mesh.box.cells=[2,2,2]", "steps.end_time=0.4"};
  auto tight = base;
  tight.push_back("steps.max_iterations=4");
  const nlohmann::json s = run(tight, d / "tight");
  EXPECT_GT(s["steps"]["cutbacks"].get<long>(), 0);
  auto small = base;
  small.push_back("steps.dt=0.00625");
  small.push_back("steps.dt_max=0.00625");
  const nlohmann::json r = run(small, d / "small");
  const double pa = s["final"]["p_Pa"].get<double>(), pb = r["final"]["p_Pa"].get<double>();
  EXPECT_NEAR(pa, pb, 0.01 * pb);
}

// History points: the cell whose reference centroid is nearest, its mean F and stress at
// every step. In the thesis's mold (two cells, the top pressed down and released) each
// cell's F is diag(1, 1, 1 + u_top / h) and its stress that of the curve.
TEST(MacroRun, HistoryPointsRecordTheirCellsDeformationAndStress) {
  const fs::path d = test::scratch("history");
  MacroRunOptions opt;
  opt.out = d / "out";
  const nlohmann::json s = run_macro(
      load_macro_deck(std::string(FE2DEM_SOURCE_DIR) + "/inputs/thesis/camclay_one_element.yaml",
                      {"mesh.box.cells=[1,1,2]", "steps.end_time=1.5",
                       "history=[{name: upper, at: [0.02, 0.03, 0.09]}, {name: lower, at: [0.05, 0.05, 0.01]}]"}),
      opt, PETSC_COMM_WORLD);
  ASSERT_EQ(s["history"].size(), 2u);
  EXPECT_EQ(s["history"][0]["name"], "upper");
  EXPECT_NEAR(s["history"][0]["cell_centroid_m"][2].get<double>(), 0.075, 1e-12);
  EXPECT_NEAR(s["history"][1]["cell_centroid_m"][2].get<double>(), 0.025, 1e-12);
  const CsvTable curve = CsvTable::read((d / "out/curve.csv").string());
  const CsvTable hist = CsvTable::read((d / "out/history.csv").string());
  ASSERT_EQ(hist.rows().size(), 2 * curve.rows().size());
  const auto num = [](const CsvTable& t, std::size_t r, const std::string& c) {
    return std::stod(t.cell(t.rows()[r], t.column(c)));
  };
  for (std::size_t r = 0; r < curve.rows().size(); ++r)
    for (std::size_t k = 0; k < 2; ++k) {
      const std::size_t h = 2 * r + k;
      EXPECT_EQ(num(hist, h, "point"), double(k));
      EXPECT_EQ(num(hist, h, "step"), num(curve, r, "step"));
      EXPECT_NEAR(num(hist, h, "F33"), 1 + num(curve, r, "top_uz") / 0.1, 1e-12);
      for (const char* c : {"F11", "F22"}) EXPECT_NEAR(num(hist, h, c), 1, 1e-12) << c;
      for (const char* c : {"F12", "F13", "F23", "F31"}) EXPECT_NEAR(num(hist, h, c), 0, 1e-12) << c;
      EXPECT_NEAR(num(hist, h, "szz"), num(curve, r, "szz"), 1e-6 * std::abs(num(curve, r, "szz")) + 1e-6);
    }
}

void expect_refused(const std::string& text, const std::string& needle) {
  const fs::path d = test::scratch("refused");
  const std::string f = test::write_file(d / "bad.yaml", text);
  try {
    (void)load_macro_deck(f);
    ADD_FAILURE() << "accepted a deck with " << needle;
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(needle), std::string::npos) << m;
    EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
  }
}

TEST(MacroRun, BadDecksAreRefusedWithFileKeyAndValue) {
  const std::string mesh = "mesh: {box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [1, 1, 1]}}\n";
  const std::string steps = "steps: {end_time: 1, dt: 0.1}\n";
  const std::string bc = "boundary:\n  - {name: b, where: {z: min}, displacement: {z: 0}}\n";
  const std::string mat =
      "material: {model: cam_clay, E: 1.0e9, nu: 0.3, M: 1, K: 0.7, hardening: {points: [[0, 1], [1, 2]]}}\n";
  expect_refused(mesh + mat + bc + steps, "K");
  expect_refused(mesh + "material: {model: elastic, E: 1.0e9, nu: 0.6}\n" + bc + steps, "nu");
  expect_refused(mesh +
                     "material: {model: cam_clay, E: 1.0e9, nu: 0.3, M: 1, hardening: {points: [[0.1, 1], [1, 2]]}}\n" +
                     bc + steps,
                 "expected 0");
  expect_refused(mesh + "material: {model: elastic, E: 1.0e9, nu: 0.3, colour: red}\n" + bc + steps, "colour");
  // Porous elasticity replaces E and nu; its tensile limit is the unstressed stiffness.
  const std::string porous = "elasticity: {model: porous, kappa: 0.02, e0: 0.8, tensile_limit: 2.0e3, nu: 0.3}";
  expect_refused(mesh + "material: {model: elastic, E: 1.0e9, " + porous + "}\n" + bc + steps,
                 "expected exactly one of the keys {E, elasticity}");
  expect_refused(mesh + "material: {model: elastic, elasticity: {model: porous, kappa: 0.02, e0: 0.8, "
                        "tensile_limit: 0, nu: 0.3}}\n" + bc + steps,
                 "material.elasticity.tensile_limit");
  expect_refused(mesh + "material: {model: elastic, elasticity: {model: porous, kappa: 0.02, e0: 0.8, "
                        "tensile_limit: 1, nu: 0.3, shear_modulus: 1.0e6}}\n" + bc + steps,
                 "{shear_modulus, nu}");
  // An included material file must exist, and stand alone.
  expect_refused(mesh + "material: {include: nowhere.yaml}\n" + bc + steps, "material.include");

  const std::string elastic = "material: {model: elastic, E: 1, nu: 0}\n";
  expect_refused(mesh + elastic + bc + steps + "history: [{name: a, at: [0, 0, 0]}, {name: a, at: [1, 1, 1]}]\n",
                 "used twice");
  expect_refused(mesh + elastic + bc + steps + "history: [{name: a, at: [0, 0]}]\n", "history[0].at");
  expect_refused("mesh: {gmsh: {file: nowhere.msh}}\nmaterial: {model: elastic, E: 1, nu: 0}\n" + bc + steps,
                 "nowhere.msh");
  expect_refused(mesh + "material: {model: elastic, E: 1, nu: 0}\nboundary:\n  - {name: b, where: {w: min}, displacement: {z: 0}}\n" + steps,
                 "where");
  expect_refused(mesh + "element: fbar_2\n" + elastic + bc + steps, "expected one of: standard, fbar");
  expect_refused(mesh + "element: {fbar: 0}\n" + elastic + bc + steps, "element.fbar");
}

// `material: {include: FILE}` reads FILE's material map (paths in it relative to FILE); a
// key beside include is refused, and so is an error inside FILE, naming FILE; `set`
// changes the included keys (here the initial yield pressure, 1e5 Pa on the table's
// straight line from 1e4 to 1e6 Pa over 0.1: plastic strain 0.1 x 0.09 / 0.99).
TEST(MacroRun, AMaterialFileIsIncluded) {
  const fs::path d = test::scratch("include");
  fs::create_directories(d / "materials");
  test::write_file(d / "materials" / "table.csv", "eps_vol_pl,p_c_Pa\n0,1.0e4\n0.1,1.0e6\n");
  test::write_file(d / "materials" / "cc.yaml",
                   "# a material file\nmaterial: {model: cam_clay, M: 0.7, elasticity: {model: porous, kappa: 0.02, "
                   "e0: 0.8, tensile_limit: 2.0e3, shear_modulus: 1.0e6}, hardening: {file: table.csv}}\n");
  const std::string rest = "mesh: {box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [1, 1, 1]}}\n"
                           "boundary:\n  - {name: b, where: {z: min}, displacement: {z: 0}}\n"
                           "steps: {end_time: 1, dt: 0.1}\n";
  const MacroDeck deck = load_macro_deck(test::write_file(d / "deck.yaml", "material: {include: materials/cc.yaml}\n" + rest));
  const auto p = test::cam_clay_params(deck);
  EXPECT_EQ(p->M, 0.7);
  ASSERT_TRUE(p->porous.has_value());
  EXPECT_EQ(p->porous->shear_modulus, 1.0e6);
  EXPECT_EQ(p->hardening.p_c(0.1), 1.0e6);
  EXPECT_EQ(p->initial_plastic_strain, 0.0);
  const MacroDeck set = load_macro_deck(test::write_file(
      d / "deck_set.yaml", "material: {include: materials/cc.yaml, set: [M=0.9, initial_yield_pressure=1.0e5]}\n" + rest));
  EXPECT_EQ(test::cam_clay_params(set)->M, 0.9);
  EXPECT_NEAR(test::cam_clay_params(set)->initial_plastic_strain, 0.1 * 0.09 / 0.99, 1e-15);
  try {
    (void)load_macro_deck(test::write_file(
        d / "deck_both.yaml", "material: {include: materials/cc.yaml, set: [initial_yield_pressure=1.0e5, "
                              "initial_plastic_strain=0.01]}\n" + rest));
    ADD_FAILURE() << "accepted initial_yield_pressure beside initial_plastic_strain";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("initial_yield_pressure"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cc.yaml"), std::string::npos) << e.what();
  }
  try {
    (void)load_macro_deck(test::write_file(d / "deck2.yaml", "material: {include: materials/cc.yaml, M: 1}\n" + rest));
    ADD_FAILURE() << "accepted a key beside include";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("material.M"), std::string::npos) << e.what();
  }
  test::write_file(d / "materials" / "bad.yaml", "material: {model: cam_clay, E: 1.0e9, nu: 0.7, M: 1, hardening: {file: table.csv}}\n");
  try {
    (void)load_macro_deck(test::write_file(d / "deck3.yaml", "material: {include: materials/bad.yaml}\n" + rest));
    ADD_FAILURE() << "accepted nu = 0.7";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nu"), std::string::npos) << e.what();
  }
}

// A mesh far beyond the node's memory (cells typed in thousands) is refused before PETSc
// allocates it, naming the key, the estimate and what the node has; nothing is written.
TEST(MacroRun, AMeshBeyondTheNodesMemoryIsRefusedNamingTheKey) {
  const fs::path d = test::scratch("too_big");
  const std::string f = test::write_file(
      d / "big.yaml",
      "mesh: {box: {dim: 3, cells: [3000, 3000, 3000], lower: [0, 0, 0], upper: [1, 1, 1]}}\n"
      "material: {model: elastic, E: 1.0e9, nu: 0.3}\n"
      "boundary:\n  - {name: b, where: {z: min}, displacement: {z: 0}}\n"
      "steps: {end_time: 1, dt: 0.1}\n");
  MacroRunOptions opt;
  opt.out = d / "out";
  try {
    run_macro(load_macro_deck(f), opt, PETSC_COMM_WORLD);
    ADD_FAILURE() << "a mesh of 8.1e10 dofs was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    for (const char* needle : {"big.yaml", "mesh.box.cells = [3000, 3000, 3000]", "GB available"})
      EXPECT_NE(m.find(needle), std::string::npos) << m;
  }
  EXPECT_FALSE(fs::exists(opt.out));
}

}  // namespace
}  // namespace fe2dem
