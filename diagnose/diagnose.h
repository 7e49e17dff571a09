// SPDX-License-Identifier: MIT
#pragma once
// `fe2dem diagnose DATASET.yaml --out DIR` (docs/diagnose.md): from measured compaction
// curves to what the model gets wrong, its physical cause, the extended model and the
// gain. 1. Validates the dataset and reports its consistency findings. 2. Calibrates the
// baseline DEM model (k1, mu, stress scale). 3. Analyses the structure of its residuals.
// 4. Fits every applicable registered mechanism and compares them by the Bayesian
// information criterion (which charges for added parameters) and the error on held-out
// parts of the curves; names the winner, the runner-up and the margin, says "no
// significant discrepancy" when nothing beats the baseline, and says when the data
// cannot separate the two best (naming the test that would). 5. Reports the held-out
// gain and the fitted parameters with standard errors. Outputs: DIR/report.md (with
// curves.png and residuals.png), DIR/summary.json, DIR/curves.csv, DIR/residuals.csv,
// DIR/candidates.csv, the model samples under DIR/model/.
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fe2dem {

/// Selection thresholds: a candidate beats the baseline when its BIC is lower by at least
/// kSignificantBic (Kass & Raftery's "very strong" evidence) and its held-out relative
/// RMSE is lower by at least kSignificantGain; two candidates are told apart when their
/// BICs differ by at least kSeparableBic.
inline constexpr double kSignificantBic = 10.0;
inline constexpr double kSignificantGain = 0.10;
inline constexpr double kSeparableBic = 10.0;
/// The model's residual scatter between packings (RMS) above which the diagnosis says its
/// particles per box are too few for effects of a few percent.
inline constexpr double kSizeScatter = 0.05;

struct DiagnoseOptions {
  std::filesystem::path out;
  std::vector<std::string> overrides;  ///< on the dataset file, KEY.PATH=VALUE
  std::ostream* log = nullptr;
};

/// A dataset of measured compaction curves (the DEM model's diagnosis), or one with `paths`
/// (the continuum model's: diagnose/continuum.h), told apart by that key.
nlohmann::json run_diagnosis(const std::string& dataset_file, const DiagnoseOptions& opt);
bool is_continuum_dataset(const std::string& dataset_file);
nlohmann::json run_continuum_diagnosis(const std::string& dataset_file, const DiagnoseOptions& opt);

}  // namespace fe2dem
