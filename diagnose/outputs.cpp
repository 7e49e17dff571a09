// SPDX-License-Identifier: MIT
#include "diagnose/outputs.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include "base/format.h"
#include "diagnose/structure.h"

namespace fe2dem::report {

std::string num(double x, int precision) { return std::isfinite(x) ? format_number(x, precision) : "n/a"; }

bool draw_figures(const OutputDir& out, const std::string& script) {
  const std::filesystem::path path = std::filesystem::path(FE2DEM_SCRIPTS_DIR) / script;
  if (!std::filesystem::exists(path) || !std::filesystem::exists("/usr/bin/python3")) return false;
  const std::string cmd = "/usr/bin/python3 '" + path.string() + "' '" + out.staging().string() + "' > '" +
                          out.path("plot.log").string() + "' 2>&1";
  const bool drawn = std::system(cmd.c_str()) == 0;
  if (drawn) std::filesystem::remove(out.path("plot.log"));
  return drawn;
}

std::string pct(double f) {
  if (!std::isfinite(f)) return "n/a";
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << 100 * f << " %";
  return os.str();
}

nlohmann::json finding_json(const Finding& f) {
  return {{"test", f.test}, {"check", f.check}, {"severity", f.severity}, {"message", f.message}};
}

nlohmann::json params_json(const Fit& f) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < f.candidate.params.size(); ++i) {
    const ParamSpec& p = f.candidate.params[i];
    const double v = f.best.values[i], se = f.std_error[i];
    j[p.name] = {{"value", v}, {"std_error", std::isfinite(se) ? nlohmann::json(se) : nlohmann::json()},
                 {"unit", p.unit}, {"description", p.description},
                 {"interval_2se", std::isfinite(se) ? nlohmann::json::array({std::max(p.lo, v - 2 * se), v + 2 * se}) : nlohmann::json()}};
    if (p.model_stress) j[p.name]["physical_Pa"] = f.best.scale * v;
    const int b = i < f.at_bound.size() ? f.at_bound[i] : 0;
    j[p.name]["at_bound"] = b == 0 ? nlohmann::json() : nlohmann::json(b < 0 ? "lower" : "upper");
    j[p.name]["bounds"] = {p.lo, p.hi};
    if (!f.packing_values.empty()) {
      std::vector<double> per;
      for (const auto& v : f.packing_values) per.push_back(v[i]);
      j[p.name]["packing_values"] = per;
      j[p.name]["gauss_newton_std_error"] = std::isfinite(f.gauss_newton_error[i]) ? nlohmann::json(f.gauss_newton_error[i]) : nlohmann::json();
    }
  }
  return j;
}

std::string params_text(const Fit& f, std::size_t from) {
  std::ostringstream os;
  for (std::size_t i = from; i < f.candidate.params.size(); ++i)
    os << (i > from ? ", " : "") << f.candidate.params[i].name << " = " << num(f.best.values[i])
       << " ± " << num(f.std_error[i], 2) << (f.candidate.params[i].unit == "-" ? "" : " " + f.candidate.params[i].unit)
       << (i < f.at_bound.size() && f.at_bound[i]
               ? std::string(" (**at its ") + (f.at_bound[i] < 0 ? "lower" : "upper") + " bound " +
                     num(f.at_bound[i] < 0 ? f.candidate.params[i].lo : f.candidate.params[i].hi) + ": a bound, not an estimate**)"
               : std::string());
  return os.str();
}

void write_csvs(const OutputDir& out, const Dataset& d, const Evaluation& base, const Evaluation& ext) {
  {
    std::ofstream f(out.path("curves.csv"));
    f << "test,point,branch,platen,strain,measured_Pa,baseline_Pa,extended_Pa,fitted,heldout\n";
    f.precision(10);
    for (std::size_t ti = 0; ti < d.tests.size(); ++ti) {
      const MeasuredTest& t = d.tests[ti];
      if (t.points.empty()) continue;
      const auto bm = base.curves[ti].measured(t), bo = base.curves[ti].other(t);
      const auto em = ext.curves[ti].measured(t), eo = ext.curves[ti].other(t);
      std::set<std::pair<int, bool>> fitted, held;
      for (const Residual& r : base.residuals) {
        if (r.test != int(ti)) continue;
        (r.heldout ? held : fitted).insert({r.point, r.other_platen});
      }
      const char* at = t.measured_at == Platen::Top ? "top" : "bottom";
      const char* op = t.measured_at == Platen::Top ? "bottom" : "top";
      for (std::size_t k = 0; k < t.points.size(); ++k) {
        const MeasuredPoint& p = t.points[k];
        const auto row = [&](const char* platen, bool other, double meas, double b, double e) {
          const bool h = held.count({int(k), other}) > 0;
          const bool fi = fitted.count({int(k), other}) > 0;
          f << t.name << "," << k << "," << (p.branch ? "unloading" : "loading") << "," << platen << ","
            << p.strain << "," << meas << "," << base.scale * b << "," << ext.scale * e << "," << fi << "," << h << "\n";
        };
        row(at, false, p.stress, bm[k], em[k]);
        if (t.has_other_platen) row(op, true, p.stress_other, bo[k], eo[k]);
      }
    }
  }
  std::ofstream f(out.path("residuals.csv"));
  f << "test,point,platen,heldout,strain,stress_Pa,strain_rate_per_s,height_over_diameter,temperature_C,branch,"
       "r_baseline,r_extended\n";
  f.precision(8);
  for (std::size_t k = 0; k < base.residuals.size(); ++k) {
    const Residual& r = base.residuals[k];
    const MeasuredTest& t = d.tests[r.test];
    const double re = k < ext.residuals.size() ? ext.residuals[k].r : NAN;
    f << t.name << "," << r.point << "," << (covariate_value(covariate::platen, r, d) > 0.5 ? "bottom" : "top") << ","
      << r.heldout << "," << t.points[r.point].strain << "," << r.measured << "," << t.strain_rate << ","
      << t.slenderness() << "," << t.temperature - 273.15 << "," << t.points[r.point].branch << "," << r.r << "," << re << "\n";
  }
}

}  // namespace fe2dem::report
