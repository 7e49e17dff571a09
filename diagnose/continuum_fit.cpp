// SPDX-License-Identifier: MIT
// The continuum diagnosis's fits, selection and report (diagnose/continuum.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>
#include <utility>

#include <Eigen/Dense>

#include "base/clock.h"
#include "base/error.h"
#include "base/input.h"
#include "base/format.h"
#include "base/output.h"
#include "base/parallel.h"
#include "diagnose/continuum.h"
#include "diagnose/diagnose.h"
#include "diagnose/fit.h"
#include "diagnose/outputs.h"

namespace fe2dem {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRejected = 1e30;  ///< the objective of a run that failed

struct PathScore {
  std::vector<double> r;  ///< residuals; empty: the run failed
  double rmse() const {
    double s = 0;
    for (double x : r) s += x * x;
    return r.empty() ? kNaN : std::sqrt(s / r.size());
  }
};

std::vector<PathScore> score(const ContinuumCandidate& c, const std::vector<double>& v, const ContinuumDataset& d,
                             std::vector<PathResponse>* curves = nullptr) {
  const std::vector<PathResponse> runs = run_continuum(c, v, d);
  std::vector<PathScore> s(d.paths.size());
  for (std::size_t p = 0; p < d.paths.size(); ++p) s[p].r = continuum_residuals(d.paths[p], runs[p], d.stress_floor);
  if (curves) *curves = runs;
  return s;
}

/// SSE over the paths in `use` (kRejected if a run failed), and the number of residuals.
double sse_of(const std::vector<PathScore>& s, const std::vector<bool>& use, int* n = nullptr) {
  double sse = 0;
  int count = 0;
  for (std::size_t p = 0; p < s.size(); ++p) {
    if (!use[p]) continue;
    if (s[p].r.empty()) return kRejected;
    for (double x : s[p].r) sse += x * x;
    count += static_cast<int>(s[p].r.size());
  }
  if (n) *n = count;
  return sse;
}

struct CFit {
  std::vector<double> v;
  double sse = kRejected;
  int n = 0, evaluations = 0;
  std::vector<double> se;     ///< Gauss-Newton standard error per parameter, for correlated residuals (NaN: not estimable)
  std::vector<int> at_bound;  ///< -1 / +1 at the lower / upper bound, 0 inside
  bool mechanism_off = false;
  double rho = 0;             ///< lag-1 autocorrelation of its residuals along each channel
};

/// Lag-1 autocorrelation of the residuals along each channel's records (pairs within a
/// channel only), over the paths in `use`.
double lag1_autocorrelation(const std::vector<PathScore>& s, const std::vector<bool>& use, const ContinuumDataset& d) {
  double num = 0, den = 0;
  for (std::size_t p = 0; p < s.size(); ++p) {
    if (!use[p] || s[p].r.empty()) continue;
    const std::size_t m = d.paths[p].strain.size();
    for (std::size_t j = 0; j < s[p].r.size(); ++j) {
      den += s[p].r[j] * s[p].r[j];
      if ((j + 1) % m != 0 && j + 1 < s[p].r.size()) num += s[p].r[j] * s[p].r[j + 1];
    }
  }
  return den > 0 ? num / den : 0;
}

/// Bounded Nelder-Mead on the search coordinates from `start`, over the paths in `use`;
/// a scan of the mechanism's own parameters first (five values each, the rest at start).
CFit fit(const ContinuumCandidate& c, const ContinuumDataset& d, const std::vector<double>& start,
         const std::vector<bool>& use, int budget, bool scan) {
  const std::size_t k = c.params.size();
  std::vector<double> lo(k), hi(k), u0(k), step(k);
  for (std::size_t i = 0; i < k; ++i) {
    const ContinuumParam& s = c.params[i];
    lo[i] = s.u(s.lo);
    hi[i] = s.u(s.hi);
    u0[i] = std::clamp(s.u(start[i]), lo[i], hi[i]);
    step[i] = s.log_scale ? std::min(0.3, (hi[i] - lo[i]) / 4) : (hi[i] - lo[i]) / 10;
  }
  // The calibration as a weak prior on the baseline's constants (a decade, or half the
  // range of a linear one): negligible where the fitted paths inform a constant, it keeps
  // one they do not inform (a path left out) at its calibrated value instead of letting
  // the search drift along a flat valley.
  std::vector<double> prior_sd(k, 0);
  for (std::size_t i = 0; i < c.n_baseline; ++i)
    prior_sd[i] = c.params[i].log_scale ? std::log(10.0) : (hi[i] - lo[i]) / 2;
  CFit f;
  const auto objective = [&](const std::vector<double>& u) {
    std::vector<double> v(k);
    double prior = 0;
    for (std::size_t i = 0; i < k; ++i) {
      v[i] = c.params[i].value(u[i]);
      if (prior_sd[i] > 0) prior += std::pow((u[i] - c.params[i].u(c.params[i].initial)) / prior_sd[i], 2);
    }
    ++f.evaluations;
    return sse_of(score(c, v, d), use) + prior;
  };
  if (scan) {
    double best = objective(u0);
    for (std::size_t i = c.n_baseline; i < k; ++i) {
      const std::vector<double> base = u0;
      for (int j = 0; j < 5; ++j) {
        std::vector<double> u = base;
        u[i] = lo[i] + (hi[i] - lo[i]) * (j + 0.5) / 5;
        const double s = objective(u);
        if (s < best) best = s, u0 = u;
      }
    }
  }
  std::vector<double> u = nelder_mead(objective, u0, step, lo, hi, std::max(10, budget * 3 / 5 - f.evaluations));
  for (double& s : step) s /= 3;
  u = nelder_mead(objective, u, step, lo, hi, std::max(10, budget - f.evaluations));
  f.v.resize(k);
  for (std::size_t i = 0; i < k; ++i) f.v[i] = c.params[i].value(u[i]);
  const std::vector<PathScore> s = score(c, f.v, d);
  f.sse = sse_of(s, use, &f.n);

  // Gauss-Newton standard errors from central differences of the residuals.
  f.se.assign(k, kNaN);
  f.at_bound.assign(k, 0);
  for (std::size_t i = 0; i < k; ++i) {
    const double tol = 0.01 * (hi[i] - lo[i]);
    f.at_bound[i] = u[i] <= lo[i] + tol ? -1 : (u[i] >= hi[i] - tol ? 1 : 0);
  }
  if (f.sse < kRejected && f.n > static_cast<int>(k)) {
    std::vector<double> r0;
    for (std::size_t p = 0; p < s.size(); ++p)
      if (use[p]) r0.insert(r0.end(), s[p].r.begin(), s[p].r.end());
    Eigen::MatrixXd J(r0.size(), k);
    bool ok = true;
    for (std::size_t i = 0; i < k && ok; ++i) {
      const double h = 1e-4 * std::max(1.0, std::abs(u[i]));
      std::vector<double> rp, rm;
      for (int sgn : {1, -1}) {
        std::vector<double> v = f.v;
        v[i] = c.params[i].value(u[i] + sgn * h);
        const std::vector<PathScore> si = score(c, v, d);
        std::vector<double>& rr = sgn > 0 ? rp : rm;
        for (std::size_t p = 0; p < si.size(); ++p)
          if (use[p]) rr.insert(rr.end(), si[p].r.begin(), si[p].r.end());
      }
      if (rp.size() != r0.size() || rm.size() != r0.size()) ok = false;
      for (std::size_t j = 0; ok && j < r0.size(); ++j) J(j, i) = (rp[j] - rm[j]) / (2 * h);
    }
    if (ok) {
      const Eigen::MatrixXd JtJ = J.transpose() * J;
      Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
      if (lu.isInvertible()) {
        const Eigen::MatrixXd cov = lu.inverse() * (f.sse / (f.n - static_cast<int>(k)));
        for (std::size_t i = 0; i < k; ++i) {
          const double su = std::sqrt(std::max(cov(i, i), 0.0));
          f.se[i] = c.params[i].log_scale ? f.v[i] * su : su;
        }
      }
    }
  }
  // Residuals correlated along a curve carry less information than their number: the
  // Gauss-Newton variance grows by (1 + rho)/(1 - rho) for an AR(1) series (the n_eff of
  // the selection below).
  f.rho = lag1_autocorrelation(s, use, d);
  const double rho = std::clamp(f.rho, 0.0, 0.95);
  for (double& e : f.se) e *= std::sqrt((1 + rho) / (1 - rho));
  // Off: every mechanism parameter within 1 % of its range of the value where it vanishes.
  f.mechanism_off = c.params.size() > c.n_baseline;
  for (std::size_t i = c.n_baseline; i < k; ++i) {
    const ContinuumParam& p = c.params[i];
    f.mechanism_off = f.mechanism_off && std::isfinite(p.neutral) &&
                      std::abs(u[i] - p.u(p.neutral)) <= 0.01 * (hi[i] - lo[i]);
  }
  return f;
}

using report::num;
using report::pct;

}  // namespace

nlohmann::json diagnose_continuum(const ContinuumDataset& d, const std::filesystem::path& out, std::ostream* log) {
  const std::size_t np = d.paths.size();
  std::vector<ContinuumCandidate> all = continuum_candidates(d), cands;
  nlohmann::json not_tried = nlohmann::json::array();
  for (const ContinuumCandidate& c : all) {
    const bool chosen = c.name == "baseline" || d.candidates.empty() ||
                        std::find(d.candidates.begin(), d.candidates.end(), c.name) != d.candidates.end();
    if (!chosen) continue;
    if (!c.not_applicable.empty()) {
      not_tried.push_back({{"name", c.name}, {"why", c.not_applicable}});
      continue;
    }
    cands.push_back(c);
  }
  const std::vector<bool> every(np, true);
  const int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // The material as calibrated, then every candidate fitted to all paths (the baseline
  // first: the extensions start from its optimum).
  std::vector<double> calibrated;
  for (const ContinuumParam& p : cands[0].params) calibrated.push_back(p.initial);
  std::vector<PathResponse> cal_curves;
  const std::vector<PathScore> s_cal = score(cands[0], calibrated, d, &cal_curves);
  std::vector<CFit> fits(cands.size());
  fits[0] = fit(cands[0], d, calibrated, every, d.max_evaluations, false);
  if (log) *log << "[diagnose] baseline: SSE " << num(fits[0].sse) << " over " << fits[0].n << " residuals\n";
  const auto start_of = [&](const ContinuumCandidate& c) {
    std::vector<double> v;
    for (const ContinuumParam& p : c.params) {
      double x = p.initial;
      for (std::size_t i = 0; i < cands[0].params.size(); ++i)
        if (cands[0].params[i].name == p.name) x = fits[0].v[i];
      v.push_back(x);
    }
    return v;
  };
  parallel_for(cands.size() - 1, threads, [&](std::size_t i) {
    fits[i + 1] = fit(cands[i + 1], d, start_of(cands[i + 1]), every, d.max_evaluations, true);
  });
  // Held out: each path predicted by the fit on the others.
  std::vector<std::vector<double>> heldout(cands.size(), std::vector<double>(np, kNaN));
  if (np >= 2)
    parallel_for(cands.size() * np, threads, [&](std::size_t t) {
      const std::size_t c = t / np, p = t % np;
      std::vector<bool> use(np, true);
      use[p] = false;
      const CFit f = fit(cands[c], d, fits[c].v, use, d.max_evaluations, false);
      heldout[c][p] = score(cands[c], f.v, d)[p].rmse();
    });
  const auto combined = [&](const std::vector<double>& h) {
    double s = 0;
    for (double x : h) s += x * x;
    return std::sqrt(s / h.size());
  };
  // Selection, as `diagnose`'s, with the BIC on the effective number of residuals: what a
  // candidate leaves unexplained is smooth along a curve where the model misses in form (a
  // protocol that is not the test's, a law of another shape), and such residuals are not
  // independent. With rho the lag-1 autocorrelation of the candidate's own residuals, an
  // AR(1) series of n residuals carries n_eff = n (1 - rho)/(1 + rho) independent ones;
  // each candidate is scored against the baseline on its n_eff (its ΔBIC is n_eff
  // ln(SSE_0/SSE) - (k - k_0) ln n_eff), so that a mechanism that whitens the residuals
  // keeps its evidence and one that only bends a misfit of another form does not.
  nlohmann::json table = nlohmann::json::array();
  const double h0 = combined(heldout[0]);
  int winner = -1;
  std::vector<double> dbic(cands.size(), 0), gains(cands.size(), 0), n_eff(cands.size());
  std::vector<bool> significant(cands.size(), false);
  for (std::size_t c = 0; c < cands.size(); ++c) {
    const double rho = std::clamp(fits[c].rho, 0.0, 0.95);
    n_eff[c] = std::max(fits[c].n * (1 - rho) / (1 + rho), static_cast<double>(cands[c].params.size() + 1));
    const double k_extra = static_cast<double>(cands[c].params.size()) - static_cast<double>(cands[0].params.size());
    dbic[c] = c == 0 ? 0.0 : n_eff[c] * std::log(fits[0].sse / fits[c].sse) - k_extra * std::log(n_eff[c]);
    gains[c] = np >= 2 ? 1 - combined(heldout[c]) / h0 : kNaN;
    significant[c] = c > 0 && dbic[c] >= kSignificantBic && gains[c] >= kSignificantGain && !fits[c].mechanism_off;
    if (significant[c] && (winner < 0 || dbic[c] > dbic[winner])) winner = static_cast<int>(c);
  }
  int runner = -1;
  for (std::size_t c = 1; c < cands.size(); ++c)
    if (static_cast<int>(c) != winner && (runner < 0 || dbic[c] > dbic[runner])) runner = static_cast<int>(c);

  // Outputs.
  std::vector<std::vector<PathResponse>> curves(cands.size());
  std::vector<PathScore> sb;  // the refitted baseline's residuals
  for (std::size_t c = 0; c < cands.size(); ++c) {
    std::vector<PathScore> sc = score(cands[c], fits[c].v, d, &curves[c]);
    if (c == 0) sb = std::move(sc);
  }
  const std::size_t shown = winner >= 0 ? winner : 0;
  {
    std::ofstream csv(out / "curves.csv");
    csv << "path,kind,channel,strain,branch,measured_Pa,calibrated_Pa,baseline_Pa,extended_Pa\n";
    for (std::size_t p = 0; p < np; ++p) {
      const ContinuumPath& path = d.paths[p];
      for (std::size_t ch = 0; ch < path.channels.size(); ++ch)
        for (std::size_t k = 0; k < path.strain.size(); ++k) {
          const auto val = [&](const std::vector<PathResponse>& r) {
            return r[p].ok ? format_number(r[p].channels[path.channel_index[ch]][k], 8) : std::string("nan");
          };
          csv << path.name << "," << path_kind_name(path.kind) << "," << path.channels[ch] << ","
              << format_number(path.strain[k], 8) << "," << (path.unloading[k] ? "unloading" : "loading") << ","
              << format_number(path.measured[ch][k], 8) << "," << val(cal_curves) << "," << val(curves[0]) << ","
              << val(curves[shown]) << "\n";
        }
    }
  }
  std::ostringstream rep;
  rep << "# What Cam Clay gets wrong: " << d.name << "\n\n";
  if (!d.source.empty()) rep << d.source << "\n\n";
  rep << "Material `" << d.material_file << "`, driven along each path at one material point. Residuals "
      << "r = ln((model + c)/(measured + c)) for a stress, c = " << d.stress_floor << " of the channel's peak, "
      << "(model - measured)/peak for a strain; "
      << d.points_per_branch << " loading points per path (half as many unloading).\n\n";
  for (const ContinuumPath& path : d.paths)
    if (path.dropped_in_tension > 0)
      rep << "Path " << path.name << ": its unloading ends where the stress its platens carry first turns tensile; "
          << path.dropped_in_tension << " records after that (over its " << path.files.size()
          << " file(s)) are left out: the test's platens went on pulling on the sample (adhesive walls), the "
             "model's leave it there.\n\n";
  rep << "## What the baseline gets wrong\n\nThe bias (model over measured as the geometric mean over the branch's "
         "records for a stress; the mean of (model - measured) over the channel's peak for a strain), the RMS of r, "
         "and the replicates' scatter (RMS over the records of one replicate's standard deviation of r's measure: "
         "ln(v + c), or v over the peak); a misfit is beyond the scatter where its RMS exceeds it (a model without error would miss "
         "the replicates' mean by the scatter over the square root of their number).\n\n"
         "| path | channel | branch | calibrated: bias | RMS of r | refitted baseline: bias | "
         "RMS of r | replicates' scatter | beyond it |\n|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json structure = nlohmann::json::array(), beyond = nlohmann::json::array();
  bool scatter_known = true;
  for (std::size_t p = 0; p < np; ++p) {
    const ContinuumPath& path = d.paths[p];
    for (std::size_t ch = 0; ch < path.channels.size(); ++ch)
      for (int unl = 0; unl < 2; ++unl) {
        double m_cal = 0, q_cal = 0, m_b = 0, q_b = 0, sc = 0;
        int n = 0;
        for (std::size_t k = 0; k < path.strain.size(); ++k) {
          if (path.unloading[k] != static_cast<bool>(unl) || s_cal[p].r.empty() || sb[p].r.empty()) continue;
          const std::size_t j = ch * path.strain.size() + k;
          m_cal += s_cal[p].r[j], q_cal += s_cal[p].r[j] * s_cal[p].r[j];
          m_b += sb[p].r[j], q_b += sb[p].r[j] * sb[p].r[j];
          sc += path.scatter[ch][k] * path.scatter[ch][k];
          ++n;
        }
        if (n == 0) continue;
        const double scatter = std::sqrt(sc / n), rms_b = std::sqrt(q_b / n);
        // The bias: model over measured (a stress: the geometric mean), or the mean of
        // (model - measured) over the channel's peak (a strain).
        const bool strain = is_strain_channel(path.channels[ch]);
        const double bias_cal = strain ? m_cal / n : std::exp(m_cal / n), bias_b = strain ? m_b / n : std::exp(m_b / n);
        const auto bias_text = [&](double b) { return strain ? (b >= 0 ? "+" : "") + num(b, 2) + " of the peak" : num(b, 3); };
        const bool out_of = std::isfinite(scatter) && rms_b > scatter;
        scatter_known = scatter_known && std::isfinite(scatter);
        const nlohmann::json row = {{"path", path.name}, {"channel", path.channels[ch]},
                                    {"branch", unl ? "unloading" : "loading"},
                                    {"calibrated_bias", bias_cal}, {"calibrated_rms", std::sqrt(q_cal / n)},
                                    {"baseline_bias", bias_b}, {"baseline_rms", rms_b},
                                    {"replicate_scatter", std::isfinite(scatter) ? nlohmann::json(scatter) : nlohmann::json(nullptr)},
                                    {"beyond_scatter", out_of}};
        structure.push_back(row);
        if (out_of) beyond.push_back(path.name + " " + path.channels[ch] + " " + (unl ? "unloading" : "loading"));
        rep << "| " << path.name << " | " << path.channels[ch] << " | " << (unl ? "unloading" : "loading") << " | "
            << bias_text(bias_cal) << " | " << num(std::sqrt(q_cal / n), 3) << " | " << bias_text(bias_b) << " | "
            << num(rms_b, 3) << " | " << num(scatter, 3) << " | "
            << (std::isfinite(scatter) ? (out_of ? "yes" : "no") : "-") << " |\n";
      }
  }
  rep << "\n## Candidates\n\nΔBIC on the candidate's effective number of residuals n_eff = n (1 - rho)/(1 + rho), "
         "rho the lag-1 autocorrelation of its residuals along each channel.\n\n"
         "| candidate | parameters (± Gauss-Newton SE) | rho (n_eff of n) | ΔBIC vs baseline | held-out RMS per path ("
      << [&] {
           std::string s;
           for (const auto& p : d.paths) s += (s.empty() ? "" : ", ") + p.name;
           return s;
         }()
      << ") | held-out gain | significant |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < cands.size(); ++c) {
    nlohmann::json params = nlohmann::json::object();
    std::ostringstream ptxt;
    for (std::size_t i = 0; i < cands[c].params.size(); ++i) {
      const ContinuumParam& s = cands[c].params[i];
      params[s.name] = {{"value", fits[c].v[i]}, {"std_error", std::isfinite(fits[c].se[i]) ? nlohmann::json(fits[c].se[i]) : nlohmann::json(nullptr)},
                        {"unit", s.unit}, {"at_bound", fits[c].at_bound[i]}, {"baseline", i < cands[c].n_baseline}};
      ptxt << (i ? ", " : "") << s.name << " " << num(fits[c].v[i]) << " ± " << num(fits[c].se[i], 2)
           << (fits[c].at_bound[i] ? " (at its bound)" : "");
    }
    std::string ho;
    for (double h : heldout[c]) ho += (ho.empty() ? "" : ", ") + num(h, 3);
    const std::string sig = c == 0 ? "-" : significant[c] ? "yes" : fits[c].mechanism_off ? "no (its mechanism is off)" : "no";
    rep << "| " << cands[c].name << " | " << ptxt.str() << " | " << num(fits[c].rho, 2) << " (" << num(n_eff[c], 3) << " of "
        << fits[c].n << ") | " << (c ? num(dbic[c], 3) : "-") << " | " << ho
        << " | " << (c ? pct(gains[c]) : "-") << " | " << sig << " |\n";
    nlohmann::json ho_json = nlohmann::json::object();
    for (std::size_t p = 0; p < np; ++p)
      ho_json[d.paths[p].name] = std::isfinite(heldout[c][p]) ? nlohmann::json(heldout[c][p]) : nlohmann::json(nullptr);
    table.push_back({{"name", cands[c].name}, {"cause", cands[c].cause}, {"parameters", params}, {"sse", fits[c].sse},
                     {"residuals", fits[c].n}, {"lag1_autocorrelation", fits[c].rho}, {"effective_residuals", n_eff[c]}, {"delta_bic_vs_baseline", dbic[c]},
                     {"heldout_rms_per_path", ho_json}, {"heldout_gain", std::isfinite(gains[c]) ? nlohmann::json(gains[c]) : nlohmann::json(nullptr)},
                     {"significant", significant[c]}, {"mechanism_off", fits[c].mechanism_off},
                     {"evaluations", fits[c].evaluations}});
  }
  for (const auto& t : not_tried) rep << "\nNot tried: " << t["name"].get<std::string>() << " — " << t["why"].get<std::string>() << ".\n";
  rep << "\n## Selection\n\n";
  if (np < 2) rep << "One path: none can be left out, so no candidate can show a held-out gain.\n\n";
  nlohmann::json summary = {{"dataset", d.file}, {"name", d.name}, {"material", d.material_file},
                            {"model", "cam_clay"}, {"candidates", table}, {"not_tried", not_tried},
                            {"residual_structure", structure},
                            {"thresholds", {{"delta_bic", kSignificantBic}, {"heldout_gain", kSignificantGain}}}};
  if (winner >= 0) {
    const ContinuumCandidate& w = cands[winner];
    summary["cause"] = w.name;
    summary["cause_description"] = w.cause;
    summary["heldout_gain"] = gains[winner];
    rep << "**Cause: " << w.name << "** — " << w.cause << ". ΔBIC " << num(dbic[winner], 3)
        << " against the refitted baseline; each path predicted from the others: held-out RMS "
        << num(combined(heldout[winner]), 3) << " against " << num(h0, 3) << " (gain " << pct(gains[winner]) << ").\n";
  } else if (scatter_known && !beyond.empty()) {
    // The baseline misses by more than the measurement's own scatter, and no extension
    // tried accounts for it: say so rather than "no discrepancy".
    summary["cause"] = "not among the candidates";
    summary["heldout_gain"] = 0.0;
    rep << "**Not among the candidates**: the refitted baseline misses beyond the replicates' scatter on "
        << beyond.size() << " branch(es) (" << [&] {
             std::string t;
             for (const auto& b : beyond) t += (t.empty() ? "" : ", ") + b.get<std::string>();
             return t;
           }()
        << "), and no candidate lowers the BIC by " << kSignificantBic << " with a held-out gain of "
        << pct(kSignificantGain) << " and its mechanism on.\n";
  } else {
    summary["cause"] = "no significant discrepancy";
    summary["heldout_gain"] = 0.0;
    rep << "**No significant discrepancy**: no candidate lowers the BIC by " << kSignificantBic
        << " with a held-out gain of " << pct(kSignificantGain) << " and its mechanism on"
        << (scatter_known ? ", and the baseline is within the replicates' scatter" : " (the data have no replicates "
                                                                                    "to say whether the baseline's misfit is beyond their scatter)")
        << ".\n";
  }
  summary["discrepancy_beyond_scatter"] = beyond;
  // Where the two criteria disagree (one passes, the other does not), say so with both.
  for (std::size_t c = 1; c < cands.size(); ++c) {
    const bool by_bic = dbic[c] >= kSignificantBic, by_gain = gains[c] >= kSignificantGain;
    if (by_bic != by_gain && !fits[c].mechanism_off)
      rep << "\n" << cands[c].name << ": the criteria disagree: ΔBIC " << num(dbic[c], 3)
          << (by_bic ? " (passes)" : " (fails)") << ", held-out gain " << pct(gains[c]) << (by_gain ? " (passes)" : " (fails)")
          << (by_gain ? ": it predicts the paths left out better, but fits all of them worse than the baseline."
                      : ": it fits all the paths better, but does not predict those left out.")
          << "\n";
  }
  if (runner >= 0)
    summary["runner_up"] = {{"name", cands[runner].name}, {"delta_bic_vs_baseline", dbic[runner]},
                            {"heldout_gain", std::isfinite(gains[runner]) ? nlohmann::json(gains[runner]) : nlohmann::json(nullptr)},
                            {"significant", static_cast<bool>(significant[runner])},
                            {"bic_margin", winner >= 0 ? dbic[winner] - dbic[runner] : 0.0}};
  if (runner >= 0 && winner >= 0) {
    const double margin = dbic[winner] - dbic[runner];
    summary["separable"] = margin >= kSeparableBic;
    rep << "Runner-up " << cands[runner].name << ", " << num(margin, 3) << " behind in BIC"
        << (margin >= kSeparableBic ? "." : ": the data do not separate the two.") << "\n";
  }
  summary["baseline_heldout_rms"] = h0;
  summary["calibrated_rms_per_path"] = nlohmann::json::object();
  for (std::size_t p = 0; p < np; ++p)
    summary["calibrated_rms_per_path"][d.paths[p].name] = s_cal[p].r.empty() ? nlohmann::json(nullptr) : nlohmann::json(s_cal[p].rmse());
  rep << "\n![curves](curves.png)\n";
  write_text_atomically(out / "report.md", rep.str());
  write_json(out / "summary.json", summary);
  if (log) *log << "[diagnose] cause: " << summary["cause"].get<std::string>() << "\n";
  return summary;
}

bool is_continuum_dataset(const std::string& dataset_file) {
  return InputMap::load(dataset_file).has("paths");
}

nlohmann::json run_continuum_diagnosis(const std::string& dataset_file, const DiagnoseOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const ContinuumDataset d = read_continuum_dataset(dataset_file, opt.overrides);
  OutputDir out(opt.out);
  if (opt.log)
    *opt.log << "[diagnose] " << d.name << ": " << d.paths.size() << " paths, continuum model " << d.material_file
             << " -> " << opt.out.string() << std::endl;
  nlohmann::json s = diagnose_continuum(d, out.staging(), opt.log);
  s["figures"] = report::draw_figures(out, "plot_continuum_diagnosis.py");
  s["elapsed_s"] = seconds_since(t0);
  write_json(out.path("summary.json"), s);
  out.commit();
  return s;
}

}  // namespace fe2dem
