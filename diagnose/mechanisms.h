// SPDX-License-Identifier: MIT
#pragma once
// The model and its candidate extensions. The baseline is the DEM model as the thesis
// calibrated it (chapter 5): the plastic stiffness k1 (with k2*, kc and the tangential
// springs as the model deck sets them), the test friction mu, a smooth mold wall, and a
// stress scale s (the thesis's time unit t_u: in quasi-static DEM every stress scales with
// the stiffnesses, sigma_u = m_u / (x_u t_u^2), eq. 24), fitted in closed form. A candidate
// mechanism is a physical extension of the DEM model (micro/) with its own parameters:
// one class here, registered in mechanism_registry(). It states the cause in words, the
// covariates it acts along (used to say which test would separate two mechanisms), and
// whether a dataset can inform it at all.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "diagnose/dataset.h"
#include "diagnose/forward_model.h"

namespace fe2dem {

/// A fitted parameter: bounds, a start, and whether it is searched on a log scale.
struct ParamSpec {
  std::string name, unit, description;
  double initial = 0, lo = 0, hi = 0;
  bool log_scale = true;
  /// A stress of the model: the physical value is the stress scale s times it.
  bool model_stress = false;
  /// How far the search may widen [lo, hi] when a fit ends at a bound (NaN: not beyond it).
  double hard_lo = NAN, hard_hi = NAN;
  /// A mechanism's parameter value at which the mechanism vanishes (its limit that is the
  /// baseline; NaN: none).
  double neutral = NAN;
};

/// The covariates residuals are examined along (and mechanisms act along).
namespace covariate {
inline constexpr const char* strain = "strain";
inline constexpr const char* stress = "stress_level";
inline constexpr const char* rate = "strain_rate";
inline constexpr const char* slenderness = "height_over_diameter";
inline constexpr const char* temperature = "temperature";
inline constexpr const char* branch = "branch";
inline constexpr const char* platen = "platen";
}  // namespace covariate

class Mechanism {
 public:
  virtual ~Mechanism() = default;
  virtual std::string name() const = 0;
  /// The physical cause, in words, for the report.
  virtual std::string cause() const = 0;
  virtual std::vector<ParamSpec> params(const Dataset& d, const ForwardModel& m) const = 0;
  /// Covariates this mechanism makes the stress depend on beyond the baseline.
  virtual std::vector<std::string> covariates() const = 0;
  /// "" when the dataset can inform the mechanism, else why it cannot.
  virtual std::string not_applicable(const Dataset&) const { return ""; }
  /// This mechanism's parameter values that reproduce (or approach) `other`'s fit with
  /// values `v` (params() order of each), when one contains the other as a limit; empty
  /// otherwise. Starts for the fits, so that nested mechanisms are compared at their
  /// optima rather than at where the search stopped.
  virtual std::vector<double> start_from(const Mechanism& other, const std::vector<double>& v) const {
    (void)other;
    (void)v;
    return {};
  }
  /// Changes test `test`'s compaction for the parameter values `v` (params() order).
  virtual void apply(const double* v, int test, const ForwardModel& m, CompactionSetup& s) const = 0;
};

/// Every registered mechanism, in a fixed order.
const std::vector<std::unique_ptr<Mechanism>>& mechanism_registry();
/// One by name; throws fe2dem::Error listing the registered names when unknown.
const Mechanism& find_mechanism(const std::string& name);

/// In words, the tests that would separate mechanism a from b (those varying a covariate
/// only one of them acts along), and those of that kind the dataset already has.
std::string separating_test(const Mechanism& a, const Mechanism& b, const Dataset& d);

/// The baseline's parameters (k1 in the model deck's stiffness unit, mu) and setup.
std::vector<ParamSpec> baseline_params(const ForwardModel& m);
CompactionSetup baseline_setup(const double* v, const ForwardModel& m);

}  // namespace fe2dem
