// SPDX-License-Identifier: MIT
// A drum with a mass (macro/fe/drum.h, docs/roller.md "A drum with inertia"): under a step
// in its load it oscillates at the frequency of its mass on the layer's static stiffness,
// with the overshoot of a mass on a spring; thrown off the surface by its exciter it flies
// on the closed-form trajectory of a mass under the load, to second order in the step; a
// restart in mid-flight continues bit for bit; bad inertia keys are refused.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "base/csv_table.h"
#include "base/error.h"
#include "base/format.h"
#include "base/hdf5_file.h"
#include "macro/fe/deck.h"
#include "macro/fe/run.h"
#include "tests/macro/fe/macro_helpers.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;

const std::string kHertz = std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/drum_hertz.yaml";
const std::string kRoller = std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/roller_elastic_layer.yaml";

/// curve.csv of a macro run of `deck` with `sets`, into `out`.
CsvTable run_curve(const std::string& deck, const std::vector<std::string>& sets, const fs::path& out) {
  MacroRunOptions opt;
  opt.out = out;
  run_macro(load_macro_deck(deck, sets), opt, PETSC_COMM_WORLD);
  return CsvTable::read((out / "curve.csv").string());
}

double cell(const CsvTable& c, std::size_t row, const char* col) {
  return std::stod(c.cell(c.rows()[row], c.column(col)));
}

// A drum of m = 2000 kg/m resting on the thick elastic layer of the Hertz example under
// 25 kN/m; its load steps to 26.25 kN/m. The layer has no inertia, so the drum is a mass on
// the layer's static force-sinkage curve, nearly linear over this range: k from two static
// runs (secant over the oscillation's range, 25 to 27.5 kN/m). The sinkage oscillates about
// the new equilibrium with a peak-to-peak range of 2 dP / k (the overshoot of a suddenly
// loaded spring) and the period of the average-acceleration rule, 2 pi dt / (2 atan(w dt /
// 2)), w = sqrt(k / m) (0.2 % longer than 2 pi / w at 40 steps a period), and it does not
// decay (the rule keeps a linear oscillator's energy).
TEST(DrumInertia, AHeavyDrumOscillatesOnTheLayersStaticStiffness) {
  const fs::path d = test::scratch("drum_inertia_period");
  const double m = 2000, P0 = 25e3, dP = 1250;
  double sink[2];
  for (int k = 0; k < 2; ++k) {
    const CsvTable c = run_curve(kHertz,
                                 {"drum.augmentations=0", "drum.line_load={table: [[0, 0], [1, " +
                                                              std::to_string(P0 + 2 * k * dP) + "]]}"},
                                 d / ("static" + std::to_string(k)));
    sink[k] = cell(c, c.rows().size() - 1, "drum_sinkage");
  }
  const double stiffness = 2 * dP / (sink[1] - sink[0]);
  const double w = std::sqrt(stiffness / m), dt = 2 * std::numbers::pi / w / 40;
  const double period = 2 * std::numbers::pi * dt / (2 * std::atan(w * dt / 2));
  const CsvTable c = run_curve(
      kHertz,
      {"drum.augmentations=0", "drum.mass=2000",
       "drum.line_load={table: [[0, 25.0e3], [1.0e-9, 26.25e3], [1, 26.25e3]]}",
       "steps={end_time: " + format_number(3.2 * period, 17) + ", dt: " + format_number(dt, 17) +
           ", dt_max: " + format_number(dt, 17) + "}"},
      d / "dynamic");
  EXPECT_NEAR(cell(c, 0, "drum_sinkage"), sink[0], 1e-9 * sink[0]);  // at rest in equilibrium at t = 0
  // The sinkage's maxima (parabolic through each and its neighbours), and its range.
  std::vector<double> peaks, peak_values;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t r = 1; r + 1 < c.rows().size(); ++r) {
    const double a = cell(c, r - 1, "drum_sinkage"), b = cell(c, r, "drum_sinkage"), e = cell(c, r + 1, "drum_sinkage");
    lo = std::min(lo, b);
    hi = std::max(hi, b);
    if (b > a && b >= e) {
      const double h = cell(c, r, "dt"), curv = a - 2 * b + e, shift = 0.5 * h * (a - e) / curv;
      peaks.push_back(cell(c, r, "time") + shift);
      peak_values.push_back(b - 0.125 * (a - e) * (a - e) / curv);
    }
  }
  ASSERT_GE(peaks.size(), 3u);
  const double measured = (peaks.back() - peaks.front()) / double(peaks.size() - 1);
  // Measured: the period to 6 digits (2 pi / w is 0.2 % shorter), the range 0.4 % short,
  // the third peak 3e-6 of the range above the first.
  EXPECT_NEAR(measured, period, 5e-4 * period);
  EXPECT_NEAR(hi - lo, 2 * dP / stiffness, 0.01 * 2 * dP / stiffness);
  EXPECT_NEAR(peak_values.back(), peak_values.front(), 1e-3 * (hi - lo));  // no decay
}

// The elastic layer of the roller example under a frictionless drum of 1500 kg/m, 25 kN/m
// and an exciter of 40 kN/m at 30 Hz: the drum jumps. In flight the body carries nothing,
// and the drum's acceleration is the load's over its mass; from its lift-off height h0 and
// velocity v0 the height then follows h0 + v0 s - P s^2 / (2 m) + F0 / (m w^2) (sin(w tau) -
// sin(w tau0) - w cos(w tau0) s), s = t - t0, tau the exciter's phase time. Newmark's rule
// meets it to second order: halving the step divides the error by about 4.
TEST(DrumInertia, AJumpingDrumFliesOnTheClosedFormTrajectory) {
  const fs::path d = test::scratch("drum_inertia_flight");
  const double m = 1500, P = 25e3, F0 = 40e3, w = 2 * std::numbers::pi * 30, t_vib = 0.05;
  double error[2];
  for (int k = 0; k < 2; ++k) {
    const double dt = k == 0 ? 8e-4 : 4e-4;
    const CsvTable c = run_curve(kRoller,
                                 {"drum.path.passes=1", "drum.friction=0", "drum.mass=1500",
                                  "drum.vibration={force_amplitude: 40.0e3, frequency: 30}",
                                  "steps={end_time: 0.105, dt: " + std::to_string(dt) + ", dt_max: " +
                                      std::to_string(dt) + "}"},
                                 d / ("dt" + std::to_string(k)));
    std::size_t r0 = 0;
    while (r0 < c.rows().size() && (cell(c, r0, "time") <= t_vib || cell(c, r0, "drum_nodes_in_contact") > 0)) ++r0;
    ASSERT_LT(r0, c.rows().size()) << "the drum never left the surface";
    const double t0 = cell(c, r0, "time"), h0 = cell(c, r0, "drum_height"), v0 = cell(c, r0, "drum_velocity");
    const double tau0 = t0 - t_vib;
    double err = 0, apex = h0;
    std::size_t r = r0;
    for (; r < c.rows().size() && cell(c, r, "drum_nodes_in_contact") == 0; ++r) {
      const double t = cell(c, r, "time"), s = t - t0, h = cell(c, r, "drum_height");
      EXPECT_EQ(cell(c, r, "drum_fy"), 0) << "t = " << t;
      EXPECT_NEAR(m * cell(c, r, "drum_acceleration"), -cell(c, r, "drum_line_load"), 1e-7 * P) << "t = " << t;
      const double exact = h0 + v0 * s - P * s * s / (2 * m) +
                           F0 / (m * w * w) * (std::sin(w * (t - t_vib)) - std::sin(w * tau0) - w * std::cos(w * tau0) * s);
      err = std::max(err, std::abs(h - exact));
      apex = std::max(apex, h);
    }
    ASSERT_LT(r, c.rows().size()) << "the drum did not land again";
    ASSERT_GT(apex - h0, 2e-3);  // measured 3.2 mm: a real jump
    error[k] = err / (apex - h0);
  }
  EXPECT_LT(error[0], 0.01);            // measured 0.27 % of the flight's height
  EXPECT_GT(error[0] / error[1], 3.0);  // measured 3.97
}

// Restarted from a checkpoint in mid-flight (step 90, t = 0.072), the jumping drum repeats
// the uninterrupted run: its velocity and acceleration are part of the committed state.
TEST(DrumInertia, RestartInMidFlightContinuesBitForBit) {
  const fs::path d = test::scratch("drum_inertia_restart");
  const std::vector<std::string> sets = {"drum.path.passes=1", "drum.friction=0", "drum.mass=1500",
                                         "drum.vibration={force_amplitude: 40.0e3, frequency: 30}",
                                         "steps={end_time: 0.085, dt: 8.0e-4, dt_max: 8.0e-4, checkpoint_every: 90}",
                                         "drum.unload=false"};
  MacroRunOptions opt;
  opt.out = d / "full";
  run_macro(load_macro_deck(kRoller, sets), opt, PETSC_COMM_WORLD);
  ASSERT_TRUE(fs::exists(d / "full/checkpoint_000090.h5"));
  const CsvTable full = CsvTable::read((d / "full/curve.csv").string());
  ASSERT_EQ(cell(full, 90, "drum_nodes_in_contact"), 0);  // in flight there
  opt.out = d / "restarted";
  opt.restart = d / "full/checkpoint_000090.h5";
  run_macro(load_macro_deck(kRoller, sets), opt, PETSC_COMM_WORLD);
  EXPECT_EQ(test::slurp(d / "full/curve.csv"), test::slurp(d / "restarted/curve.csv"));
  H5File a((d / "full/final.h5").string(), H5File::Mode::Read), b((d / "restarted/final.h5").string(), H5File::Mode::Read);
  for (const char* k : {"displacement", "drum_state"})
    EXPECT_EQ(a.root().open_group("macro").read_doubles(k), b.root().open_group("macro").read_doubles(k)) << k;
}

TEST(DrumInertia, BadInertiaKeysAreRefusedNamingThem) {
  const auto refused = [&](const std::string& deck, const std::vector<std::string>& sets, const std::string& needle) {
    try {
      (void)load_macro_deck(deck, sets);
      ADD_FAILURE() << "accepted: " << sets.back();
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(fs::path(deck).filename().string()), std::string::npos) << msg;
      EXPECT_NE(msg.find(needle), std::string::npos) << msg;
    }
  };
  refused(kRoller, {"drum.mass=-1"}, "drum.mass");
  refused(kRoller, {"drum.newmark={gamma: 0.6}"}, "drum.mass > 0");
  refused(kRoller, {"drum.mass=1500", "drum.newmark={gamma: 0.4}"}, "gamma");
  refused(kRoller, {"drum.mass=1500", "drum.newmark={gamma: 0.6, beta: 0.25}"}, "beta");
  refused(kRoller, {"drum.vibration={force_amplitude: 30.0e3, frequency: 50}", "steps.dt=0.001"}, "drum.mass");
  // A drum whose height is prescribed (displacement control) has no equation of motion.
  std::string text = test::slurp(kHertz);
  const std::string load = "line_load: {table: [[0, 0], [1, 25.0e3]]}";
  ASSERT_NE(text.find(load), std::string::npos);
  text.replace(text.find(load), load.size(), "sinkage: {table: [[0, 0], [1, 0.001]]}");
  refused(test::write_file(test::scratch("drum_inertia_bad") / "sinkage.yaml", text), {"drum.mass=1500"}, "sinkage");
}

}  // namespace
}  // namespace fe2dem
