// SPDX-License-Identifier: MIT
#pragma once
// Cam Clay from one DEM material's virtual tests (the thesis's chapter 6, over seeds): the
// hydrostatic test's hardening table and elasticity (linear: the unloading bulk modulus;
// porous: kappa, e0, p_t) and the triaxial tests' critical state line, each with its
// scatter over the seeds, and the Cam Clay material they make. The runs are made by the
// caller (`fe2dem calibrate`); this is the arithmetic on their analyses' summaries
// (lab/protocols.h), so it can be checked on any data.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lab/sweep.h"
#include "lab/yield_surface.h"

namespace fe2dem {

struct CalibrationRuns {
  std::vector<nlohmann::json> hydrostatic;            ///< per seed: a `hydrostatic` analysis
  /// Further hydrostatic tests (e.g. a periodic cell beside the walls): name, per seed an
  /// analysis; each makes a material of its own with the same critical state and surface.
  std::vector<std::pair<std::string, std::vector<nlohmann::json>>> further_hydrostatic;
  std::vector<double> pressures;                      ///< the triaxial tests' confinements (Pa)
  std::vector<std::vector<nlohmann::json>> triaxial;  ///< [pressure][seed]: a `triaxial` analysis
  /// [probe][seed]: the stress probes of the yield points (none: beta and K not identified)
  std::vector<std::vector<ProbeCurve>> yield_probes;
  std::vector<std::pair<double, double>> yield_targets;  ///< [probe]: its (p, q) target, Pa
  double yield_preconsolidation = 0;  ///< the probes' isotropic yield pressure when known (Pa), else 0
};

struct CalibrationOptions {
  double nu = 0.3;  ///< Poisson's ratio: not identified by these tests, stated
  int points = 11;  ///< hardening table rows
  /// The material's elasticity: Abaqus's porous law through every unloading branch, or the
  /// porous law tied to the yield pressure (the hydrostatic analysis's `tied` fit), whose
  /// hardening table then has the tied elastic part removed.
  bool tied_elasticity = false;
};

/// A calibration study (docs/compare.md): the DEM runs it needs, as sweep cases.
struct CalibrationSpec {
  std::string file;
  std::vector<std::string> seeds;                ///< the seed key's values, as YAML text
  std::vector<std::string> confinements;         ///< the confinement keys' values, as YAML text
  std::vector<SweepCase> hydrostatic;            ///< one per seed
  std::string hydrostatic_name;                  ///< the first hydrostatic test's name ("" when one map)
  /// the further hydrostatic tests: name, one case per seed
  std::vector<std::pair<std::string, std::vector<SweepCase>>> further_hydrostatic;
  std::vector<std::vector<SweepCase>> triaxial;  ///< [confinement][seed]
  std::vector<std::vector<SweepCase>> yield_probes;       ///< [target][seed]: `fe2dem probe` runs
  std::vector<std::pair<double, double>> yield_targets;  ///< [target]: (p, q), Pa
  int yield_segment = 0;                                 ///< the probe segment of probe.csv (1-based)
  double yield_preconsolidation = 0;                     ///< Pa; 0: the surface's size is fitted
  CalibrationOptions options;
  int jobs = 0;  ///< 0: the number of cores
};

/// Reads a calibration file: `hydrostatic: {deck, set}` (or a list of such maps with a
/// `name` each: the first makes the material, each further one a material of its own with
/// the same critical state and yield surface), `triaxial: {deck, set,
/// confinement_keys, confinements}`, optionally `yield_points: {deck, set, seed_override,
/// segment, targets, preconsolidation}` (a probe deck whose path segment `segment` is a
/// `kind: stress` probe, run once per target (p, q) in Pa and seed; `seed_override` is the
/// override that sets the seed, `{seed}` standing for its value; the common `set` is not
/// applied to it; `preconsolidation`, the pressure the deck consolidates the point to before
/// unloading it, fixes the surface's isotropic yield pressure),
/// `seeds: {key, values}` (at least one), `set` (every DEM run, after the test's own), `nu`,
/// `hardening_points`, `elasticity` (porous or tied), `jobs`; decks relative to the file. `overrides` ("KEY=VALUE") change the calibration file's own values, as --set does
/// for a deck. A run's overrides: its test's `set`, the common `set`, then its seed and
/// confinement. Throws fe2dem::Error naming file, line, key and value.
CalibrationSpec read_calibration(const std::string& file, const std::vector<std::string>& overrides = {});

/// Mean, sample standard deviation (0 for one value) and the values.
nlohmann::json scatter(const std::vector<double>& values);

/// The calibration (docs/compare.md): `porous_elasticity`, `tied_elasticity` (with
/// opt.tied_elasticity: chi, m and kappa at the seeds' geometric-mean reference pressure), `linear_elasticity`,
/// `hardening` (log strain, Kirchhoff pressure, with the porous elastic part removed),
/// `hardening_linear` (engineering strain, Cauchy pressure, the linear elastic part
/// removed), `critical_state` (per confinement; the line q = M p + c fitted per seed to the
/// particles' Love-Weber p and q at the critical state, weighted by 1/p^2, and M from the
/// walls as the thesis took it), `not_identified` and `material` (the Cam Clay map a macro
/// deck reads: porous elasticity with a constant shear modulus, nu's at the geometric mean
/// of the table's pressures — the constant-nu law softens in drained shear, docs/macro.md —
/// M and tensile strength c/M from the line, the mean hardening table, and beta, K and
/// flow_M: from `yield_surface` where the probes identify them, else 1, 1 and 0 (associated)).
/// `yield_surface`: per probe and seed the bilinear yield point and the plastic flow past it;
/// per seed the surface fitted to its points with that seed's M and X, and the plastic
/// potential's slope flow_M fitted to the flow; beta, K, p_c, flow_M with their scatter, and
/// what the points identify. Throws
/// fe2dem::Error when a run lacks what it needs (no unloading branch, a triaxial without its
/// critical state). `further_hydrostatic`: per further hydrostatic test its name, its
/// elasticity and hardening sections and its `material`.
nlohmann::json calibrate_cam_clay(const CalibrationRuns& runs, const CalibrationOptions& opt);

}  // namespace fe2dem
