// SPDX-License-Identifier: MIT
#include "diagnose/fit.h"

#include <nlopt.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <ostream>
#include <sstream>

#include "base/error.h"

namespace fe2dem {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double to_u(const ParamSpec& p, double v) { return p.log_scale ? std::log(v) : v; }
double from_u(const ParamSpec& p, double u) { return p.log_scale ? std::exp(u) : u; }
double u_lo(const ParamSpec& p) { return to_u(p, p.lo); }
double u_hi(const ParamSpec& p) { return to_u(p, p.hi); }

// Whether point k of a branch with n points lies in a held-out block: ten blocks of
// consecutive points, every (1/fraction)-th block held out, the first one mid-way.
bool heldout_block(std::size_t k, std::size_t n, double fraction) {
  const int period = std::max(2, static_cast<int>(std::lround(1.0 / fraction)));
  const int block = static_cast<int>(10 * k / std::max<std::size_t>(n, 1));
  return block % period == period / 2;
}

}  // namespace

CompactionSetup Candidate::setup(const std::vector<double>& v, int test, const ForwardModel& m) const {
  CompactionSetup s = baseline_setup(v.data(), m);
  if (mechanism) mechanism->apply(v.data() + baseline_params(m).size(), test, m, s);
  return s;
}

Candidate make_candidate(const Mechanism* mech, const Dataset& d, const ForwardModel& m) {
  Candidate c;
  c.name = mech ? mech->name() : "baseline";
  c.mechanism = mech;
  c.params = baseline_params(m);
  if (mech) {
    const auto extra = mech->params(d, m);
    c.params.insert(c.params.end(), extra.begin(), extra.end());
  }
  return c;
}

double bic(double sse, int n, int k) { return n * std::log(sse / n) + k * std::log(double(n)); }
double aic(double sse, int n, int k) { return n * std::log(sse / n) + 2.0 * k; }

bool Fit::mechanism_off(std::size_t n_baseline) const {
  const std::vector<ParamSpec>& ps = candidate.params;
  if (ps.size() <= n_baseline || at_bound.size() < ps.size()) return false;
  for (std::size_t i = n_baseline; i < ps.size(); ++i) {
    const ParamSpec& p = ps[i];
    if (!std::isfinite(p.neutral) || at_bound[i] == 0) return false;
    const double n = to_u(p, p.neutral);  // distances on the search's scale
    if (at_bound[i] != (std::abs(n - u_lo(p)) <= std::abs(n - u_hi(p)) ? -1 : 1)) return false;
  }
  return true;
}

Evaluator::Evaluator(const ForwardModel& m) : m_(m) {}

Evaluation Evaluator::score(std::vector<ModelCurve> curves, std::vector<double> values) const {
  const Dataset& d = m_.dataset();
  Evaluation e;
  e.values = std::move(values);
  e.curves = std::move(curves);
  // Every point, with its unscaled model stress and its test's floor c.
  std::vector<double> raw, floor_of;
  for (std::size_t ti = 0; ti < d.tests.size(); ++ti) {
    const MeasuredTest& t = d.tests[ti];
    if (t.points.empty()) continue;
    double peak = 0;
    for (const MeasuredPoint& p : t.points) peak = std::max(peak, p.stress);
    const double floor = d.settings.stress_floor * peak;
    const std::vector<double> mod = e.curves[ti].measured(t), oth = e.curves[ti].other(t);
    // Position of each point within its branch, for the held-out blocks.
    std::size_t n_branch[2] = {0, 0};
    for (const MeasuredPoint& p : t.points) ++n_branch[p.branch];
    std::size_t k_branch[2] = {0, 0};
    for (std::size_t k = 0; k < t.points.size(); ++k) {
      const MeasuredPoint& p = t.points[k];
      const bool held = heldout_block(k_branch[p.branch]++, n_branch[p.branch], d.settings.heldout_fraction);
      const auto add = [&](bool other, double measured, double model) {
        if (!std::isfinite(measured)) return;
        Residual r;
        r.test = static_cast<int>(ti);
        r.point = static_cast<int>(k);
        r.other_platen = other;
        r.heldout = held;
        r.measured = std::max(measured, 0.0);
        e.residuals.push_back(r);
        raw.push_back(std::max(model, 0.0));  // a platen pulled by adhesion carries no load
        // On unloading, where the stress falls to zero within a fraction of a percent of
        // strain, errors are measured against the peak (c = peak): relative errors there
        // would make a recovery off by a hair dominate the whole fit.
        floor_of.push_back(p.branch == 1 ? peak : floor);
      };
      add(false, p.stress, mod[k]);
      if (t.has_other_platen) add(true, p.stress_other, oth[k]);
    }
  }
  // The stress scale: Gauss-Newton on ln s for the fitted points, from the estimate that
  // ignores the floors.
  double lns = 0;
  {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < e.residuals.size(); ++k)
      if (!e.residuals[k].heldout && raw[k] > 0 && e.residuals[k].measured > floor_of[k])
        sum += std::log(e.residuals[k].measured / raw[k]), ++n;
    lns = n > 0 ? sum / n : 0.0;  // n = 0: the model carries no load at all; any scale fits as badly
    for (int it = 0; it < 30; ++it) {
      double g = 0, h = 0;
      for (std::size_t k = 0; k < e.residuals.size(); ++k) {
        if (e.residuals[k].heldout) continue;
        const double m = std::exp(lns) * raw[k], c = floor_of[k];
        const double r = std::log((m + c) / (e.residuals[k].measured + c));
        const double w = m / (m + c);
        g += r * w;
        h += w * w;
      }
      if (h <= 0) break;
      const double step = -g / h;
      lns += step;
      if (std::abs(step) < 1e-12) break;
    }
  }
  e.scale = std::exp(lns);
  double ho2 = 0, ho2pa = 0;
  for (std::size_t k = 0; k < e.residuals.size(); ++k) {
    Residual& r = e.residuals[k];
    r.model = e.scale * raw[k];
    r.r = std::log((r.model + floor_of[k]) / (r.measured + floor_of[k]));
    if (r.heldout) {
      ++e.n_heldout;
      ho2 += r.r * r.r;
      const double dpa = r.model - r.measured;
      ho2pa += dpa * dpa;
      e.heldout_max_pa = std::max(e.heldout_max_pa, std::abs(dpa));
    } else {
      ++e.n_fit;
      e.sse += r.r * r.r;
    }
  }
  if (e.n_heldout > 0) {
    e.heldout_rmse_rel = std::sqrt(ho2 / e.n_heldout);
    e.heldout_rmse_pa = std::sqrt(ho2pa / e.n_heldout);
  }
  return e;
}

Evaluation Evaluator::evaluate(const Candidate& c, const std::vector<double>& values) {
  ++count_;
  try {
    auto key = std::make_pair(c.name, values);
    auto it = curves_.find(key);
    if (it == curves_.end())
      it = curves_.emplace(std::move(key), m_.run([&](int test) { return c.setup(values, test, m_); })).first;
    return score(it->second, values);
  } catch (const Error& err) {
    std::ostringstream os;
    for (std::size_t i = 0; i < values.size(); ++i) os << (i ? ", " : "") << c.params[i].name << " = " << values[i];
    FE2DEM_FAIL(c.name << " at " << os.str() << ": " << err.what());
  }
}

std::vector<double> nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                                std::vector<double> x0, const std::vector<double>& step,
                                const std::vector<double>& lo, const std::vector<double>& hi,
                                int max_evaluations) {
  const std::size_t n = x0.size();
  const auto clamp = [&](std::vector<double> x) {
    for (std::size_t i = 0; i < n; ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
    return x;
  };
  int evals = 0;
  const auto F = [&](const std::vector<double>& x) {
    ++evals;
    return f(x);
  };
  std::vector<std::vector<double>> s(n + 1, clamp(x0));
  std::vector<double> fs(n + 1);
  fs[0] = F(s[0]);
  for (std::size_t i = 0; i < n; ++i) {
    s[i + 1][i] += step[i];
    if (s[i + 1][i] > hi[i]) s[i + 1][i] = s[0][i] - step[i];
    s[i + 1] = clamp(s[i + 1]);
    fs[i + 1] = F(s[i + 1]);
  }
  const auto combine = [&](const std::vector<double>& a, const std::vector<double>& b, double t) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = a[i] + t * (b[i] - a[i]);
    return clamp(x);
  };
  while (evals < max_evaluations) {
    std::vector<std::size_t> order(n + 1);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fs[a] < fs[b]; });
    std::vector<std::vector<double>> s2;
    std::vector<double> f2;
    for (std::size_t k : order) s2.push_back(s[k]), f2.push_back(fs[k]);
    s = s2;
    fs = f2;
    // Converged: the simplex has shrunk to a small fraction of the initial steps.
    double size = 0;
    for (std::size_t k = 1; k <= n; ++k)
      for (std::size_t i = 0; i < n; ++i) size = std::max(size, std::abs(s[k][i] - s[0][i]) / step[i]);
    if (size < 0.02 || fs[n] - fs[0] <= 1e-9 * std::abs(fs[0])) break;
    std::vector<double> centroid(n, 0.0);
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t i = 0; i < n; ++i) centroid[i] += s[k][i] / n;
    const std::vector<double> xr = combine(centroid, s[n], -1.0);
    const double fr = F(xr);
    if (fr < fs[0]) {
      const std::vector<double> xe = combine(centroid, s[n], -2.0);
      const double fe = evals < max_evaluations ? F(xe) : fr + 1;
      if (fe < fr) s[n] = xe, fs[n] = fe;
      else s[n] = xr, fs[n] = fr;
    } else if (fr < fs[n - 1]) {
      s[n] = xr, fs[n] = fr;
    } else {
      const bool outside = fr < fs[n];
      const std::vector<double> xc = combine(centroid, outside ? xr : s[n], 0.5);
      const double fc = F(xc);
      if (fc < std::min(fr, fs[n])) {
        s[n] = xc, fs[n] = fc;
      } else {
        for (std::size_t k = 1; k <= n && evals < max_evaluations; ++k) {
          s[k] = combine(s[0], s[k], 0.5);
          fs[k] = F(s[k]);
        }
      }
    }
  }
  const auto best = std::min_element(fs.begin(), fs.end()) - fs.begin();
  return s[best];
}

std::vector<double> bobyqa(const std::function<double(const std::vector<double>&)>& f,
                           std::vector<double> x0, const std::vector<double>& step,
                           const std::vector<double>& lo, const std::vector<double>& hi,
                           int max_evaluations) {
  const std::size_t n = x0.size();
  // BOBYQA interpolates a quadratic through 2n + 1 points: one parameter is a line search.
  if (n < 2) return nelder_mead(f, x0, step, lo, hi, max_evaluations);
  for (std::size_t i = 0; i < n; ++i) x0[i] = std::clamp(x0[i], lo[i], hi[i]);
  std::vector<double> best = x0, tol(n), radius(n);
  double f_best = std::numeric_limits<double>::infinity(), worst = 0;
  std::function<double(const std::vector<double>&)> wrapped = [&](const std::vector<double>& x) {
    const double v = f(x);
    if (!std::isfinite(v)) return worst > 0 ? 2 * worst : 1e30;
    worst = std::max(worst, v);
    if (v < f_best) f_best = v, best = x;
    return v;
  };
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  for (std::size_t i = 0; i < n; ++i) {
    // The first trust region must fit inside the box on both sides of x0.
    radius[i] = std::min(step[i], 0.5 * (hi[i] - lo[i]));
    tol[i] = 0.002 * step[i];
  }
  opt.set_initial_step(radius);
  opt.set_xtol_abs(tol);
  opt.set_maxeval(std::max(max_evaluations, static_cast<int>(2 * n + 2)));
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>&, void* data) {
        return (*static_cast<std::function<double(const std::vector<double>&)>*>(data))(x);
      },
      &wrapped);
  double fx = 0;
  try {
    opt.optimize(x0, fx);
  } catch (const std::exception&) {
    // NLopt's roundoff or forced stops leave the best point already seen.
  }
  return best;
}

Fit fit_candidate(Evaluator& e, const Candidate& c, const std::vector<double>& start, int max_evaluations,
                  std::ostream* log, const std::vector<std::vector<double>>& starts, bool scan) {
  const std::size_t nb = baseline_params(e.model()).size();
  const std::size_t n = c.params.size();
  Fit fit;
  fit.candidate = c;
  fit.best.sse = std::numeric_limits<double>::infinity();
  const int first = e.count();
  const auto values_of = [&](const std::vector<double>& u) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = from_u(c.params[i], u[i]);
    return v;
  };
  const auto objective = [&](const std::vector<double>& u) {
    // A run that goes unstable at a corner of the parameter box is a rejected point, not
    // the end of the diagnosis.
    Evaluation ev;
    try {
      ev = e.evaluate(c, values_of(u));
    } catch (const Error& err) {
      if (log) *log << "[diagnose] " << c.name << " evaluation " << e.count() - first << " rejected: " << err.what() << std::endl;
      return std::numeric_limits<double>::infinity();
    }
    if (!std::isfinite(ev.sse)) {
      if (log) *log << "[diagnose] " << c.name << " evaluation " << e.count() - first << " rejected: non-finite residuals" << std::endl;
      return std::numeric_limits<double>::infinity();
    }
    if (log) {
      *log << "[diagnose] " << c.name << " evaluation " << e.count() - first << ":";
      for (std::size_t i = 0; i < n; ++i) *log << " " << c.params[i].name << " = " << std::setprecision(4) << ev.values[i];
      *log << "  scale = " << ev.scale << "  rms = " << std::sqrt(ev.sse / ev.n_fit) << std::endl;
    }
    const double sse = ev.sse;
    if (sse < fit.best.sse) fit.best = std::move(ev);
    return sse;
  };
  std::vector<double> u0(n), lo(n), hi(n), step(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ParamSpec& p = c.params[i];
    const double v = i < nb && i < start.size() ? start[i] : p.initial;
    u0[i] = std::clamp(to_u(p, v), u_lo(p), u_hi(p));
    lo[i] = u_lo(p);
    hi[i] = u_hi(p);
    step[i] = i < nb ? std::min(0.15, 0.25 * (hi[i] - lo[i])) : 0.15 * (hi[i] - lo[i]);
  }
  // Coarse scan of the mechanism's parameters with the baseline ones held, from two
  // baseline starts: the given one (the baseline's optimum, which may have compensated
  // for the missing mechanism) and the model deck's own values.
  if (n > nb) {
    const std::size_t m = n - nb;
    const int per = m == 1 ? 4 : 3;
    int total = 1;
    for (std::size_t j = 0; j < m; ++j) total *= per;
    std::vector<std::vector<double>> base_starts = {u0};
    std::vector<double> deck = u0;
    for (std::size_t i = 0; i < nb; ++i) deck[i] = to_u(c.params[i], c.params[i].initial);
    if (deck != u0) base_starts.push_back(deck);
    double best = starts.empty() || scan ? objective(u0) : std::numeric_limits<double>::infinity();
    std::vector<double> ubest = u0;
    for (const std::vector<double>& s0 : base_starts)
      for (int g = 0; scan && g < total; ++g) {
        std::vector<double> u = s0;
        int rest = g;
        for (std::size_t j = 0; j < m; ++j) {
          const int k = rest % per;
          rest /= per;
          u[nb + j] = lo[nb + j] + (hi[nb + j] - lo[nb + j]) * (k + 1.0) / (per + 1.0);
        }
        const double f = objective(u);
        if (f < best) best = f, ubest = u;
      }
    for (const std::vector<double>& v : starts) {
      std::vector<double> u(n);
      for (std::size_t i = 0; i < n; ++i) u[i] = std::clamp(to_u(c.params[i], v[i]), lo[i], hi[i]);
      const double f = objective(u);
      if (f < best) best = f, ubest = u;
    }
    u0 = ubest;
  }
  // The simplex search gets the rest of the budget, and at least 10 evaluations per
  // parameter of the mechanism beyond the scan.
  const int used = e.count() - first;
  const int budget = std::max(max_evaluations - used, 10 * static_cast<int>(n - nb) + static_cast<int>(n) + 2);
  const auto search = e.model().dataset().settings.optimizer == "bobyqa" ? bobyqa : nelder_mead;
  search(objective, u0, step, lo, hi, budget);
  // A parameter that ends at a bound has not been estimated: that side is widened (by the
  // range's width, up to the parameter's hard limit) and the search goes on from there.
  const auto near = [&](std::size_t i, double u, double b) { return std::abs(u - b) <= 0.01 * (hi[i] - lo[i]); };
  for (int round = 0; round < 2; ++round) {
    std::vector<double> ub(n);
    bool widened = false;
    for (std::size_t i = 0; i < n; ++i) {
      const ParamSpec& p = c.params[i];
      ub[i] = to_u(p, fit.best.values[i]);
      const double width = hi[i] - lo[i];
      if (near(i, ub[i], lo[i]) && std::isfinite(p.hard_lo) && p.hard_lo < from_u(p, lo[i])) {
        lo[i] = std::max(lo[i] - width, to_u(p, p.hard_lo));
        widened = true;
      } else if (near(i, ub[i], hi[i]) && std::isfinite(p.hard_hi) && p.hard_hi > from_u(p, hi[i])) {
        hi[i] = std::min(hi[i] + width, to_u(p, p.hard_hi));
        widened = true;
      }
    }
    if (!widened) break;
    if (log) *log << "[diagnose] " << c.name << ": a parameter ended at its bound; the search widens it" << std::endl;
    search(objective, ub, step, lo, hi, std::max(10, max_evaluations / 3));
  }
  // A simplex as coarse as the first one stops where the DEM objective's roughness hides
  // the slope; a second, finer one from the best point polishes it.
  {
    std::vector<double> ub(n), fine(n);
    for (std::size_t i = 0; i < n; ++i) ub[i] = to_u(c.params[i], fit.best.values[i]), fine[i] = 0.25 * step[i];
    search(objective, ub, fine, lo, hi, std::max(8, max_evaluations / 4));
  }
  fit.at_bound.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    ParamSpec& p = fit.candidate.params[i];
    p.lo = from_u(p, lo[i]);
    p.hi = from_u(p, hi[i]);
    const double u = to_u(p, fit.best.values[i]);
    fit.at_bound[i] = near(i, u, lo[i]) ? -1 : near(i, u, hi[i]) ? 1 : 0;
  }
  fit.evaluations = e.count() - first;
  FE2DEM_CHECK(std::isfinite(fit.best.sse), c.name << ": every one of " << fit.evaluations
                                                   << " model evaluations failed (see the log)");
  fit.n_params = static_cast<int>(n) + 1;
  fit.bic = bic(fit.best.sse, fit.best.n_fit, fit.n_params);
  fit.aic = aic(fit.best.sse, fit.best.n_fit, fit.n_params);

  // Gauss-Newton standard errors from the Jacobian of the fitted residuals (the scale
  // re-fitted at every perturbed point: the profile in the other parameters).
  std::vector<double> ub(n);
  for (std::size_t i = 0; i < n; ++i) ub[i] = to_u(c.params[i], fit.best.values[i]);
  std::vector<int> rows;
  for (std::size_t k = 0; k < fit.best.residuals.size(); ++k)
    if (!fit.best.residuals[k].heldout) rows.push_back(static_cast<int>(k));
  Eigen::MatrixXd J(rows.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> up = ub;
    double h = c.params[i].log_scale ? 0.05 : 0.02 * (hi[i] - lo[i]);
    if (up[i] + h > hi[i]) h = -h;
    up[i] += h;
    Evaluation ev;
    try {
      ev = e.evaluate(c, values_of(up));
    } catch (const Error&) {
      J.col(i).setConstant(kNaN);
      continue;
    }
    if (ev.residuals.size() != fit.best.residuals.size()) {
      J.col(i).setConstant(kNaN);
      continue;
    }
    for (std::size_t r = 0; r < rows.size(); ++r)
      J(r, i) = (ev.residuals[rows[r]].r - fit.best.residuals[rows[r]].r) / h;
  }
  fit.std_error.assign(n, kNaN);
  const int dof = fit.best.n_fit - fit.n_params;
  if (J.allFinite() && dof > 0) {
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
    if (lu.isInvertible()) {
      const Eigen::MatrixXd cov = lu.inverse() * (fit.best.sse / dof);
      for (std::size_t i = 0; i < n; ++i) {
        const double su = std::sqrt(std::max(0.0, cov(i, i)));
        fit.std_error[i] = c.params[i].log_scale ? fit.best.values[i] * su : su;
      }
    }
  }
  fit.evaluations = e.count() - first;
  return fit;
}

}  // namespace fe2dem
