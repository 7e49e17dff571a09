// SPDX-License-Identifier: MIT
#pragma once
// The model's own scatter. A reduced DEM sample is one packing of many: run at the same
// parameters on another packing (another seed of the same preparation), the same test
// gives another curve. The diagnosis runs its fitted baseline on `replicates` further
// packings; the spread of the residuals across packings (pooled per test, platen and
// branch) is the model's variance, which the likelihood adds to the measurement's
// (fitted); and a candidate's held-out gain counts only if it replicates: run at its
// optimum on the same further packings, it must beat the baseline there too, on average
// by the gain threshold and by more than twice the standard error of that mean. Every
// candidate is fitted on the same packings (common random numbers).
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <vector>

#include "diagnose/fit.h"

namespace fe2dem {

struct ModelNoise {
  std::vector<std::uint64_t> seeds;        ///< packing seeds, the diagnosis's own first
  std::vector<double> heldout_rmse_rel;    ///< per packing, at the fitted baseline
  std::vector<double> variance;            ///< per residual: variance of r across packings (pooled)
  double scatter_rms = 0;                  ///< sqrt of the mean variance over the fitted points
  double heldout_scatter = 0;              ///< sd / mean of the held-out relative RMSE across packings
  bool estimated() const { return seeds.size() > 1; }
  /// The further packings' models (their datasets first: a model refers to its dataset).
  std::vector<std::unique_ptr<Dataset>> datasets;
  std::vector<std::unique_ptr<ForwardModel>> models;
};

/// A candidate's held-out gain over the baseline on every packing (the diagnosis's own
/// first): 1 - its held-out relative RMSE at `at` over the baseline's there.
struct ReplicatedGain {
  std::vector<double> per_packing;
  double mean = 0, std_error = 0;
};

/// Runs candidate `c` at `at.values` on `replicates` further packings (seeds after the
/// model's own) and pools the spread; progress to `log`.
ModelNoise estimate_model_noise(const ForwardModel& fm, const Candidate& c, const Evaluation& at, int replicates,
                                std::ostream* log);

/// Runs candidate `c` at `at.values` on the further packings of `n` and compares it with
/// the baseline's held-out error there (`own_gain`: the gain on the diagnosis's packing).
ReplicatedGain replicate_gain(const ModelNoise& n, const Candidate& c, const Evaluation& at, double own_gain);

/// -2 ln L + k ln n over the fitted points of `e`, each residual with variance
/// sigma_e^2 + v_i (v: the model's, empty for none; sigma_e^2 >= 0 profiled out and
/// returned in `sigma_e` when given). With v = 0 it differs from n ln(SSE/n) + k ln n by a
/// constant only.
double noisy_bic(const Evaluation& e, const std::vector<double>& v, int k, double* sigma_e = nullptr);

}  // namespace fe2dem
