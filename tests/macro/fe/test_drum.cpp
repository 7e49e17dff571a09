// SPDX-License-Identifier: MIT
// The rigid drum (macro/fe/drum.h): Hertz's line contact at two mesh sizes, the line load
// held in force control, a towed drum rolling over an elastic layer (no residual stress, no
// rolling resistance, rolling without slip, a steady sinkage), a driven drum's stick/slip
// split against its torque, abutments sharing the load on and off the layer, a drum rolling
// onto a loose Cam Clay layer, restart mid-pass, and bad drum decks refused before anything
// is written.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "base/csv_table.h"
#include "base/error.h"
#include "base/format.h"
#include "base/hdf5_file.h"
#include "macro/fe/deck.h"
#include "macro/fe/run.h"
#include "macro/fe/solid.h"
#include "tests/macro/fe/macro_helpers.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;

const std::string kHertz = std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/drum_hertz.yaml";
const std::string kRoller = std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/roller_elastic_layer.yaml";
const std::string kCamClayRoller = std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/roller_camclay.yaml";

/// Load steps of the Solid to the deck's end time (no cut-back: these decks converge).
void step_to_end(Solid& solid, const MacroDeck& deck) {
  const double dt = deck.steps.dt;
  ASSERT_TRUE(solid.solve(0, dt).converged);
  solid.accept();
  for (double t = dt; t <= deck.steps.end_time + 1e-12; t += dt) {
    const Solid::StepResult r = solid.solve(t, dt);
    ASSERT_TRUE(r.converged) << "t = " << t << ": " << r.reason;
    solid.accept();
  }
}

// Hertz: a rigid cylinder on an elastic half-space (plane strain), b = sqrt(4 P R /
// (pi E*)), p0 = 2 P / (pi b), E* = E / (1 - nu^2). b from the pressure's second moment
// (exact for the elliptical distribution: b^2 = 4 int p x^2 / int p), p0 the largest nodal
// pressure; both within 2 % at h = b / 2.5 and b / 5, the finer closer for b.
TEST(Drum, HertzLineContactAtTwoMeshSizes) {
  const double E = 1e9, nu = 0.3, R = 0.6, P = 25e3;
  const double b = std::sqrt(4 * P * R / (std::numbers::pi * E / (1 - nu * nu)));
  const double p0 = 2 * P / (std::numbers::pi * b);
  double err_b[2], err_p[2];
  for (int k = 0; k < 2; ++k) {
    const int n = k == 0 ? 60 : 120;
    const MacroDeck deck = load_macro_deck(
        kHertz, {"mesh.layer.cells=[" + std::to_string(n) + "," + std::to_string(n / 5) + "]"});
    const auto prototypes = deck.material->make_prototypes(PETSC_COMM_WORLD, nullptr);
    Solid solid(deck, prototypes, PETSC_COMM_WORLD);
    step_to_end(solid, deck);
    const DrumContact::Measures m = solid.drum()->measures();
    EXPECT_NEAR(m.force[1], P, 1e-9 * P);  // the line load, held by the drum's height
    EXPECT_NEAR(m.force[0], 0, 1e-9 * P);
    double m0 = 0, m2 = 0;  // the nodes are evenly spaced in x
    for (const DrumContact::NodeRow& r : solid.drum()->contact_rows()) {
      m0 += r.pressure;
      m2 += r.pressure * r.x * r.x;
    }
    double s[2] = {m0, m2};
    MPI_Allreduce(MPI_IN_PLACE, s, 2, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
    err_b[k] = 2 * std::sqrt(s[1] / s[0]) / b - 1;
    err_p[k] = m.peak_pressure / p0 - 1;
    EXPECT_LT(std::abs(err_b[k]), 0.02) << "h = b / " << (k == 0 ? 2.5 : 5);
    EXPECT_LT(std::abs(err_p[k]), 0.02) << "h = b / " << (k == 0 ? 2.5 : 5);
    EXPECT_GE(m.nodes_in_contact, k == 0 ? 5 : 9);
  }
  EXPECT_LT(std::abs(err_b[1]), std::abs(err_b[0]));  // converging (measured: 0.98 %, 0.60 %)
}

// The 3D kernel (axis along y, z up) on a one-cell strip held in y is the plane-strain
// problem: under the Hertz load it gives the 2D run's sinkage and peak pressure.
TEST(Drum, AThreeDimensionalStripRepeatsThePlaneStrainRun) {
  const fs::path d = test::scratch("drum_strip");
  const std::string text = test::slurp(kHertz);
  const std::vector<std::pair<std::string, std::string>> to3d = {
      {"dim: 2, cells: [60, 12], lower: [-0.05, -0.05], upper: [0.05, 0]",
       "dim: 3, cells: [36, 1, 8], lower: [-0.05, 0, -0.05], upper: [0.05, 0.005, 0]"},
      {"{name: base, where: {y: min}, displacement: {x: 0, y: 0}}",
       "{name: base, where: {z: min}, displacement: {x: 0, y: 0, z: 0}}\n  - {name: strip, where: {y: both}, displacement: {y: 0}}"}};
  std::string t3 = text, t2 = text;
  for (const auto& [from, to] : to3d) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    t3.replace(t3.find(from), from.size(), to);
  }
  t2.replace(t2.find(to3d[0].first), to3d[0].first.size(), "dim: 2, cells: [36, 8], lower: [-0.05, -0.05], upper: [0.05, 0]");
  DrumContact::Measures m[2];
  for (int k = 0; k < 2; ++k) {
    const MacroDeck deck = load_macro_deck(test::write_file(d / (k ? "strip.yaml" : "plane.yaml"), k ? t3 : t2), {});
    const auto prototypes = deck.material->make_prototypes(PETSC_COMM_WORLD, nullptr);
    Solid solid(deck, prototypes, PETSC_COMM_WORLD);
    step_to_end(solid, deck);
    m[k] = solid.drum()->measures();
  }
  EXPECT_NEAR(m[1].force[2], 25e3, 1e-9 * 25e3);  // the line load, per m of the strip's width
  EXPECT_NEAR(m[1].sinkage, m[0].sinkage, 1e-6 * m[0].sinkage);               // measured 5e-8
  EXPECT_NEAR(m[1].peak_pressure, m[0].peak_pressure, 1e-4 * m[0].peak_pressure);  // measured 1.4e-5
  EXPECT_EQ(m[1].nodes_in_contact, 2 * m[0].nodes_in_contact);  // both rows of the strip
}

// One pass of a towed, rough drum over an elastic layer, then lifted: the layer returns to
// its unstressed state; while the drum rolls, the sinkage is the same all along, there is no
// rolling resistance and no torque, and the drum turns as if it rolled without slip, but
// for the creep of a rigid drum on a deformable surface.
TEST(Drum, RollingOverAnElasticLayer) {
  const fs::path d = test::scratch("drum_roll");
  MacroRunOptions opt;
  opt.out = d / "out";
  const nlohmann::json s = run_macro(load_macro_deck(kRoller, {"drum.path.passes=1", "steps.end_time=0.2"}), opt,
                                     PETSC_COMM_WORLD);
  const CsvTable c = CsvTable::read((d / "out/curve.csv").string());
  const double R = 0.6, P = 25e3;
  double smin = 1e9, smax = 0, fx = 0, torque = 0, slip = 0;
  int rolling = 0;
  for (const auto& r : c.rows()) {
    const double t = std::stod(c.cell(r, c.column("time"))), x = std::stod(c.cell(r, c.column("drum_x")));
    if (t < 0.05 || t > 0.15) continue;  // on the path, the load on
    if (x < 0.11 || x > 0.19) continue;  // and clear of its turning ends
    ++rolling;
    const double sk = std::stod(c.cell(r, c.column("drum_sinkage")));
    smin = std::min(smin, sk), smax = std::max(smax, sk);
    fx = std::max(fx, std::abs(std::stod(c.cell(r, c.column("drum_fx")))));
    torque = std::max(torque, std::abs(std::stod(c.cell(r, c.column("drum_torque")))));
    const double angle = std::stod(c.cell(r, c.column("drum_angle")));
    slip = std::max(slip, std::abs(angle + (x - 0.1) / R) * R);  // arc length rolled minus path
    EXPECT_NEAR(std::stod(c.cell(r, c.column("drum_fy"))), P, 1e-6 * P);
  }
  ASSERT_GE(rolling, 10);
  EXPECT_LT((smax - smin) / smax, 5e-3) << smin << " .. " << smax;  // measured 1e-3
  EXPECT_LT(fx, 1e-3 * P);                                           // measured 6e-5 P
  EXPECT_LT(torque, 1e-6 * P * R);
  // A rigid drum on a deformable layer creeps (Reynolds): measured 2e-3 of the path.
  EXPECT_LT(slip, 1e-2 * (0.19 - 0.1));
  // The pass record (the pass ends with the drum, loaded, at the path's end; the first pass
  // counts the landing under the load ramp): an elastic layer keeps no rut behind the drum,
  // and a drum rolling at a steady sinkage does no work on it (nothing dissipates but the
  // creep's friction), so the pass's work is the ramp's, the energy stored in the layer.
  double ramp_work = 0;
  for (std::size_t i = 1; i < c.rows().size(); ++i) {
    const auto &r0 = c.rows()[i - 1], &r1 = c.rows()[i];
    if (std::stod(c.cell(r1, c.column("time"))) > 0.05 + 1e-12) break;
    const auto v = [&](const auto& r, const char* k) { return std::stod(c.cell(r, c.column(k))); };
    ramp_work -= 0.5 * (v(r0, "drum_fy") + v(r1, "drum_fy")) * (v(r1, "drum_height") - v(r0, "drum_height"));
  }
  EXPECT_GT(ramp_work, 0.3 * P * smax);
  const CsvTable pass = CsvTable::read((d / "out/passes.csv").string());
  ASSERT_EQ(pass.rows().size(), 1u);
  const auto pcol = [&](const char* k) { return std::stod(pass.cell(pass.rows()[0], pass.column(k))); };
  EXPECT_LT(std::abs(pcol("rut_depth_m")), 0.1 * smax);
  EXPECT_NEAR(pcol("max_sinkage_m"), smax, 1e-3 * smax);
  EXPECT_NEAR(pcol("drum_work_J_per_m"), ramp_work, 0.02 * ramp_work);
  // The work is stored: Hencky's energy of the layer (and the contact springs' little)
  // accounts for the force-displacement integral, and nearly nothing dissipates.
  EXPECT_NEAR(pcol("stored_energy_J_per_m"), ramp_work, 0.03 * ramp_work);   // measured 1.9 % below
  EXPECT_LT(std::abs(pcol("dissipated_J_per_m")), 0.02 * pcol("drum_work_J_per_m"));  // measured 0.9 %
  // Lifted off: no stress and no displacement left.
  const auto& last = c.rows().back();
  EXPECT_EQ(std::stod(c.cell(last, c.column("drum_nodes_in_contact"))), 0);
  EXPECT_LT(std::abs(s["final"]["p_Pa"].get<double>()), 1e-6 * 3e4);  // 3e4 Pa under the drum
}

// There and back over the elastic layer (30 mm each way), then lifted. At the turn every
// node stands still against the drum, and an edge node that slipped forwards sits exactly
// at its Coulomb cap: with derivatives that averaged stick and slip across that kink,
// Newton converged linearly (ratio 0.83-0.91, with the finite-difference Jacobian too) and
// the step failed down to dt_min; near lift-off the towed drum's torque equation asked for
// less than one ulp of its angle and its equilibrium was "not found". The output interval
// ends a step 0.9 of the step control's tolerance short of the first pass's end: that pass
// is recorded there, once (it was recorded again on a step of 1.4e-13, and every later row
// shifted). The two passes of an elastic layer sink the drum alike, and the layer is
// unstressed once the drum has left.
TEST(Drum, BackAndForthOverAnElasticLayer) {
  const fs::path d = test::scratch("drum_back_and_forth");
  MacroRunOptions opt;
  opt.out = d / "out";
  const double end_time = 0.16, first_end = 0.08, shortfall = 0.9e-12 * end_time;
  const nlohmann::json s = run_macro(load_macro_deck(kRoller, {"drum.path.to=0.13", "steps.end_time=0.16",
                                                               "steps.output_interval=" +
                                                                   format_number(first_end - shortfall, 17)}),
                                     opt, PETSC_COMM_WORLD);
  const CsvTable pass = CsvTable::read((d / "out/passes.csv").string());
  ASSERT_EQ(pass.rows().size(), 2u);
  const auto pcol = [&](std::size_t r, const char* k) { return std::stod(pass.cell(pass.rows()[r], pass.column(k))); };
  EXPECT_NEAR(pcol(0, "time"), first_end, 1e-12);
  EXPECT_NEAR(pcol(1, "time"), 0.11, 1e-12);
  const double sink = pcol(0, "max_sinkage_m");
  EXPECT_GT(sink, 0.2e-3);                                              // measured 0.293 mm
  EXPECT_NEAR(pcol(1, "max_sinkage_m"), sink, 1e-3 * sink);             // measured 5e-5
  // The first pass's work is the landing's, stored in the layer; rolling on, the drum does
  // none (measured 3e-5 of it).
  EXPECT_LT(std::abs(pcol(1, "drum_work_J_per_m")), 1e-3 * pcol(0, "drum_work_J_per_m"));
  EXPECT_EQ(s["passes"].size(), 2u);
  EXPECT_EQ(s["final"]["drum"]["nodes_in_contact"].get<long>(), 0);
  EXPECT_LT(std::abs(s["final"]["p_Pa"].get<double>()), 1e-6 * 3e4);  // 3e4 Pa under the drum
}

// A vibrating drum (an exciter's force on top of the line load, quasi-static) over the
// elastic layer: force control holds the oscillating load at every step, and the sinkage
// follows the load as an elastic layer's does - rising with it, and the plain drum's steady
// sinkage where the load is the plain one.
TEST(Drum, VibratingDrumHoldsItsOscillatingLoad) {
  const fs::path d = test::scratch("drum_vibration");
  MacroRunOptions opt;
  opt.out = d / "out";
  const double P = 25e3, F0 = 0.4 * P, f = 50;  // 5 periods over the pass
  run_macro(load_macro_deck(kRoller, {"drum.path.passes=1", "steps.end_time=0.15", "steps.dt=0.0025",
                                      "drum.vibration={force_amplitude: 10.0e3, frequency: 50}"}),
            opt, PETSC_COMM_WORLD);
  const CsvTable c = CsvTable::read((d / "out/curve.csv").string());
  const auto col = [&](const auto& r, const char* k) { return std::stod(c.cell(r, c.column(k))); };
  std::vector<std::pair<double, double>> load_sinkage;
  for (const auto& r : c.rows()) {
    const double t = col(r, "time"), x = col(r, "drum_x");
    if (t <= 0.05 + 1e-12) continue;  // the load ramp, before the exciter starts
    const double phase = std::sin(2 * std::numbers::pi * f * (t - 0.05));
    EXPECT_NEAR(col(r, "drum_line_load"), P + F0 * phase, 1e-9 * P);
    EXPECT_NEAR(col(r, "drum_fy"), P + F0 * phase, 1e-6 * P) << "t = " << t;
    if (x > 0.11 && x < 0.19) load_sinkage.push_back({col(r, "drum_line_load"), col(r, "drum_sinkage")});
  }
  ASSERT_GE(load_sinkage.size(), 20u);
  std::sort(load_sinkage.begin(), load_sinkage.end());
  EXPECT_LT(load_sinkage.front().first, P - 0.9 * F0);  // troughs and peaks were stepped on
  EXPECT_GT(load_sinkage.back().first, P + 0.9 * F0);
  int near_plain = 0;
  for (std::size_t i = 0; i < load_sinkage.size(); ++i) {
    const auto [load, sk] = load_sinkage[i];
    if (i > 0) EXPECT_GT(sk, load_sinkage[i - 1].second - 1e-3 * sk) << "at " << load << " N/m";
    if (std::abs(load - P) < 0.02 * P) {
      ++near_plain;  // the plain drum's steady sinkage, 0.2922-0.2925 mm, to first order in the load
      EXPECT_NEAR(sk, 0.2923e-3 * (1 + 0.8 * (load - P) / P), 0.01 * 0.2923e-3) << "at " << load << " N/m";
    }
  }
  EXPECT_GE(near_plain, 1);
}

// A driven drum at rest: the load, then a torque T. Friction carries it while T < mu P R,
// the slipping zone growing with T (Cattaneo-Mindlin: a central stick zone of half-width
// c = b sqrt(1 - T / (mu P R))); beyond mu P R there is no equilibrium and the step fails
// with a message that says so.
TEST(Drum, DrivenDrumSlipsAsItsTorqueGrows) {
  const double mu = 0.4, R = 0.6, P = 25e3, Tmax = mu * P * R;
  const auto deck_for = [&](double tq) {
    std::ostringstream T;
    T << "drum.rotation={torque: {table: [[0, 0], [1, 0], [2, " << tq << "]]}}";
    return load_macro_deck(kHertz, {"drum.friction=" + std::to_string(mu), T.str(),
                                    "drum.line_load={table: [[0, 0], [1, 25.0e3]]}", "steps.end_time=2"});
  };
  long slipping_before = -1;
  for (const double f : {0.3, 0.6, 0.9}) {
    const MacroDeck deck = deck_for(f * Tmax);
    const auto prototypes = deck.material->make_prototypes(PETSC_COMM_WORLD, nullptr);
    Solid solid(deck, prototypes, PETSC_COMM_WORLD);
    step_to_end(solid, deck);
    const DrumContact::Measures m = solid.drum()->measures();
    EXPECT_NEAR(m.torque, -f * Tmax, 1e-8 * Tmax);  // the body's torque balances the drive
    EXPECT_NEAR(m.force[1], P, 1e-8 * P);
    const long stick = m.nodes_in_contact - m.nodes_slipping;
    // Cattaneo-Mindlin's stick zone, to a node either side (h = b / 2.5).
    const double c_over_b = std::sqrt(1 - f);
    const double stick_expected = c_over_b * double(m.nodes_in_contact);
    EXPECT_NEAR(double(stick), stick_expected, 2.0) << "T = " << f << " mu P R";
    EXPECT_GE(m.nodes_slipping, slipping_before);
    slipping_before = m.nodes_slipping;
  }
  const MacroDeck deck = deck_for(1.2 * Tmax);
  const auto prototypes = deck.material->make_prototypes(PETSC_COMM_WORLD, nullptr);
  Solid solid(deck, prototypes, PETSC_COMM_WORLD);
  ASSERT_TRUE(solid.solve(0, 0.25).converged);
  solid.accept();
  for (double t = 0.25; t <= 1 + 1e-12; t += 0.25) {
    ASSERT_TRUE(solid.solve(t, 0.25).converged);
    solid.accept();
  }
  const Solid::StepResult r = solid.solve(2, 1);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.reason.find("beyond what friction carries"), std::string::npos) << r.reason;
}

// Abutments level with the surface beyond both ends: the drum starts on one, rolls over
// its edge onto the layer and off onto the other; the layer and the abutments share the line
// load exactly, the abutments carry all of it beyond the ends and none mid-layer.
TEST(Drum, AbutmentsCarryTheDrumOnAndOffTheLayer) {
  const fs::path d = test::scratch("drum_abutments");
  std::string text = test::slurp(kRoller);
  for (const auto& [a, b] : {std::pair<std::string, std::string>{"  path: {from: 0.1, to: 0.2, passes: 2, speed: 1.0, start: 0.05}\n",
                                                                  "  path: {from: -0.05, to: 0.35, passes: 1, speed: 1.0, start: 0.05}\n  abutments: true\n"},
                             {"  unload: true\n", ""},
                             {"friction: 0.5", "friction: 0"},
                             {"end_time: 0.3, dt: 0.005", "end_time: 0.45, dt: 0.01"}}) {
    ASSERT_NE(text.find(a), std::string::npos) << a;
    text.replace(text.find(a), a.size(), b);
  }
  MacroRunOptions opt;
  opt.out = d / "out";
  run_macro(load_macro_deck(test::write_file(d / "abutments.yaml", text)), opt, PETSC_COMM_WORLD);
  const CsvTable c = CsvTable::read((d / "out/curve.csv").string());
  const double P = 25e3;
  int beyond = 0, inside = 0, shared = 0;
  for (const auto& r : c.rows()) {
    const double t = std::stod(c.cell(r, c.column("time")));
    if (t < 0.05) continue;  // the load is coming on
    const double x = std::stod(c.cell(r, c.column("drum_x")));
    const double layer = std::stod(c.cell(r, c.column("drum_fy")));
    const double abut = std::stod(c.cell(r, c.column("drum_abutment_force")));
    EXPECT_NEAR(layer + abut, P, 1e-9 * P) << "x = " << x;
    if (x <= -0.02 || x >= 0.32) {  // beyond the ends, clear of the layer's edge nodes
      EXPECT_NEAR(abut, P, 1e-9 * P) << "x = " << x;
      ++beyond;
    } else if (x > 0.05 && x < 0.25) {
      EXPECT_EQ(abut, 0) << "x = " << x;
      ++inside;
    } else if (abut > 0.01 * P && layer > 0.01 * P) {
      ++shared;
    }
  }
  EXPECT_GE(beyond, 3);
  EXPECT_GE(inside, 10);
  EXPECT_GE(shared, 1);  // over an edge, both carry part of it
}

// The Table 7 layer (p_c(0) = 5 kPa, M = 0.6) on a 0.3 m stretch: the drum rolls from the
// left abutment onto the loose surface, along it and onto the right abutment (one pass).
// The load is held and carried by the base (the layer's vertical equilibrium, the ends
// being free vertically), the layer compacts, and the drum sinks far deeper than on an
// elastic layer of the same E (about 0.03 mm: the elastic roller's 0.29 mm at a tenth of the
// modulus). Before the contact penalty followed the material's compaction modulus and the
// surface had a tensile strength, Newton stalled on the first nodes of the layer. The pass
// record: the layer on a fixed base between fixed ends keeps the area under its deformed
// surface, so the rolled zone's (here the whole layer's) volumetric strain from the cells'
// det F must equal the one from the surface profile's polygon; and the drum does positive
// work on a layer that dissipates.
TEST(Drum, RollsOverALooseCamClayLayer) {
  const fs::path d = test::scratch("drum_camclay");
  MacroRunOptions opt;
  opt.out = d / "out";
  const nlohmann::json s =
      run_macro(load_macro_deck(kCamClayRoller, {"mesh.layer.cells=[60,8]", "mesh.layer.upper=[0.3,0.05]",
                                                 "drum.path.passes=1", "drum.path.to=0.35", "steps.end_time=0.42"}),
                opt, PETSC_COMM_WORLD);
  const CsvTable c = CsvTable::read((d / "out/curve.csv").string());
  const double P = 25e3;
  const auto col = [&](const auto& r, const char* k) { return std::stod(c.cell(r, c.column(k))); };
  int on_layer = 0;
  double sink_min = 1, eps_pl = 0;
  for (const auto& r : c.rows()) {
    if (col(r, "time") < 0.02) continue;  // the load ramp
    const double fy = col(r, "drum_fy"), ab = col(r, "drum_abutment_force");
    EXPECT_NEAR(fy + ab, P, 1e-6 * P) << "t = " << col(r, "time");
    EXPECT_NEAR(col(r, "base_fy"), fy, 1e-6 * P) << "t = " << col(r, "time");
    EXPECT_EQ(col(r, "ends_fy"), 0);
    eps_pl = col(r, "eps_vol_plastic");
    const double x = col(r, "drum_x");
    if (ab == 0 && x > 0.08 && x < 0.14) {  // on the layer, before it rides the pile at the far end
      ++on_layer;
      sink_min = std::min(sink_min, col(r, "drum_sinkage"));
    }
  }
  ASSERT_GE(on_layer, 10);
  EXPECT_GT(sink_min, 30 * 0.03e-3);  // measured 4.8 mm
  EXPECT_GT(eps_pl, 0);
  EXPECT_LE(s["steps"]["cutbacks"].get<long>(), 15);  // measured 7

  const CsvTable pass = CsvTable::read((d / "out/passes.csv").string());
  ASSERT_EQ(pass.rows().size(), 1u);
  const auto& p1 = pass.rows()[0];
  const auto pcol = [&](const char* k) { return std::stod(pass.cell(p1, pass.column(k))); };
  EXPECT_DOUBLE_EQ(pcol("zone_length_m"), 0.3);
  const double ev = pcol("eps_vol");
  EXPECT_GT(ev, 0);
  EXPECT_NEAR(pcol("volume_fraction"), 0.5 / (1 - ev), 1e-12);
  const CsvTable surf = CsvTable::read((d / "out/surface_profiles.csv").string());
  std::vector<std::pair<double, double>> pts;
  for (const auto& r : surf.rows())
    pts.push_back({std::stod(surf.cell(r, surf.column("X"))) + std::stod(surf.cell(r, surf.column("ux"))),
                   std::stod(surf.cell(r, surf.column("height")))});
  std::sort(pts.begin(), pts.end());
  ASSERT_EQ(pts.size(), 61u);
  double area = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    area += (pts[i + 1].first - pts[i].first) * (pts[i + 1].second + pts[i].second) / 2;
  EXPECT_NEAR(1 - area / (0.3 * 0.05), ev, 1e-9);
  EXPECT_GT(pcol("drum_work_J_per_m"), 0);
  // A layer this stiff elastically (E = 1 GPa) stores almost nothing: the drum's work is
  // dissipated by the compaction (second law: not less than zero).
  EXPECT_GT(pcol("dissipated_J_per_m"), 0.99 * pcol("drum_work_J_per_m"));  // measured 1 - 1.4e-4
  // The stresses left behind: compressive along the path, and at the traction-free surface
  // almost no vertical stress (the top row's centroids are 2 mm deep).
  const CsvTable depth = CsvTable::read((d / "out/depth_profiles.csv").string());
  const auto dcol = [&](std::size_t r, const char* k) { return std::stod(depth.cell(depth.rows()[r], depth.column(k))); };
  ASSERT_EQ(depth.rows().size(), 8u);
  EXPECT_LT(dcol(0, "sigma_x_Pa"), 0);
  EXPECT_LT(std::abs(dcol(0, "sigma_vertical_Pa")), 0.1 * std::abs(dcol(0, "sigma_x_Pa")));  // measured 0.024
  EXPECT_GT(pcol("rolling_resistance_N_per_m"), 0);  // towed through a bow wave
  EXPECT_GE(pcol("max_sinkage_m"), sink_min);
  EXPECT_EQ(s["passes"].size(), 1u);
}

// The roller study's deck (bench/roller, not run here): it reads, and it ends with its
// eighth pass, on a rolled zone more than 10 contact lengths (~0.14 m) long.
TEST(Drum, TheStudyDeckEndsWithItsLastPass) {
  const MacroDeck deck = load_macro_deck(std::string(FE2DEM_SOURCE_DIR) + "/bench/roller/roller_8_passes.yaml", {});
  ASSERT_TRUE(deck.drum);
  ASSERT_EQ(deck.drum->pass_ends.size(), 8u);
  EXPECT_NEAR(deck.steps.end_time, deck.drum->pass_ends.back(), 1e-12);
  EXPECT_GE(deck.mesh.upper[0] - deck.mesh.lower[0], 10 * 0.14);
}

TEST(Drum, RestartMidPassContinuesBitForBit) {
  const fs::path d = test::scratch("drum_restart");
  const std::vector<std::string> sets = {"drum.path.passes=1", "drum.path.to=0.13", "steps.end_time=0.08",
                                         "steps.checkpoint_every=8", "drum.unload=false"};
  MacroRunOptions opt;
  opt.out = d / "full";
  run_macro(load_macro_deck(kRoller, sets), opt, PETSC_COMM_WORLD);
  ASSERT_TRUE(fs::exists(d / "full/checkpoint_000008.h5"));
  opt.out = d / "restarted";
  opt.restart = d / "full/checkpoint_000008.h5";  // mid-pass: the pass ends at t = 0.08
  run_macro(load_macro_deck(kRoller, sets), opt, PETSC_COMM_WORLD);
  for (const char* f : {"curve.csv", "drum_contact.csv", "passes.csv", "surface_profiles.csv", "depth_profiles.csv"})
    EXPECT_EQ(test::slurp(d / "full" / f), test::slurp(d / "restarted" / f)) << f;
  EXPECT_GT(test::slurp(d / "full/passes.csv").size(), 200u);  // a header and one pass
  H5File a((d / "full/final.h5").string(), H5File::Mode::Read), b((d / "restarted/final.h5").string(), H5File::Mode::Read);
  for (const char* k : {"displacement", "drum_state"})
    EXPECT_EQ(a.root().open_group("macro").read_doubles(k), b.root().open_group("macro").read_doubles(k)) << k;
}

TEST(Drum, BadDrumDecksAreRefusedAndWriteNothing) {
  const fs::path d = test::scratch("drum_bad");
  const auto refused = [&](const std::string& deck, const std::vector<std::string>& sets, const std::string& needle) {
    MacroRunOptions opt;
    opt.out = d / "out";
    try {
      run_macro(load_macro_deck(deck, sets), opt, PETSC_COMM_WORLD);
      ADD_FAILURE() << "accepted: " << (sets.empty() ? deck : sets[0]);
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(fs::path(deck).filename().string()), std::string::npos) << m;
      EXPECT_NE(m.find(needle), std::string::npos) << m;
    }
    EXPECT_FALSE(fs::exists(d / "out")) << needle;
  };
  refused(kRoller, {"drum.radius=0"}, "radius");
  refused(kRoller, {"drum.radius=-0.5"}, "radius");
  refused(kRoller, {"drum.line_load=0"}, "line_load");
  refused(kRoller, {"drum.line_load=-25e3"}, "line_load");
  refused(kRoller, {"drum.path.passes=0"}, "passes");
  refused(kRoller, {"drum.path.to=0.4"}, "outside the surface");
  refused(kRoller, {"drum.friction=-0.1"}, "friction");
  refused(kRoller, {"drum.rotation=spinning"}, "rotation");
  refused(kRoller, {"drum.vibration={force_amplitude: 25.0e3, frequency: 50}", "steps.dt=0.001"}, "lift off");
  refused(kRoller, {"drum.vibration={force_amplitude: 1.0e3, frequency: 50}"}, "vibration period");
  // A drum that starts inside the layer (displacement control).
  std::string text = test::slurp(kRoller);
  const std::string load = "line_load: 25.0e3\n  unload: true\n";
  ASSERT_NE(text.find(load), std::string::npos);
  text.replace(text.find(load), load.size(), "sinkage: {table: [[0, 0.001], [1, 0.002]]}\n");
  refused(test::write_file(d / "inside.yaml", text), {}, "sinkage");
}

}  // namespace
}  // namespace fe2dem
