// SPDX-License-Identifier: MIT
#include "diagnose/diagnose.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <set>
#include <sstream>

#include "diagnose/dataset.h"
#include "diagnose/fit.h"
#include "diagnose/forward_model.h"
#include "diagnose/mechanisms.h"
#include "diagnose/structure.h"
#include "base/clock.h"
#include "base/error.h"
#include "base/format.h"
#include "base/output.h"

namespace fe2dem {

namespace fs = std::filesystem;

namespace {

std::string num(double x, int precision = 4) { return std::isfinite(x) ? format_number(x, precision) : "n/a"; }

std::string pct(double f) {
  if (!std::isfinite(f)) return "n/a";
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << 100 * f << " %";
  return os.str();
}

nlohmann::json finding_json(const Finding& f) {
  return {{"test", f.test}, {"check", f.check}, {"severity", f.severity}, {"message", f.message}};
}

// What a test varying one covariate (the other mechanism's held fixed) looks like.
std::string separating_design(const std::string& c) {
  if (c == covariate::rate) return "a test at another press speed with the same sample height (strain rate varied alone)";
  if (c == covariate::slenderness)
    return "a test with another sample height at the same strain rate (press speed scaled with l0)";
  if (c == covariate::platen) return "the force on the opposite platen as well (load cells top and bottom)";
  if (c == covariate::temperature) return "a test at another temperature with the same height and press speed";
  if (c == covariate::branch) return "an unloading branch (the press driven back while the force is recorded)";
  if (c == covariate::stress) return "tests stopped at different peak stresses";
  return "a test varying " + c;
}

std::string separating_test(const Mechanism& a, const Mechanism& b) {
  const auto ca = a.covariates(), cb = b.covariates();
  std::vector<std::string> only_a, only_b;
  for (const auto& c : ca)
    if (std::find(cb.begin(), cb.end(), c) == cb.end()) only_a.push_back(c);
  for (const auto& c : cb)
    if (std::find(ca.begin(), ca.end(), c) == ca.end()) only_b.push_back(c);
  std::ostringstream os;
  os << "to separate " << a.name() << " from " << b.name() << ": ";
  std::vector<std::string> ways;
  for (const auto& c : only_a) ways.push_back(separating_design(c) + " (only " + a.name() + " responds to it)");
  for (const auto& c : only_b) ways.push_back(separating_design(c) + " (only " + b.name() + " responds to it)");
  if (ways.empty()) return os.str() + "no covariate tells them apart; compare their fitted parameters with independent measurements";
  for (std::size_t k = 0; k < ways.size(); ++k) os << (k ? "; or " : "") << ways[k];
  return os.str();
}

// A complete start (baseline values, then the mechanism's) for `m` from another fit of a
// mechanism it contains or is contained in (Mechanism::start_from); empty when unrelated.
std::vector<double> nested_start(const Mechanism& m, const Fit& f, std::size_t n_baseline) {
  const std::vector<double> own(f.best.values.begin() + n_baseline, f.best.values.end());
  const std::vector<double> v = m.start_from(*f.candidate.mechanism, own);
  if (v.empty()) return {};
  std::vector<double> full(f.best.values.begin(), f.best.values.begin() + n_baseline);
  full.insert(full.end(), v.begin(), v.end());
  return full;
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
  }
  return j;
}

std::string params_text(const Fit& f, std::size_t from = 0) {
  std::ostringstream os;
  for (std::size_t i = from; i < f.candidate.params.size(); ++i)
    os << (i > from ? ", " : "") << f.candidate.params[i].name << " = " << num(f.best.values[i])
       << " ± " << num(f.std_error[i], 2) << (f.candidate.params[i].unit == "-" ? "" : " " + f.candidate.params[i].unit);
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

}  // namespace

nlohmann::json run_diagnosis(const std::string& dataset_file, const DiagnoseOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  std::ostream* log = opt.log;
  Dataset d = read_dataset(dataset_file, opt.overrides);
  OutputDir out(opt.out);
  nlohmann::json summary;
  summary["fe2dem_version"] = FE2DEM_VERSION;
  summary["input_file"] = dataset_file;
  summary["dataset"] = d.name;
  nlohmann::json findings = nlohmann::json::array();
  int n_warn = 0;
  for (const Finding& f : d.findings) {
    findings.push_back(finding_json(f));
    if (f.severity != "ok") ++n_warn;
  }
  summary["findings"] = findings;
  summary["n_inconsistent"] = n_warn;
  if (log) {
    *log << "[diagnose] " << dataset_file << ": " << d.tests.size() << " test(s), " << n_warn
         << " consistency finding(s)" << std::endl;
    for (const Finding& f : d.findings)
      if (f.severity != "ok") *log << "[diagnose]   " << f.test << " / " << f.check << ": " << f.message << std::endl;
  }
  std::ostringstream rep;
  rep << "# Diagnosis: " << d.name << "\n\n";
  if (!d.source.empty()) rep << "Source: " << d.source << "\n\n";
  rep << "Dataset `" << dataset_file << "`, " << d.tests.size() << " test(s).\n\n";
  rep << "| test | l0 (mm) | D (mm) | l0/D | strain rate (1/s) | T (C) | points | unloading | platen |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const MeasuredTest& t : d.tests)
    rep << "| " << t.name << " | " << num(t.l0 * 1e3) << " | " << num(t.mold_diameter * 1e3) << " | " << num(t.slenderness(), 3)
        << " | " << num(t.strain_rate, 3) << " | " << num(t.temperature - 273.15, 3) << " | " << t.points.size() << " | "
        << (t.has_unloading ? "yes" : "no") << " | " << (t.measured_at == Platen::Top ? "top" : "bottom")
        << (t.has_other_platen ? " + other" : "") << " |\n";
  rep << "\n## Consistency of the data\n\n";
  if (d.findings.empty()) rep << "Nothing in the data is stated twice; no consistency check applies.\n";
  for (const Finding& f : d.findings)
    rep << "- **" << (f.severity == "ok" ? "ok" : "INCONSISTENT") << "** " << f.test << ", " << f.check << ": " << f.message << "\n";

  if (!d.has_curves()) {
    rep << "\n## Model comparison\n\nNo test has a measured curve (only final states), so no model is fitted: "
           "the diagnosis needs stress-strain curves.\n";
    summary["cause"] = nullptr;
    summary["note"] = "no measured curves: consistency checks only";
    summary["elapsed_s"] = seconds_since(t0);
    write_text_atomically(out.path("report.md"), rep.str());
    write_json(out.path("summary.json"), summary);
    out.commit();
    return summary;
  }

  // 1. Forward model and baseline.
  const DiagnosisSettings& st = d.settings;
  fs::create_directories(out.path("model"));
  ForwardModel fm(d, out.path("model"), log);
  Evaluator ev(fm);
  const Candidate base_c = make_candidate(nullptr, d, fm);
  if (log) *log << "[diagnose] candidate 1: baseline (k1, mu, stress scale)" << std::endl;
  Fit base = fit_candidate(ev, base_c, {}, st.max_evaluations, log);

  // 2. Candidates.
  std::vector<const Mechanism*> mechs;
  nlohmann::json skipped = nlohmann::json::object();
  for (const auto& m : mechanism_registry()) {
    if (!st.candidates.empty() && std::find(st.candidates.begin(), st.candidates.end(), m->name()) == st.candidates.end())
      continue;
    const std::string why = m->not_applicable(d);
    if (!why.empty()) {
      skipped[m->name()] = why;
      if (log) *log << "[diagnose] " << m->name() << " not tried: " << why << std::endl;
      continue;
    }
    mechs.push_back(m.get());
  }
  for (const std::string& name : st.candidates) find_mechanism(name);  // unknown names fail
  std::vector<Fit> fits;
  for (std::size_t k = 0; k < mechs.size(); ++k) {
    if (log) *log << "[diagnose] candidate " << k + 2 << "/" << mechs.size() + 1 << ": " << mechs[k]->name() << std::endl;
    // Starts from the fits of mechanisms this one contains.
    std::vector<std::vector<double>> starts;
    for (const Fit& f : fits)
      if (std::vector<double> full = nested_start(*mechs[k], f, base_c.params.size()); !full.empty())
        starts.push_back(std::move(full));
    fits.push_back(fit_candidate(ev, make_candidate(mechs[k], d, fm), base.best.values, st.max_evaluations, log, starts));
  }
  // Nested mechanisms: each fit continued from the other's optimum, both ways, twice
  // (each may improve on the other's continuation), keeping whatever is better.
  for (int round = 0; round < 2; ++round)
  for (std::size_t k = 0; k < fits.size(); ++k)
    for (std::size_t o = 0; o < fits.size(); ++o) {
      if (o == k) continue;
      const Fit& f = fits[o];
      const std::vector<double> full = nested_start(*mechs[k], f, base_c.params.size());
      if (full.empty()) continue;
      if (log) *log << "[diagnose] " << mechs[k]->name() << " continued from " << f.candidate.name << "'s optimum" << std::endl;
      Fit again = fit_candidate(ev, fits[k].candidate, full, std::max(8, st.max_evaluations / 2), log, {full});
      if (again.best.sse < fits[k].best.sse) {
        again.evaluations += fits[k].evaluations;
        fits[k] = std::move(again);
      } else {
        fits[k].evaluations += again.evaluations;
      }
    }
  // The baseline searched again from the best candidate's baseline parameters, so that a
  // candidate's gain is not the baseline search stopping early.
  if (!fits.empty()) {
    const auto best = std::min_element(fits.begin(), fits.end(), [](const Fit& a, const Fit& b) { return a.best.sse < b.best.sse; });
    const std::vector<double> startv(best->best.values.begin(), best->best.values.begin() + base_c.params.size());
    if (log) *log << "[diagnose] baseline again from " << best->candidate.name << "'s k1 and mu" << std::endl;
    Fit again = fit_candidate(ev, base_c, startv, std::max(8, st.max_evaluations / 2), log);
    if (again.best.sse < base.best.sse) {
      again.evaluations += base.evaluations;
      base = std::move(again);
    } else {
      base.evaluations += again.evaluations;
    }
  }
  const ResidualStructure structure = analyse_residuals(base.best, d);

  // 3. Selection.
  std::vector<std::size_t> order(fits.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fits[a].bic < fits[b].bic; });
  const auto gain = [&](const Fit& f) { return 1.0 - f.best.heldout_rmse_rel / base.best.heldout_rmse_rel; };
  const auto significant = [&](const Fit& f) { return base.bic - f.bic >= kSignificantBic && gain(f) >= kSignificantGain; };
  const Fit* winner = nullptr;
  const Fit* runner = nullptr;
  for (std::size_t k : order)
    if (significant(fits[k])) {
      winner = &fits[k];
      break;
    }
  for (std::size_t k : order)
    if (&fits[k] != winner) {
      runner = &fits[k];
      break;
    }
  bool separable = true;
  std::string separating;
  if (winner && runner && runner->bic < base.bic && runner->bic - winner->bic < kSeparableBic) {
    separable = false;
    separating = separating_test(*winner->candidate.mechanism, *runner->candidate.mechanism);
  }
  const Fit& ext = winner ? *winner : base;

  // 4. Outputs.
  write_csvs(out, d, base.best, ext.best);
  {
    std::ofstream f(out.path("candidates.csv"));
    f << "candidate,parameters,sse,n_fit,bic,delta_bic,aic,heldout_rmse_rel,heldout_rmse_Pa,heldout_max_Pa,heldout_gain,evaluations,values\n";
    const auto row = [&](const Fit& x) {
      f << x.candidate.name << "," << x.n_params << "," << x.best.sse << "," << x.best.n_fit << "," << x.bic << ","
        << base.bic - x.bic << "," << x.aic << "," << x.best.heldout_rmse_rel << "," << x.best.heldout_rmse_pa << ","
        << x.best.heldout_max_pa << "," << gain(x) << "," << x.evaluations << ",";
      for (std::size_t i = 0; i < x.candidate.params.size(); ++i)
        f << (i ? " " : "") << x.candidate.params[i].name << "=" << x.best.values[i];
      f << " scale=" << x.best.scale << "\n";
    };
    row(base);
    for (const Fit& x : fits) row(x);
  }
  nlohmann::json cands = nlohmann::json::array();
  for (const Fit& x : fits)
    cands.push_back({{"name", x.candidate.name}, {"bic", x.bic}, {"delta_bic", base.bic - x.bic}, {"aic", x.aic},
                     {"heldout_rmse_relative", x.best.heldout_rmse_rel}, {"heldout_rmse_Pa", x.best.heldout_rmse_pa},
                     {"heldout_gain", gain(x)}, {"significant", significant(x)}, {"parameters", params_json(x)},
                     {"scale", x.best.scale}, {"evaluations", x.evaluations}});
  summary["baseline"] = {{"parameters", params_json(base)}, {"scale", base.best.scale}, {"bic", base.bic},
                         {"rms_relative_fit", std::sqrt(base.best.sse / base.best.n_fit)}, {"evaluations", base.evaluations}};
  summary["baseline_rmse"] = base.best.heldout_rmse_pa;
  summary["baseline_rmse_relative"] = base.best.heldout_rmse_rel;
  summary["baseline_max_error_Pa"] = base.best.heldout_max_pa;
  summary["cause"] = winner ? winner->candidate.name : "no significant discrepancy";
  summary["cause_description"] = winner ? winner->candidate.mechanism->cause() : "no candidate mechanism beats the baseline significantly";
  nlohmann::json cp = nlohmann::json::object();
  if (winner) {
    const nlohmann::json all = params_json(*winner);
    for (std::size_t i = base_c.params.size(); i < winner->candidate.params.size(); ++i)
      cp[winner->candidate.params[i].name] = all[winner->candidate.params[i].name];
  }
  summary["cause_parameters"] = cp;
  summary["extended_rmse"] = ext.best.heldout_rmse_pa;
  summary["extended_rmse_relative"] = ext.best.heldout_rmse_rel;
  summary["extended_max_error_Pa"] = ext.best.heldout_max_pa;
  summary["heldout_gain"] = winner ? gain(*winner) : 0.0;
  summary["heldout_gain_Pa"] = winner ? 1.0 - winner->best.heldout_rmse_pa / base.best.heldout_rmse_pa : 0.0;
  summary["runner_up"] = runner ? nlohmann::json{{"name", runner->candidate.name},
                                                 {"delta_bic_vs_baseline", base.bic - runner->bic},
                                                 {"bic_margin", winner ? runner->bic - winner->bic : NAN},
                                                 {"heldout_gain", gain(*runner)},
                                                 {"significant", significant(*runner)}}
                                : nlohmann::json();
  summary["separable"] = separable;
  summary["separating_test"] = separating;
  summary["candidates"] = cands;
  summary["not_tried"] = skipped;
  summary["residual_structure"] = {{"statement", structure.statement}, {"runs_z_worst", structure.runs_z_worst},
                                   {"collinear", structure.collinear}};
  summary["thresholds"] = {{"significant_delta_bic", kSignificantBic}, {"significant_heldout_gain", kSignificantGain},
                           {"separable_bic_margin", kSeparableBic}};
  summary["model"] = {{"deck", st.model}, {"box_m", st.box}, {"particles_per_box", st.particles_per_box},
                      {"loading_time", st.loading_time}};
  nlohmann::json np = nlohmann::json::object();
  for (std::size_t i = 0; i < d.tests.size(); ++i)
    if (!d.tests[i].points.empty()) np[d.tests[i].name] = fm.particles(static_cast<int>(i));
  summary["model"]["particles"] = np;
  summary["evaluations"] = ev.count();

  // Report.
  rep << "\n## Model\n\nDEM uniaxial compaction (deck `" << st.model << "`), reduced to a box of " << num(st.box)
      << " m side at the mold's cross-section area and each test's l0/D; particles per test:";
  for (auto it = np.begin(); it != np.end(); ++it) rep << " " << it.key() << " " << it.value();
  rep << ". Loading over " << num(st.loading_time) << " model time units. Residuals r = ln((model + c)/(measured + c)), c = "
      << pct(st.stress_floor) << " of each test's peak (relative errors above c); " << pct(st.heldout_fraction)
      << " of each curve (whole blocks of consecutive points) held out of every fit.\n";
  rep << "\n## 1. Baseline calibration\n\n" << params_text(base) << "; stress scale s = " << num(base.best.scale)
      << " (physical k1 = s k1_model = " << num(base.best.scale * base.best.values[0] * fm.units().to_si(dims::stiffness))
      << " N/m). " << base.evaluations << " model evaluations.\n\n";
  rep << "| test | points | RMSE | bias | max error | runs z | lag-1 autocorrelation |\n|---|---|---|---|---|---|---|\n";
  for (const TestResidualStats& t : structure.tests)
    rep << "| " << t.test << " | " << t.n << " | " << pct(t.rmse_rel) << " | " << pct(t.bias_rel) << " | "
        << pct(t.max_abs_rel) << " | " << num(t.runs_z, 3) << " | " << num(t.lag1, 3) << " |\n";
  rep << "\n## 2. What the baseline gets wrong\n\n" << structure.statement << "\n\n";
  rep << "| covariate | spread of mean residual | Spearman | bins (value: mean residual) |\n|---|---|---|---|\n";
  for (const CovariateEffect& c : structure.covariates) {
    rep << "| " << c.name << " | " << pct(c.spread) << " | " << num(c.spearman, 3) << " | ";
    for (std::size_t k = 0; k < c.mean.size(); ++k) rep << (k ? "; " : "") << num(c.centre[k], 3) << ": " << pct(c.mean[k]);
    rep << " |\n";
  }
  rep << "\n![residuals](residuals.png)\n\n## 3. Candidate mechanisms\n\n";
  rep << "| candidate | parameters | ΔBIC vs baseline | held-out RMSE | held-out gain | significant |\n|---|---|---|---|---|---|\n";
  rep << "| baseline | " << params_text(base) << " | 0 | " << pct(base.best.heldout_rmse_rel) << " | - | - |\n";
  for (std::size_t k : order) {
    const Fit& x = fits[k];
    rep << "| " << x.candidate.name << " | " << params_text(x) << " | " << num(base.bic - x.bic, 4) << " | "
        << pct(x.best.heldout_rmse_rel) << " | " << pct(gain(x)) << " | " << (significant(x) ? "yes" : "no") << " |\n";
  }
  for (auto it = skipped.begin(); it != skipped.end(); ++it) rep << "\nNot tried: " << it.key() << " (" << it.value().get<std::string>() << ").";
  rep << "\n\n## 4. Selection\n\n";
  if (winner) {
    rep << "**Cause: " << winner->candidate.name << "** - " << winner->candidate.mechanism->cause() << ". ";
    rep << "ΔBIC = " << num(base.bic - winner->bic, 4) << " over the baseline, held-out gain " << pct(gain(*winner)) << ". ";
    if (runner)
      rep << "Runner-up: " << runner->candidate.name << " (ΔBIC " << num(base.bic - runner->bic, 4) << ", margin "
          << num(runner->bic - winner->bic, 4) << " in BIC). ";
    rep << (separable ? "The data separate the winner from the runner-up." :
                        "**The data cannot separate " + winner->candidate.name + " from " + runner->candidate.name +
                            "** (BIC margin below " + num(kSeparableBic) + "; both improve on the baseline). To s" +
                            separating.substr(4) + ".")
        << "\n";
  } else {
    rep << "**No significant discrepancy**: no candidate lowers the BIC by " << num(kSignificantBic)
        << " and the held-out error by " << pct(kSignificantGain) << ".";
    if (runner) rep << " Best candidate: " << runner->candidate.name << " (ΔBIC " << num(base.bic - runner->bic, 4)
                    << ", held-out gain " << pct(gain(*runner)) << ").";
    rep << "\n";
  }
  rep << "\n## 5. Gain\n\n| model | held-out RMSE (Pa) | held-out RMSE (relative) | held-out max error (Pa) |\n|---|---|---|---|\n";
  rep << "| baseline | " << num(base.best.heldout_rmse_pa) << " | " << pct(base.best.heldout_rmse_rel) << " | " << num(base.best.heldout_max_pa) << " |\n";
  if (winner) {
    rep << "| " << winner->candidate.name << " | " << num(winner->best.heldout_rmse_pa) << " | " << pct(winner->best.heldout_rmse_rel)
        << " | " << num(winner->best.heldout_max_pa) << " |\n\n";
    rep << "Fitted mechanism parameters (Gauss-Newton standard errors): " << params_text(*winner, base_c.params.size()) << ".\n";
  }
  rep << "\n![curves](curves.png)\n";

  // Figures (Debian's python3 with matplotlib; the report says so when they are missing).
  const fs::path script = fs::path(FE2DEM_SCRIPTS_DIR) / "plot_diagnosis.py";
  bool figures = false;
  if (fs::exists(script) && fs::exists("/usr/bin/python3")) {
    const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + out.staging().string() + "' > '" +
                            out.path("plot.log").string() + "' 2>&1";
    figures = std::system(cmd.c_str()) == 0;
    if (figures) fs::remove(out.path("plot.log"));
  }
  if (!figures) rep << "\n(Figures not drawn: run `scripts/plot_diagnosis.py DIR`; see plot.log.)\n";
  summary["figures"] = figures;
  summary["elapsed_s"] = seconds_since(t0);
  write_text_atomically(out.path("report.md"), rep.str());
  write_json(out.path("summary.json"), summary);
  out.commit();
  if (log)
    *log << "[diagnose] cause: " << summary["cause"].get<std::string>() << "; held-out gain "
         << pct(summary["heldout_gain"].get<double>()) << "; " << ev.count() << " evaluations in "
         << num(summary["elapsed_s"].get<double>(), 3) << " s -> " << opt.out.string() << "/report.md" << std::endl;
  return summary;
}

}  // namespace fe2dem
