// SPDX-License-Identifier: MIT
#pragma once
// Pieces of a diagnosis's outputs: numbers and percentages as the report prints them, the
// JSON of findings and fitted parameters, the parameter text, and the curves and residual
// tables (curves.csv, residuals.csv).
#include <nlohmann/json.hpp>
#include <string>

#include "base/output.h"
#include "diagnose/dataset.h"
#include "diagnose/fit.h"

namespace fe2dem::report {

/// x to `precision` significant digits, "n/a" when not finite.
std::string num(double x, int precision = 4);
/// A fraction as a percentage with one decimal, "n/a" when not finite.
std::string pct(double f);
nlohmann::json finding_json(const Finding& f);
/// Every parameter of a fit: value, standard error, 2-SE interval, unit, description.
nlohmann::json params_json(const Fit& f);
/// "name = value ± se unit, ..." from parameter `from` on.
std::string params_text(const Fit& f, std::size_t from = 0);
/// Runs scripts/`script` with Debian's python3 (which has matplotlib) on out's staging
/// folder; whether it drew its figures (if not, its output stays in plot.log).
bool draw_figures(const OutputDir& out, const std::string& script);
/// curves.csv (measured, baseline and extended model per point and platen) and residuals.csv.
void write_csvs(const OutputDir& out, const Dataset& d, const Evaluation& base, const Evaluation& ext);

}  // namespace fe2dem::report
