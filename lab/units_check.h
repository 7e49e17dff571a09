// SPDX-License-Identifier: MIT
#pragma once
// Consistency check of a parameter table that prints each quantity both in
// non-dimensional units and dimensionally (the form of the thesis's Table 6): every
// dimensional value is recomputed from the non-dimensional one with the table's own unit
// system, mismatches are reported, and for each mismatch the time unit that the printed
// value implies is given (and recognised when it is the stated one, rounded).
#include <string>
#include <vector>

namespace fe2dem {

struct UnitsCheckRow {
  std::string property, symbol, si_unit;
  std::string dimensionless_text, dimensional_text;  ///< as printed
  std::vector<double> dimensionless, printed, converted;  ///< per alternative/range end
  double worst_relative_error = 0;
  bool consistent = true;
  std::string explanation;  ///< for inconsistent rows
};

struct UnitsCheck {
  std::string file;
  double time_unit = 1, length_unit = 1, mass_unit = 1;  ///< from the table's own rows
  std::vector<UnitsCheckRow> rows;
  int n_inconsistent = 0;
};

/// Reads a CSV with columns property,symbol,dimensionless,dimensional,si_unit ('#' lines
/// are comments). Values may be numbers, products/quotients with sqrt(), alternatives
/// "a|b|c" or ranges "a-b". `tolerance` is the relative difference accepted as rounding
/// of the printed value.
UnitsCheck check_units_table(const std::string& file, double tolerance = 5e-3);

/// Evaluates a value expression: numbers, * and /, sqrt(...). Throws fe2dem::Error.
double evaluate_expression(const std::string& text);

}  // namespace fe2dem
