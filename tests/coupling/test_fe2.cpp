// SPDX-License-Identifier: MIT
// FE2: the macro solver with a DEM RVE at every Gauss point - against `probe` on the same
// RVE and path; Newton with the condensed tangent; rejected steps; RVE variants;
// checkpoint/restart.
#include <gtest/gtest.h>

#include <tuple>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "coupling/dem_rve.h"
#include "coupling/dem_rve_material.h"
#include "coupling/probe.h"
#include "macro/fe/solid.h"
#include "macro/fe/deck.h"
#include "macro/fe/run.h"
#include "base/error.h"
#include "base/csv_table.h"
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

/// Triaxial compression of one element (inputs/examples/fe2_one_element_triaxial.yaml) on
/// the small sample with friction raised to mu = 1, whose contacts then stick: lateral
/// nominal stress 7e5 Pa (near the sample's own ~7-9e5 Pa), the top compressed by 0.5 %
/// in two steps and unloaded by 0.05 % in two; the hold to a stress window of 1e-4.
std::vector<std::string> stick_triaxial_sets(const std::string& tangent) {
  (void)test::small_sample();
  return {"material.sample=" + (test::small_sample_dir() / "final.h5").string(),
          "material.set=[\"sample.generate.count=100\",\"boundary.periodic.box=[0.032,0.032,0.032]\","
          "\"species.particle.sliding.mu=1\"]",
          "material.tangent=" + tangent,
          "material.adaptive={strain: 0}",  // every trial runs the DEM: Newton on the RVEs' own map
          // A stress resolution of 1e-4: the lateral traction is then met to 1e-3 (below).
          "material.hold.tolerance=1e-4",
          "boundary[3].traction.x=-7e5",
          "boundary[4].traction.y=-7e5",
          "boundary[5].displacement.z={table: [[0, 0], [0.05, -0.0005], [0.1, -0.00045]]}",
          "steps.end_time=0.1",
          "steps.dt=0.025",
          "steps.dt_max=0.025"};
}

const std::string kTriaxial = std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/fe2_one_element_triaxial.yaml";

// Newton on the lateral displacements: the condensed contact-network tangent converges in
// a few iterations (2 for the t = 0 state), superlinearly on the unloading (elastic-like)
// steps; the affine estimate, several times too stiff, does not converge the t = 0 state
// in 5 (it needs 9, bench/fe2).
TEST(Fe2Newton, CondensedTangentConvergesSuperlinearlyOnUnloadingSteps) {
  MacroRunOptions opt;
  opt.out = test::scratch("fe2_newton_condensed");
  const nlohmann::json m = run_macro(load_macro_deck(kTriaxial, stick_triaxial_sets("condensed")), opt,
                                     PETSC_COMM_WORLD);
  EXPECT_EQ(m["steps"]["cutbacks"].get<int>(), 0);
  EXPECT_LE(m["steps"]["max_iterations_per_step"].get<int>(), 5);

  const CsvTable newton = CsvTable::read((opt.out / "newton.csv").string());
  std::map<int, std::vector<double>> history;  // step -> residual norms
  for (const auto& r : newton.rows())
    history[int(newton.number(r, newton.column("step"), 0, 1e9))].push_back(
        newton.number(r, newton.column("residual_norm"), 0, 1e30));
  ASSERT_EQ(history.size(), 4u);
  for (int step : {3, 4}) {  // unloading
    const std::vector<double>& h = history[step];
    ASSERT_GE(h.size(), 2u) << "step " << step;
    std::ostringstream ratios;
    for (std::size_t k = 1; k < h.size(); ++k) ratios << " " << h[k] / h[k - 1];
    std::cout << "[ unloading step " << step << " ] residual ratios" << ratios.str() << "\n";
    // Superlinear: the last contraction is below 0.1 and below the first.
    const double last = h.back() / h[h.size() - 2], first = h[1] / h[0];
    EXPECT_LT(last, 0.1) << "step " << step << ":" << ratios.str();
    if (h.size() > 2) EXPECT_LT(last, first) << "step " << step << ":" << ratios.str();
  }

  // The mixed control holds: the lateral nominal stress P_xx = sigma_xx F_yy F_zz is the
  // prescribed traction, to the Newton tolerance.
  const CsvTable curve = CsvTable::read((opt.out / "curve.csv").string());
  for (const auto& r : curve.rows()) {
    const double Fyy = 1 + curve.number(r, curve.column("side_y_uy"), -1, 1) / 0.1;
    const double Fzz = 1 + curve.number(r, curve.column("top_uz"), -1, 1) / 0.1;
    const double Pxx = curve.number(r, curve.column("sxx"), -1e12, 1e12) * Fyy * Fzz;
    EXPECT_NEAR(Pxx, -7e5, 1e-3 * 7e5) << "row " << curve.cell(r, 0);
  }

  // The affine tangent on the same problem: no convergence of the t = 0 state in 5.
  auto sets = stick_triaxial_sets("affine");
  sets.push_back("steps.max_iterations=5");
  MacroRunOptions aopt;
  aopt.out = test::scratch("fe2_newton_affine");
  EXPECT_THROW(run_macro(load_macro_deck(kTriaxial, sets), aopt, PETSC_COMM_WORLD), fe2dem::Error);
}

/// Every material point's committed state, packed.
std::vector<double> packed_state(Solid& s) {
  std::vector<double> out;
  for (const auto& mp : s.material_points()) mp->pack(out);
  return out;
}

// A rejected step - the next step, stopped after one Newton iteration - leaves every RVE
// exactly at its committed state, and the step then gives bit for bit what it gives
// without the rejected attempt.
TEST(Fe2, RejectedStepLeavesEveryRveAtItsCommittedState) {
  const MacroDeck deck = load_macro_deck(kTriaxial, stick_triaxial_sets("condensed"));
  // The sample with the deck's mu = 1 override.
  System sys = test::small_sample();
  sys.particle_law.sliding.mu_static = sys.particle_law.sliding.mu_dynamic = 1.0;
  std::vector<std::unique_ptr<MaterialPoint>> proto;
  proto.push_back(std::make_unique<DemRve>(sys, dynamic_cast<const DemRveMaterial&>(*deck.material).spec().settings));

  const auto run = [&](bool with_rejection) {
    Solid solid(deck, proto, PETSC_COMM_WORLD);
    EXPECT_TRUE(solid.solve(0.0, 0.025).converged);
    solid.accept();
    if (with_rejection) {
      const std::vector<double> before = packed_state(solid);
      solid.set_max_iterations(1);
      const Solid::StepResult r = solid.solve(0.025, 0.025);
      EXPECT_FALSE(r.converged) << "the forced step converged; it tests nothing";
      solid.reject();
      solid.set_max_iterations(deck.steps.max_iterations);
      const std::vector<double> after = packed_state(solid);
      EXPECT_TRUE(before == after) << "a rejected step changed a committed RVE state";
    }
    EXPECT_TRUE(solid.solve(0.025, 0.025).converged);
    solid.accept();
    return std::pair{packed_state(solid), solid.averages().sigma};
  };
  const auto plain = run(false), rejected = run(true);
  EXPECT_TRUE(plain.first == rejected.first);
  EXPECT_EQ(plain.second, rejected.second);
}

// Threads over the Gauss points give bit for bit what one thread gives, and so does an
// adaptive threshold of 0. With a threshold above the step's increments the points answer
// by linearisation; a step attempted and rejected then leaves every packed state (F, the
// DEM state, its tangent, the skip count, the packing) as committed, and the retried step
// gives bit for bit what it gives without the rejected attempt.
TEST(Fe2, ThreadsAndAdaptiveEvaluationKeepTheCommittedStates) {
  const MacroDeck deck = load_macro_deck(kTriaxial, stick_triaxial_sets("condensed"));
  System sys = test::small_sample();
  sys.particle_law.sliding.mu_static = sys.particle_law.sliding.mu_dynamic = 1.0;
  const auto& base = *dynamic_cast<const DemRveMaterial&>(*deck.material).spec().settings;
  const auto run = [&](int threads, double adaptive_strain, bool with_rejection) {
    auto st = std::make_shared<DemRveSettings>(base);
    st->adaptive_strain = adaptive_strain;
    std::vector<std::unique_ptr<MaterialPoint>> proto;
    proto.push_back(std::make_unique<DemRve>(sys, st));
    Solid solid(deck, proto, PETSC_COMM_WORLD);
    solid.set_threads(threads);
    EXPECT_TRUE(solid.solve(0.0, 0.025).converged);
    solid.accept();
    if (with_rejection) {
      const std::vector<double> before = packed_state(solid);
      solid.solve(0.025, 0.025);
      solid.reject();
      EXPECT_TRUE(before == packed_state(solid)) << "a rejected step changed a committed state";
    }
    EXPECT_TRUE(solid.solve(0.025, 0.025).converged);
    solid.accept();
    return std::tuple{packed_state(solid), solid.averages().sigma, solid.averages().linearised_fraction};
  };
  const auto one = run(1, 0, false), two = run(2, 0, false);
  EXPECT_TRUE(std::get<0>(one) == std::get<0>(two));
  EXPECT_EQ(std::get<1>(one), std::get<1>(two));
  EXPECT_EQ(std::get<2>(one), 0.0);
  const auto skip = run(2, 1e-2, false), skip_rejected = run(1, 1e-2, true);
  EXPECT_EQ(std::get<2>(skip), 1.0);  // every point linearised the 0.25 % step
  EXPECT_TRUE(std::get<0>(skip) == std::get<0>(skip_rejected));
  EXPECT_EQ(std::get<1>(skip), std::get<1>(skip_rejected));
  // The linearised step is not the DEM's answer, but close to it on this sticking packing.
  const Mat3 d = std::get<1>(skip) - std::get<1>(one);
  EXPECT_GT(d.norm(), 0.0);
  EXPECT_LT(d.norm(), 0.05 * std::get<1>(one).norm());
}

// Adaptive evaluation on a structure (inputs/examples/fe2_strip_footing.yaml on 5 cells):
// a rough footing on the first cell goes down by 0.2 % of the layer's depth per step. The
// points under it run the DEM; those of the far cells, which barely move, answer by
// linearisation; and the footing's reaction (its change from the preload) stays within 2 %
// of full evaluation's.
TEST(Fe2, AdaptiveEvaluationSkipsThePointsFarFromAFooting) {
  auto sets = rve_sets("material");
  sets.insert(sets.end(), {"mesh.box.cells=[5,1]", "boundary[2].displacement.y={table: [[0, 0], [1, -1.6e-3]]}"});
  const MacroDeck deck =
      load_macro_deck(std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/fe2_strip_footing.yaml", sets);
  const auto& base = *dynamic_cast<const DemRveMaterial&>(*deck.material).spec().settings;
  EXPECT_EQ(base.adaptive_strain, kDefaultAdaptiveStrain);  // the deck gives none
  const auto run = [&](double adaptive_strain) {
    auto st = std::make_shared<DemRveSettings>(base);
    st->adaptive_strain = adaptive_strain;
    std::vector<std::unique_ptr<MaterialPoint>> proto;
    proto.push_back(std::make_unique<DemRve>(test::small_sample(), st));
    Solid solid(deck, proto, PETSC_COMM_WORLD);
    std::vector<double> reaction;
    Solid::CellFields fields;
    for (int k = 0; k <= 2; ++k) {
      EXPECT_TRUE(solid.solve(0.05 * k, k == 0 ? 0.0 : 0.05).converged) << "step " << k;
      solid.accept();
      reaction.push_back(solid.reactions()[2].y());
      fields = solid.cell_fields();
    }
    return std::pair{reaction, fields};
  };
  const auto [full, full_fields] = run(0);
  const auto [adaptive, fields] = run(kDefaultAdaptiveStrain);
  for (double f : full_fields.linearised_fraction) EXPECT_EQ(f, 0.0);
  ASSERT_EQ(fields.linearised_fraction.size(), 5u);
  EXPECT_LT(fields.centroid[0], 0.04);
  EXPECT_EQ(fields.linearised_fraction.front(), 0.0) << "the footing's cell did not run the DEM";
  EXPECT_EQ(fields.linearised_fraction.back(), 1.0) << "the far cell did not linearise";
  EXPECT_LT(full[2], full[0]);  // the footing pushes down harder (y up)
  for (std::size_t k = 0; k < full.size(); ++k) {
    std::cout << "[ footing ] step " << k << ": reaction " << full[k] << " N/m (full), " << adaptive[k]
              << " (adaptive)\n";
    // The reaction's change from the surcharge's preload (measured: within 0.05 %).
    EXPECT_NEAR(adaptive[k] - adaptive[0], full[k] - full[0], 0.02 * std::abs(full[k] - full[0])) << "step " << k;
  }
}

// A layer of the roller's unstressed sample with a free surface: at t = 0 its element
// forces are near zero, and the residual can only be resolved to what the RVE's stress
// floor allows (the hold measures its window against the pressure floor). Against the
// element forces alone t = 0 took 4 iterations here, and on the 480-point roller layer it
// stalled near 2e-3 N for more than 6.
TEST(Fe2, AnUnstressedLayerIsInEquilibriumAtTZeroToItsStressFloor) {
  const auto dir = std::filesystem::temp_directory_path() / "fe2dem_roller_sample_fe2";
  (void)test::run_roller_sample(dir);
  const auto work = test::scratch("fe2_unstressed");
  const std::string src = FE2DEM_SOURCE_DIR;
  const std::string file = test::write_file(
      work / "layer.yaml",
      "mesh:\n"
      "  box: {dim: 2, cells: [4, 1], lower: [0, 0], upper: [0.04, 0.01]}\n"
      "material: {model: dem_rve, deck: " + src + "/inputs/rve/sample_roller.yaml, sample: " +
          (dir / "final.h5").string() + "}\n"
      "boundary:\n"
      "  - {name: base, where: {y: min}, displacement: {x: 0, y: 0}}\n"
      "steps: {end_time: 1, dt: 1}\n");
  const MacroDeck deck = load_macro_deck(file, {});
  const auto& spec = dynamic_cast<const DemRveMaterial&>(*deck.material).spec();
  std::vector<std::unique_ptr<MaterialPoint>> proto;
  proto.push_back(std::make_unique<DemRve>(prepare_rve_sample(spec, nullptr), spec.settings));
  EXPECT_EQ(proto[0]->stress_floor(), 1e3);
  Solid solid(deck, proto, PETSC_COMM_WORLD);
  const Solid::StepResult r = solid.solve(0.0, 0.0);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.iterations, 2);
}

// RVE variants: each Gauss point draws one of the prototypes by a hash of its position -
// all of them in use, the same draw for the same mesh - and re-seeded variants are
// prepared from the deck with sample.generate.seed + k.
TEST(Fe2, VariantsAreDrawnByPositionAndReseeded) {
  const MacroDeck deck = load_macro_deck(std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/fe2_one_element.yaml",
                                         {"mesh.box.cells=[2,2,2]"});
  std::vector<std::unique_ptr<MaterialPoint>> proto;
  auto st = std::make_shared<DemRveSettings>();
  for (double s : {1.0, 0.999, 0.998}) {  // three distinguishable committed states
    auto rve = std::make_unique<DemRve>(test::small_sample(), st);
    if (s != 1.0) {
      rve->trial(s * Mat3::Identity(), 1);
      rve->commit();
    }
    proto.push_back(std::move(rve));
  }
  std::vector<std::vector<double>> packed(proto.size());
  for (std::size_t k = 0; k < proto.size(); ++k) proto[k]->pack(packed[k]);
  const auto draw = [&] {
    Solid solid(deck, proto, PETSC_COMM_WORLD);
    std::vector<int> which;
    for (const auto& mp : solid.material_points()) {
      std::vector<double> v;
      mp->pack(v);
      int k = 0;
      while (k < int(packed.size()) && v != packed[std::size_t(k)]) ++k;
      which.push_back(k);
    }
    return which;
  };
  const std::vector<int> a = draw(), b = draw();
  ASSERT_EQ(a.size(), 64u);
  EXPECT_EQ(a, b);
  for (int k = 0; k < 3; ++k) EXPECT_GE(std::count(a.begin(), a.end(), k), 8) << "variant " << k;
  EXPECT_EQ(std::count(a.begin(), a.end(), 3), 0) << "a Gauss point matches no prototype";

  RveSpec spec = test::small_rve_spec();
  spec.variants = 3;
  EXPECT_FALSE(variant_spec(spec, 0).deck_settings.sample_seed);
  const RveSpec v2 = variant_spec(spec, 2);
  EXPECT_EQ(v2.deck_overrides, spec.deck_overrides);
  ASSERT_TRUE(v2.deck_settings.sample_seed);
  EXPECT_EQ(*v2.deck_settings.sample_seed, 13u);  // the deck's seed 11, + 2
  EXPECT_EQ(load_deck(v2.deck, v2.deck_overrides, v2.deck_settings).seed, 13u);
}

// Checkpoint at step 2, restart, and the run continues as the uninterrupted one, bit for
// bit (the macro fields and every RVE's packing travel in the checkpoint). With an adaptive
// threshold above the first step's increment (0.25 %) the points linearise that step, so
// the checkpoint after it holds skipped states (F, F_dem, P_dem, A_dem, the skip count)
// and the restarted second step deforms the packing from F_dem.
TEST(Fe2, RestartFromACheckpointContinuesIdentically) {
  auto sets = stick_triaxial_sets("condensed");
  sets.push_back("material.adaptive={strain: 3.0e-3}");
  sets.push_back("steps.checkpoint_every=1");
  const MacroDeck deck = load_macro_deck(kTriaxial, sets);
  MacroRunOptions full;
  full.out = test::scratch("fe2_restart_full");
  run_macro(deck, full, PETSC_COMM_WORLD);
  MacroRunOptions cont;
  cont.out = test::scratch("fe2_restart_cont");
  cont.restart = full.out / "checkpoint_000001.h5";
  run_macro(deck, cont, PETSC_COMM_WORLD);
  const CsvTable a = CsvTable::read((full.out / "curve.csv").string());
  const CsvTable b = CsvTable::read((cont.out / "curve.csv").string());
  ASSERT_EQ(a.rows().size(), 5u);
  ASSERT_EQ(b.rows().size(), 5u);
  for (std::size_t i = 0; i < a.rows().size(); ++i)
    EXPECT_EQ(a.rows()[i].cells, b.rows()[i].cells) << "row " << i;
  const int lin = a.column("linearised_fraction");
  EXPECT_EQ(a.number(a.rows()[1], lin, -1, 2), 1.0) << "step 1 did not linearise: the test misses skipped states";
  EXPECT_EQ(a.number(a.rows()[2], lin, -1, 2), 0.0) << "step 2 did not run the DEM";
}

// A run that prepares its RVE sample keeps it as read (rve_sample.h5, before it is
// initialised), and a run given that file as `sample:` repeats the first bit for bit. The
// initialised state, which was kept before, carries one more evaluation of the contacts
// (their tangential springs moved on by a step), and the rerun's curve departed from the
// first's at the first record.
TEST(Fe2, AKeptRveSampleRepeatsTheRunThatPreparedIt) {
  const std::string deck = std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/fe2_one_element.yaml";
  std::vector<std::string> sets = {"material.set=[\"sample.generate.count=100\",\"boundary.periodic.box=[0.032,0.032,0.032]\"]",
                                   "steps.end_time=0.1", "material.hold.max_steps=3000"};
  MacroRunOptions first;
  first.out = test::scratch("fe2_kept_first");
  run_macro(load_macro_deck(deck, sets), first, PETSC_COMM_WORLD);
  ASSERT_TRUE(std::filesystem::exists(first.out / "rve_sample.h5"));
  sets.push_back("material.sample=" + (first.out / "rve_sample.h5").string());
  MacroRunOptions again;
  again.out = test::scratch("fe2_kept_again");
  run_macro(load_macro_deck(deck, sets), again, PETSC_COMM_WORLD);
  const CsvTable a = CsvTable::read((first.out / "curve.csv").string());
  const CsvTable b = CsvTable::read((again.out / "curve.csv").string());
  ASSERT_EQ(a.rows().size(), 3u);
  ASSERT_EQ(b.rows().size(), 3u);
  for (std::size_t i = 0; i < a.rows().size(); ++i) EXPECT_EQ(a.rows()[i].cells, b.rows()[i].cells) << "row " << i;
}

}  // namespace
}  // namespace fe2dem
