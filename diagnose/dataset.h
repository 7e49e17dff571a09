// SPDX-License-Identifier: MIT
#pragma once
// Measured compaction data for `fe2dem diagnose` (docs/diagnose.md has the schema): a
// dataset file lists tests, each a measured curve (a CSV of strain and platen stress in
// stated units, optionally time, the other platen's stress, the sample height and the
// branch, loading or unloading) and its metadata (mixture recipe, mold diameter, initial
// height l0 and volume fraction, press speed or strain rate, temperature, number of load
// steps, printed final state). Reading validates everything (units, columns, monotonic
// strain on loading, physical ranges) and throws fe2dem::Error naming the file, line, key
// and value; consistency checks between quantities the data state twice (mass
// conservation nu l in a rigid mold, strain from heights vs printed strain, printed
// compaction, strain rate vs press speed / l0, the stop at the press's force limit) are
// collected as findings, never silently fixed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fe2dem {

/// Platen whose force a curve reports.
enum class Platen { Top, Bottom };

/// One measured point. Strain: volumetric (= axial in a rigid mold), compaction positive.
struct MeasuredPoint {
  double strain = 0;
  double stress = 0;        ///< Pa, compression positive, on the test's measured platen
  double stress_other = 0;  ///< Pa, the opposite platen (NaN when not measured)
  double time = 0;          ///< s (NaN when not given)
  double height = 0;        ///< m (NaN when not given)
  int branch = 0;           ///< 0 loading, 1 unloading
  int line = 0;             ///< line in the CSV
};

struct MeasuredTest {
  std::string name;
  std::string curve_file;  ///< empty: no curve (final state only)
  std::vector<MeasuredPoint> points;
  Platen measured_at = Platen::Top;
  bool has_other_platen = false, has_time = false, has_height = false, has_unloading = false;
  std::string mixture;       ///< recipe file (resolved), may be empty
  double mold_diameter = 0;  ///< m
  double l0 = 0;             ///< initial height, m
  double nu0 = 0;            ///< initial volume fraction
  std::optional<double> press_speed;  ///< m/s
  double strain_rate = 0;    ///< loading strain rate, 1/s (given, or press speed / l0)
  double temperature = 293.15;  ///< K (input in degrees Celsius)
  int load_steps = 1;
  std::optional<double> final_height;           ///< m
  std::optional<double> final_volume_fraction;
  std::optional<double> printed_compaction_percent;
  std::optional<double> force_limit;  ///< N, the press stopped at this force
  std::optional<double> stroke_limit;  ///< m, or at this stroke
  int l_decimals = 1, nu_decimals = 3, compaction_decimals = 1;  ///< printed digits (mm, -, %)

  double max_strain() const;
  /// Height over the mold diameter at the start, the Janssen covariate.
  double slenderness() const { return l0 / mold_diameter; }
};

/// A consistency check the data failed (or passed, severity "ok").
struct Finding {
  std::string test;      ///< test name ("" for the dataset)
  std::string check;     ///< e.g. "mass_conservation"
  std::string severity;  ///< "ok", "warning" or "error"
  std::string message;   ///< what was found, with the numbers, and what it implies
};

/// How the diagnosis models the tests (the `diagnosis` block; docs/diagnose.md).
struct DiagnosisSettings {
  std::string model;           ///< DEM deck (preparation stage) of the forward model
  double box = 0.05;           ///< model box cross-section side, m
  int particles_per_box = 100; ///< particles in a cube of side `box` (count ~ height)
  /// How each test's model sample starts: "auto" (swelled to the stated nu0 when that
  /// carries no more than twice the stamp pressure, else at the stamp pressure),
  /// "volume_fraction" (always swelled to nu0) or "stamp_pressure" (the model deck's stage).
  std::string initial_state = "auto";
  std::optional<std::uint64_t> seed;  ///< packing seed of the model samples (unset: the model deck's)
  std::string key = "diagnosis";      ///< the block these settings come from, for messages
  double loading_time = 1.0;   ///< duration of the model's loading, in the model deck's time unit
  double stress_floor = 0.02;  ///< c / peak: residuals ln((model + c)/(measured + c)) are relative above c
  int max_evaluations = 60;    ///< forward-model evaluations per candidate fit
  /// The bounded derivative-free search of each fit: "nelder_mead" (the project's) or
  /// "bobyqa" (NLopt's BOBYQA, Powell's quadratic-model trust region).
  std::string optimizer = "nelder_mead";
  std::vector<std::string> candidates;  ///< mechanisms to try (empty: every registered one)
  double heldout_fraction = 0.2;  ///< share of each curve held out (whole strain blocks)
  int threads = 0;             ///< forward runs at once (0: one per core)
  int noise_replicates = 4;    ///< further packings the fitted baseline runs on, for the model's own scatter (0: none)
};

struct Dataset {
  std::string file, name, source;
  std::vector<MeasuredTest> tests;
  std::vector<Finding> findings;
  DiagnosisSettings settings;
  bool has_curves() const;
};

class InputMap;
/// The `diagnosis` block (paths relative to `base`, the dataset's folder).
DiagnosisSettings read_diagnosis_settings(InputMap& m, const std::string& base);

/// Reads and validates `file`; consistency findings land in Dataset::findings.
Dataset read_dataset(const std::string& file, const std::vector<std::string>& overrides = {});

/// The consistency checks of one test (appended to `out`).
void check_consistency(const MeasuredTest& t, std::vector<Finding>& out);

}  // namespace fe2dem
