// SPDX-License-Identifier: MIT
#pragma once
// The diagnosis of the continuum model: with the DEM's (or FE²'s) response on several
// laboratory paths as the measurement and Cam Clay as the model, what Cam Clay gets wrong,
// which extension names the cause, and what the extension gains on paths it was not fitted
// on (docs/diagnose.md, "The continuum model").
//
// The model is the material file's Cam Clay driven along each path at one material point
// (diagnose/material_paths.h). The baseline refits the material's own constants to all the
// paths: the hardening table's level (a factor on p_c), the elastic constants (porous: kappa
// and G; linear: E) and M. A candidate adds a physical extension (the wet-side shape beta,
// non-associated flow, an initial overconsolidation) or swaps a part (linear for porous
// elasticity). Residuals
// are r = ln((model + c)/(measured + c)) per stress channel (c the stress floor's share of
// the channel's peak), and (model - measured) / peak |measured| for a strain channel (the
// triaxial's volumetric strain), on each branch resampled to a fixed number of points, so
// every path weighs alike. Selection is diagnose's: BIC lower by 10 (on the effective number
// of residuals, which are correlated along a curve) and a held-out gain of 10 %, where held
// out means left out: each path is predicted by the fit on the others.
#include <cmath>
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "diagnose/material_paths.h"
#include "macro/material/cam_clay.h"

namespace fe2dem {

struct ContinuumPath {
  std::string name;
  std::vector<std::string> files;  ///< the CSVs it came from: one, or replicates averaged
  PathKind kind = PathKind::uniaxial_strain;
  double confinement = 0;  ///< triaxial: lateral stress; other kinds: the preparation pressure (Pa)
  double compaction = 0;   ///< simple_shear: the uniaxial strain before the shear
  std::vector<double> strain;
  std::vector<bool> unloading;
  std::vector<std::string> channels;          ///< path_channels(kind) that were measured
  std::vector<int> channel_index;             ///< their index in PathResponse::channels
  std::vector<std::vector<double>> measured;  ///< per channel, per record (Pa)
  std::vector<double> peak;                   ///< per channel: the measured peak
  /// Per channel and record: the replicates' standard deviation of ln(v + c), the
  /// residuals' measure (NaN with one file).
  std::vector<std::vector<double>> scatter;
  /// Unloading records left out (over the replicates) because the test's platens went on
  /// pulling on the sample after the stress they carry turned tensile (the DEM's adhesive
  /// walls): the model's platens leave there.
  int dropped_in_tension = 0;
};

struct ContinuumDataset {
  std::string file, name, source;
  std::string material_file;
  CamClayParams material;
  std::vector<ContinuumPath> paths;
  std::vector<std::string> candidates;  ///< names; default every registered one
  int max_evaluations = 400;            ///< per fit
  int points_per_branch = 30;           ///< loading records per path (unloading: half)
  double stress_floor = 0.02;
};

/// Reads a continuum dataset (docs/diagnose.md): `name`, `source`, `material` (a material
/// file: `material: {model: cam_clay, ...}`), `paths: [{name, kind, confinement, curve:
/// {file (or a list: replicates), strain, branch, stage: {column, value}, channels: {NAME:
/// COLUMN or [COLUMNS]}}}]`,
/// `diagnosis: {candidates, max_evaluations, points_per_branch, stress_floor}`; paths
/// relative to the file. Throws fe2dem::Error naming file, line, key and value.
ContinuumDataset read_continuum_dataset(const std::string& file, const std::vector<std::string>& overrides = {});

/// A fitted parameter of the continuum model.
struct ContinuumParam {
  std::string name, unit, description;
  double initial = 0, lo = 0, hi = 0;
  bool log_scale = true;
  double neutral = NAN;  ///< a mechanism's value at which it vanishes (NaN: none)
  /// The search's coordinate (the logarithm on a log scale) and back.
  double u(double v) const { return log_scale ? std::log(v) : v; }
  double value(double u) const { return log_scale ? std::exp(u) : u; }
};

/// A candidate: the baseline's parameters (less those it replaces) and its own.
struct ContinuumCandidate {
  std::string name, cause;
  std::vector<ContinuumParam> params;
  std::size_t n_baseline = 0;  ///< params[0, n_baseline) are the baseline's
  std::string not_applicable;  ///< "" when the data inform it, else why not
  /// Cam Clay for path `path` at values v (params order); throws fe2dem::Error outside the
  /// model's domain.
  CamClayParams material(const std::vector<double>& v, const ContinuumDataset& d, const ContinuumPath& path) const;
  bool replaces_porous = false;  ///< linear elasticity in place of the porous law
};

/// The baseline and every registered extension for dataset d, in a fixed order.
std::vector<ContinuumCandidate> continuum_candidates(const ContinuumDataset& d);

/// The model's curves at values v: per path, its response at the records.
std::vector<PathResponse> run_continuum(const ContinuumCandidate& c, const std::vector<double>& v,
                                        const ContinuumDataset& d);

/// Residuals of path `p` (per channel and record, concatenated); empty if the run failed.
std::vector<double> continuum_residuals(const ContinuumPath& p, const PathResponse& r, double stress_floor);

/// Runs the diagnosis; writes report.md, summary.json and curves.csv into `out` (an
/// existing folder) and returns the summary. Progress to `log`.
nlohmann::json diagnose_continuum(const ContinuumDataset& d, const std::filesystem::path& out, std::ostream* log);

}  // namespace fe2dem
