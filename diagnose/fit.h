// SPDX-License-Identifier: MIT
#pragma once
// Fitting a candidate (the baseline, or the baseline plus one mechanism) to the measured
// curves. Residuals are relative, r = ln(s sigma_model / sigma_measured), on every point
// above the stress floor, on the measured platen and, where a test gives it, the other
// one; s, the stress scale, is fitted in closed form (ln s = mean of ln(measured/model)).
// A held-out share of each curve - whole blocks of consecutive points, spread along the
// branch - is left out of the fit and scored afterwards. The other parameters are found
// by a bounded Nelder-Mead search (on log scales where a parameter is positive), started
// from a coarse scan of the mechanism's own parameters; their uncertainty is the
// Gauss-Newton (asymptotic) standard error from the Jacobian of the profiled residuals.
#include <functional>
#include <map>
#include <iosfwd>
#include <string>
#include <vector>

#include "diagnose/forward_model.h"
#include "diagnose/mechanisms.h"

namespace fe2dem {

/// One residual: a point of a test on one platen.
struct Residual {
  int test = 0, point = 0;
  bool other_platen = false;  ///< true: the platen opposite the one the test reports
  bool heldout = false;
  double measured = 0, model = 0;  ///< Pa; model = s sigma_model
  double r = 0;                    ///< ln((model + c) / (measured + c)), c the test's stress floor
};

struct Evaluation {
  std::vector<double> values;  ///< parameter values (baseline, then mechanism)
  double scale = 1;            ///< the stress scale s
  std::vector<Residual> residuals;
  std::vector<ModelCurve> curves;  ///< unscaled model stresses per test
  double sse = 0;                  ///< sum of r^2 over the fitted points
  int n_fit = 0, n_heldout = 0;
  double heldout_rmse_rel = 0, heldout_rmse_pa = 0, heldout_max_pa = 0;
};

/// A candidate: its parameter list and how values become a compaction setup.
struct Candidate {
  std::string name;                ///< "baseline" or the mechanism's name
  const Mechanism* mechanism = nullptr;
  std::vector<ParamSpec> params;   ///< baseline's, then the mechanism's
  CompactionSetup setup(const std::vector<double>& v, int test, const ForwardModel& m) const;
};

Candidate make_candidate(const Mechanism* mech, const Dataset& d, const ForwardModel& m);

struct Fit {
  Candidate candidate;
  Evaluation best;
  int evaluations = 0;
  double bic = 0, aic = 0;
  int n_params = 0;                 ///< fitted parameters, the scale included
  std::vector<double> std_error;    ///< per parameter, in its own unit (NaN: not estimable)
  /// Where the fit was repeated on further packings of the model (its own first): the
  /// values per packing; std_error then combines the Gauss-Newton error with their spread.
  std::vector<std::vector<double>> packing_values;
  std::vector<double> gauss_newton_error;
  /// Per parameter: -1 at its lower bound, +1 at its upper one (after any widening): the
  /// value is a bound, not an estimate; 0 inside.
  std::vector<int> at_bound;
  /// Whether every mechanism parameter (those after the first `n_baseline`) ends at the
  /// bound where the mechanism vanishes (ParamSpec::neutral's side: a smooth wall, no
  /// relaxation left, the least crushing the search considers). Such a fit has not shown
  /// its mechanism: what it gains over the baseline is a run-to-run difference of the model
  /// (a few stones that break, another path through the packing).
  bool mechanism_off(std::size_t n_baseline) const;
};

class Evaluator {
 public:
  explicit Evaluator(const ForwardModel& m);
  /// Runs the model for a candidate's values and scores it. The model is deterministic, so
  /// a point asked for again (a restart, a search continued from where another stopped) is
  /// scored from the curves of its first run.
  Evaluation evaluate(const Candidate& c, const std::vector<double>& values);
  /// Scores model curves against the data (the scale fitted on the non-held-out points).
  Evaluation score(std::vector<ModelCurve> curves, std::vector<double> values) const;
  /// Evaluations asked for, and the model runs they took (the rest came from the cache).
  int count() const { return count_; }
  int runs() const { return static_cast<int>(curves_.size()); }
  const ForwardModel& model() const { return m_; }

 private:
  const ForwardModel& m_;
  int count_ = 0;
  std::map<std::pair<std::string, std::vector<double>>, std::vector<ModelCurve>> curves_;  ///< by candidate and values
};

/// Fits the candidate, starting the baseline part at `start` (empty: its initial values);
/// `starts` are further complete starting points (all parameters, values); `scan`: begin
/// with a coarse scan of the mechanism's parameters (else the search starts at the best
/// of `start` and `starts`).
Fit fit_candidate(Evaluator& e, const Candidate& c, const std::vector<double>& start, int max_evaluations,
                  std::ostream* log, const std::vector<std::vector<double>>& starts = {}, bool scan = true);

/// Bounded Nelder-Mead minimisation of f over the box [lo, hi] from x0 (initial steps
/// `step`); at most max_evaluations calls of f. Returns the best point found.
std::vector<double> nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                                std::vector<double> x0, const std::vector<double>& step,
                                const std::vector<double>& lo, const std::vector<double>& hi,
                                int max_evaluations);

/// NLopt's BOBYQA over the same box, from x0 with initial trust-region steps `step`, at
/// most max_evaluations calls of f, stopping where a step moves no parameter by more than
/// 0.2 % of its initial step (its steps shrink with its trust region: Nelder-Mead's 2 %
/// ends it early in a curved valley, at (0.07, -0.01) on Rosenbrock's). A point where f is
/// not finite (a run rejected) enters its quadratic model as twice the worst finite value
/// so far. Returns the best point found.
std::vector<double> bobyqa(const std::function<double(const std::vector<double>&)>& f,
                           std::vector<double> x0, const std::vector<double>& step,
                           const std::vector<double>& lo, const std::vector<double>& hi,
                           int max_evaluations);

/// Bayesian information criterion n ln(SSE/n) + k ln n, and Akaike's n ln(SSE/n) + 2k.
double bic(double sse, int n, int k);
double aic(double sse, int n, int k);

}  // namespace fe2dem
