// SPDX-License-Identifier: MIT
#include "lab/units_check.h"

#include <cctype>
#include <cmath>
#include <sstream>

#include "base/error.h"
#include "base/format.h"
#include "base/csv_table.h"
#include "base/units.h"

namespace fe2dem {

namespace {

// expr := term (('*' | '/') term)* ;  term := number | 'sqrt' '(' expr ')' | '(' expr ')'
class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}
  double parse() {
    const double v = expr();
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + s_.substr(pos_) + "'");
    return v;
  }

 private:
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  [[noreturn]] void fail(const std::string& why) const {
    FE2DEM_FAIL("cannot evaluate '" << s_ << "': " << why);
  }
  double expr() {
    double v = term();
    for (;;) {
      skip();
      if (pos_ < s_.size() && (s_[pos_] == '*' || s_[pos_] == '/')) {
        const char op = s_[pos_++];
        const double r = term();
        v = op == '*' ? v * r : v / r;
      } else {
        return v;
      }
    }
  }
  double term() {
    skip();
    if (s_.compare(pos_, 4, "sqrt") == 0) {
      pos_ += 4;
      skip();
      if (pos_ >= s_.size() || s_[pos_] != '(') fail("expected '(' after sqrt");
      ++pos_;
      const double v = expr();
      skip();
      if (pos_ >= s_.size() || s_[pos_] != ')') fail("expected ')'");
      ++pos_;
      return std::sqrt(v);
    }
    if (pos_ < s_.size() && s_[pos_] == '(') {
      ++pos_;
      const double v = expr();
      skip();
      if (pos_ >= s_.size() || s_[pos_] != ')') fail("expected ')'");
      ++pos_;
      return v;
    }
    const char* begin = s_.c_str() + pos_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail("expected a number at '" + s_.substr(pos_) + "'");
    if (!std::isfinite(v))
      fail("'" + std::string(begin, static_cast<std::size_t>(end - begin)) + "' is not a finite number");
    pos_ += static_cast<std::size_t>(end - begin);
    return v;
  }
  const std::string& s_;
  std::size_t pos_ = 0;
};

// "a|b|c" -> alternatives; "a-b" (a '-' not part of an exponent) -> the two range ends.
std::vector<double> values(const std::string& text) {
  std::vector<double> out;
  std::string part;
  std::stringstream alts(text);
  while (std::getline(alts, part, '|')) {
    std::size_t dash = std::string::npos;
    for (std::size_t k = 1; k < part.size(); ++k)
      if (part[k] == '-' && part[k - 1] != 'e' && part[k - 1] != 'E' && part[k - 1] != '(') {
        dash = k;
        break;
      }
    if (dash == std::string::npos) {
      out.push_back(evaluate_expression(part));
    } else {
      out.push_back(evaluate_expression(part.substr(0, dash)));
      out.push_back(evaluate_expression(part.substr(dash + 1)));
    }
  }
  return out;
}

Dim parse_unit(const std::string& u, const std::string& where) {
  if (u == "-" || u.empty()) return dims::none;
  Dim d;
  std::string num = u, den;
  if (const auto slash = u.find('/'); slash != std::string::npos) {
    num = u.substr(0, slash);
    den = u.substr(slash + 1);
  }
  const auto apply = [&](const std::string& part, int sign) {
    std::size_t k = 0;
    while (k < part.size()) {
      int* target = nullptr;
      if (part.compare(k, 2, "kg") == 0) {
        target = &d.mass;
        k += 2;
      } else if (part[k] == 'm') {
        target = &d.length;
        k += 1;
      } else if (part[k] == 's') {
        target = &d.time;
        k += 1;
      } else if (part[k] == '1') {
        k += 1;
        continue;
      } else {
        FE2DEM_FAIL(where << ": unit '" << u << "' is not a product of kg, m and s");
      }
      int e = 1;
      if (k < part.size() && std::isdigit(static_cast<unsigned char>(part[k]))) e = part[k++] - '0';
      *target += sign * e;
    }
  };
  apply(num, 1);
  apply(den, -1);
  return d;
}


}  // namespace

double evaluate_expression(const std::string& text) {
  const double v = Parser(text).parse();
  if (!std::isfinite(v)) FE2DEM_FAIL("cannot evaluate '" << text << "': the result is not finite");
  return v;
}

UnitsCheck check_units_table(const std::string& file, double tolerance) {
  const CsvTable table = CsvTable::read(file);
  const std::vector<std::string>& h = table.header();
  if (!(h.size() >= 5 && h[0] == "property" && h[1] == "symbol" && h[2] == "dimensionless" && h[3] == "dimensional" &&
        h[4] == "si_unit"))
    FE2DEM_FAIL(file << ":" << table.header_line()
                     << ": expected the header property,symbol,dimensionless,dimensional,si_unit");
  UnitsCheck out;
  out.file = file;
  std::vector<std::pair<int, std::vector<std::string>>> raw;
  for (const CsvTable::Row& r : table.rows()) {
    if (r.cells.size() < 5) FE2DEM_FAIL(file << ":" << r.line << ": expected 5 columns, found " << r.cells.size());
    raw.emplace_back(r.line, r.cells);
  }
  // The table's own fundamental units (1 m, 1 kg, 1 s where a row is absent): each row's
  // non-dimensional value is 1 (the unit in itself), its dimensional value the unit in SI,
  // positive.
  int units_found = 0;
  for (const auto& [no, c] : raw) {
    double* unit = c[0] == "time_unit" ? &out.time_unit : c[0] == "length_unit" ? &out.length_unit
                 : c[0] == "mass_unit" ? &out.mass_unit : nullptr;
    if (!unit) continue;
    ++units_found;
    double one = 0;
    try {
      one = evaluate_expression(c[2]);
      *unit = evaluate_expression(c[3]);
    } catch (const Error& e) {
      FE2DEM_FAIL(file << ":" << no << ": " << e.what());
    }
    if (one != 1)
      FE2DEM_FAIL(file << ":" << no << ": " << c[0] << " has the non-dimensional value '" << c[2]
                       << "'; a unit is 1 in itself");
    if (!(*unit > 0)) FE2DEM_FAIL(file << ":" << no << ": " << c[0] << " is '" << c[3] << "'; a unit is positive");
  }
  if (raw.size() == static_cast<std::size_t>(units_found)) FE2DEM_FAIL(file << ": no parameter rows besides the units");
  Units units;
  units.system = "thesis";
  units.time_unit = out.time_unit;
  units.length_unit = out.length_unit;
  units.mass_unit = out.mass_unit;
  for (const auto& [no, c] : raw) {
    const std::string where = file + ":" + std::to_string(no);
    UnitsCheckRow r;
    r.property = c[0];
    r.symbol = c[1];
    r.dimensionless_text = c[2];
    r.dimensional_text = c[3];
    r.si_unit = c[4];
    if (r.property == "time_unit" || r.property == "length_unit" || r.property == "mass_unit") continue;
    const Dim d = parse_unit(r.si_unit, where);
    try {
      r.dimensionless = values(c[2]);
      r.printed = values(c[3]);
    } catch (const Error& e) {
      FE2DEM_FAIL(where << ": " << e.what());
    }
    FE2DEM_CHECK(r.dimensionless.size() == r.printed.size(),
                 where << ": " << r.dimensionless.size() << " non-dimensional values but "
                       << r.printed.size() << " dimensional ones");
    for (std::size_t k = 0; k < r.printed.size(); ++k) {
      const double conv = r.dimensionless[k] * units.to_si(d);
      r.converted.push_back(conv);
      const double err = std::abs(r.printed[k] - conv) / std::max(std::abs(conv), 1e-300);
      r.worst_relative_error = std::max(r.worst_relative_error, err);
    }
    r.consistent = r.worst_relative_error <= tolerance;
    if (!r.consistent) {
      ++out.n_inconsistent;
      std::ostringstream why;
      why << "printed " << r.dimensional_text << " " << r.si_unit << ", but " << r.dimensionless_text
          << " in the table's units is " << format_number(r.converted[0], 6) << " " << r.si_unit << " ("
          << format_number(100 * (r.printed[0] / r.converted[0] - 1), 6) << "%)";
      if (d.time != 0) {
        // The time unit that reproduces the printed value (other units as stated).
        const double rest = units.to_si(Dim{d.mass, d.length, 0});
        const double implied = std::pow(r.printed[0] / (r.dimensionless[0] * rest), 1.0 / d.time);
        why << "; it follows from t_u = " << format_number(implied, 6) << " s instead of " << format_number(out.time_unit, 6)
            << " s";
        for (int digits = 1; digits <= 4; ++digits) {
          const double scale = std::pow(10.0, digits - 1 - std::floor(std::log10(out.time_unit)));
          const double rounded = std::round(out.time_unit * scale) / scale;
          if (std::abs(implied - rounded) <= 1e-3 * rounded) {
            why << ", i.e. the stated t_u rounded to " << digits << " significant digit"
                << (digits > 1 ? "s" : "") << " (1/t_u = " << format_number(1.0 / rounded, 6) << " 1/s)";
            break;
          }
        }
      } else {
        why << "; no unit scaling applies to this quantity, so the printed value is a transcription or arithmetic error";
      }
      r.explanation = why.str();
    }
    out.rows.push_back(r);
  }
  return out;
}

}  // namespace fe2dem
