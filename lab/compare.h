// SPDX-License-Identifier: MIT
#pragma once
// The same load path in several models (the DEM, Cam Clay variants, FE²): each model's
// stress-strain curve read from its run's CSV, compared with a reference model's on the
// loading branch (stress at given strains, RMS over the branch, relative and in log) and
// on the unloading branch (the residual strain where the stress has gone). The runs are
// made by the caller (`fe2dem compare`); this is the arithmetic, checked on any curves.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lab/sweep.h"

namespace fe2dem {

/// A stress-strain curve, compression positive, in the order of the run: loading up to the
/// largest strain, unloading after it.
struct Curve {
  std::vector<double> strain, stress;
  std::vector<double> pressure;  ///< the mean stress at each record (Pa), when the spec names it
};

/// Which columns of which CSV make a model's curve: strain = strain_scale x the `strain`
/// column (e.g. -1/height of a displacement), stress = scale x the mean of the `stress` columns,
/// on the rows whose `where_column` (when given) equals `where_value`: one stage of a DEM run
/// or one segment of a probe's path.
struct CurveSpec {
  std::string file;
  std::string strain;
  std::vector<std::string> stress;
  double scale = 1;
  double strain_scale = 1;
  std::string where_column;
  double where_value = 0;
  std::string pressure;  ///< optional: a column of the mean stress (Pa, compression positive)
  bool where_from = false;  ///< the rows whose where_column is at least where_value (several stages)
  /// Strains of the form 1 - ratio (1 - V/V0, 1 - h/h0) made relative to the first row
  /// read: 1 - (1 - e) / (1 - e_first), e.g. a run's volumetric strain from a stage's start.
  bool rebase = false;
};

/// Reads a curve; throws fe2dem::Error naming the file and a missing column, or when fewer
/// than 2 rows are left.
Curve read_curve(const std::filesystem::path& csv, const CurveSpec& spec);

/// Per model: the peak stress and strain, the stress at `strains` on the loading branch
/// (null outside it), the residual strain (unloading: where the stress first falls to
/// 1e-3 of the peak, interpolated; null if it never does), the stress over the pressure at
/// the largest strain (where the curves have a pressure), and against the reference
/// (models[reference]) at the reference's loading records within both branches: the RMS
/// of the stress difference over the reference's peak, the RMS of ln(stress ratio) where
/// both exceed 1e-3 of their peaks, and the relative difference at `strains`.
nlohmann::json compare_curves(const std::vector<std::string>& names, const std::vector<Curve>& curves,
                              std::size_t reference, const std::vector<double>& strains);

/// The indices where a series turns (its first and last included): an extreme counts once
/// the series has come back from it by more than `tol` (a ripple smaller than tol is none).
std::vector<std::size_t> turning_points(const std::vector<double>& s, double tol);

/// Load-unload cycles, per model: the branches between the stress's turning points (an
/// extreme counts once the stress has come back from it by `reversal` times the curve's
/// stress range, so a servo's ripple is not a cycle); per branch its stresses and strains
/// at both ends, the strain change and the secant modulus; per loop (an unloading and the
/// reloading after it back to the stress the unloading started from, within the reversal
/// tolerance, and cut there) the work put in,
/// the integral of stress d strain around it (J/m3 for stresses in Pa; zero for an elastic
/// loop), and the strain it leaves (ratcheting); against the reference's branch of the
/// same number, the relative strain change and the RMS of the difference between the
/// strains from the branches' starts at the reference's stresses, over the reference's
/// change. A model with another number of branches is compared on those they share.
/// Per model: {name, turning_rows (the curve's rows where its branches start and end),
/// branches: [...]}.
nlohmann::json compare_cycles(const std::vector<std::string>& names, const std::vector<Curve>& curves,
                              std::size_t reference, double reversal);

struct ComparisonModel {
  std::string name;
  SweepCase run;  ///< its run (command dem or macro, deck, overrides)
  CurveSpec curve;
};

struct ComparisonSpec {
  std::string file, title;
  std::string x_label = "strain";  ///< what the curves' abscissa is (the figure's axis)
  std::vector<ComparisonModel> models;
  std::size_t reference = 0;
  std::vector<double> strains;
  double cycles_reversal = 0;  ///< `cycles: {reversal}`: compare_cycles too (0: not)
  int jobs = 0;
};

/// Reads a comparison file (docs/compare.md): `title`, `x_label`, `reference` (a model's name),
/// `strains`, `cycles: {reversal}`, `models: [{name, command: dem | macro | probe, deck, set,
/// curve: {file, strain, stress, scale, strain_scale, where: {column, value | from}, rebase,
/// pressure}}]`, `set` (every run), `jobs`; decks relative to the file; `overrides` change
/// the file's own values. Throws fe2dem::Error naming file, line, key and value.
ComparisonSpec read_comparison(const std::string& file, const std::vector<std::string>& overrides = {});

}  // namespace fe2dem
