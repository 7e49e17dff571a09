// SPDX-License-Identifier: MIT
#pragma once
// What a fit gets wrong, structurally: per test the relative RMSE, bias, largest error,
// a runs test on the residual signs along the curve (Wald-Wolfowitz z: strongly negative
// = long runs = structure, not noise) and the lag-1 autocorrelation; along each covariate
// (strain, stress level, branch, platen within tests; strain rate, height/diameter,
// temperature between tests) the mean residual in bins or per test, its spread and its
// Spearman correlation; and a statement in words of the largest effect, the ones that do
// not matter, and covariates this dataset varies together.
#include <string>
#include <vector>

#include "diagnose/dataset.h"
#include "diagnose/fit.h"

namespace fe2dem {

struct TestResidualStats {
  std::string test;
  int n = 0;
  double rmse_rel = 0, bias_rel = 0, max_abs_rel = 0;  ///< as fractions (e^r - 1)
  double runs_z = 0;       ///< Wald-Wolfowitz z of the residual signs along the curve
  double lag1 = 0;         ///< lag-1 autocorrelation of the residuals
};

struct CovariateEffect {
  std::string name;
  bool between_tests = false;  ///< a per-test covariate (rate, slenderness, temperature)
  std::vector<double> centre, mean;  ///< bin (or test) covariate value and mean residual (fraction)
  std::vector<double> lo, hi;        ///< bin ranges
  double spread = 0;           ///< largest minus smallest bin mean (fraction)
  double spearman = 0;
};

struct ResidualStructure {
  std::vector<TestResidualStats> tests;
  std::vector<CovariateEffect> covariates;   ///< largest spread first
  std::vector<std::string> collinear;        ///< "a and b vary together across tests (r = ...)"
  double runs_z_worst = 0;
  std::string statement;                     ///< the words for the report
};

/// Covariate value of one residual ("" names from covariate::).
double covariate_value(const std::string& name, const Residual& r, const Dataset& d);

ResidualStructure analyse_residuals(const Evaluation& e, const Dataset& d);

}  // namespace fe2dem
