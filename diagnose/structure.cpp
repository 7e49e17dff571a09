// SPDX-License-Identifier: MIT
#include "diagnose/structure.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "diagnose/mechanisms.h"
#include "base/format.h"

namespace fe2dem {

namespace {

double frac(double r) { return std::exp(r) - 1.0; }

std::vector<double> ranks(const std::vector<double>& x) {
  std::vector<std::size_t> idx(x.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && x[idx[j + 1]] == x[idx[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * (i + j);
    i = j + 1;
  }
  return r;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = a.size();
  if (n < 2) return 0;
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) { return pearson(ranks(a), ranks(b)); }

std::string pct(double f) {
  std::ostringstream os;
  os.precision(2);
  os << std::fixed << 100 * f << " %";
  return os.str();
}

std::string num(double x) { return format_number(x, 3); }

const char* label(const std::string& c) {
  if (c == covariate::strain) return "strain";
  if (c == covariate::stress) return "stress level";
  if (c == covariate::rate) return "strain rate";
  if (c == covariate::slenderness) return "sample height / diameter";
  if (c == covariate::temperature) return "temperature";
  if (c == covariate::branch) return "loading vs unloading";
  if (c == covariate::platen) return "measured vs opposite platen";
  return "?";
}

}  // namespace

double covariate_value(const std::string& name, const Residual& r, const Dataset& d) {
  const MeasuredTest& t = d.tests[r.test];
  const MeasuredPoint& p = t.points[r.point];
  if (name == covariate::strain) return p.strain;
  if (name == covariate::stress) return r.measured;
  if (name == covariate::rate) return t.strain_rate;
  if (name == covariate::slenderness) return t.slenderness();
  if (name == covariate::temperature) return t.temperature - 273.15;
  if (name == covariate::branch) return p.branch;
  if (name == covariate::platen) {
    // 1 for the bottom platen, 0 for the top.
    const bool top = (t.measured_at == Platen::Top) != r.other_platen;
    return top ? 0.0 : 1.0;
  }
  return 0;
}

ResidualStructure analyse_residuals(const Evaluation& e, const Dataset& d) {
  ResidualStructure s;
  // Per test, along the curve (measured platen).
  for (std::size_t ti = 0; ti < d.tests.size(); ++ti) {
    std::vector<double> r;
    for (const Residual& x : e.residuals)
      if (x.test == int(ti) && !x.other_platen) r.push_back(x.r);
    if (r.empty()) continue;
    TestResidualStats t;
    t.test = d.tests[ti].name;
    t.n = static_cast<int>(r.size());
    double s2 = 0, sum = 0;
    int np = 0, runs = 1;
    for (std::size_t k = 0; k < r.size(); ++k) {
      s2 += r[k] * r[k];
      sum += r[k];
      t.max_abs_rel = std::max(t.max_abs_rel, std::abs(frac(r[k])));
      if (r[k] > 0) ++np;
      if (k > 0 && (r[k] > 0) != (r[k - 1] > 0)) ++runs;
    }
    t.rmse_rel = std::sqrt(s2 / r.size());
    t.bias_rel = frac(sum / r.size());
    const double n = r.size(), nm = n - np;
    if (np > 0 && nm > 0) {
      const double mu = 2 * np * nm / n + 1;
      const double var = (mu - 1) * (mu - 2) / (n - 1);
      t.runs_z = var > 0 ? (runs - mu) / std::sqrt(var) : 0;
    } else {
      t.runs_z = -std::sqrt(n);  // one sign throughout: a single run
    }
    const double mean = sum / n;
    double c0 = 0, c1 = 0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      c0 += (r[k] - mean) * (r[k] - mean);
      if (k > 0) c1 += (r[k] - mean) * (r[k - 1] - mean);
    }
    t.lag1 = c0 > 0 ? c1 / c0 : 0;
    s.runs_z_worst = std::min(s.runs_z_worst, t.runs_z);
    s.tests.push_back(t);
  }
  // Along covariates.
  std::set<int> tests_with_points;
  for (const Residual& x : e.residuals) tests_with_points.insert(x.test);
  const auto per_test_values = [&](const std::string& c) {
    std::map<int, double> v;
    for (const Residual& x : e.residuals) v[x.test] = covariate_value(c, x, d);
    return v;
  };
  for (const std::string c : {covariate::strain, covariate::stress, covariate::branch, covariate::platen,
                              covariate::rate, covariate::slenderness, covariate::temperature}) {
    CovariateEffect ce;
    ce.name = c;
    ce.between_tests = c == covariate::rate || c == covariate::slenderness || c == covariate::temperature;
    std::vector<double> xs, rs;
    for (const Residual& x : e.residuals) {
      if (c == covariate::stress && !(x.measured > 0)) continue;  // no level to speak of at zero stress
      xs.push_back(c == covariate::stress ? std::log(x.measured) : covariate_value(c, x, d));
      rs.push_back(x.r);
    }
    if (ce.between_tests || c == covariate::branch || c == covariate::platen) {
      // Groups by distinct value.
      std::map<double, std::pair<double, int>> g;
      for (std::size_t k = 0; k < xs.size(); ++k) {
        auto& [sum, n] = g[xs[k]];
        sum += rs[k];
        ++n;
      }
      if (g.size() < 2) continue;
      for (const auto& [x, sn] : g) {
        ce.centre.push_back(x);
        ce.lo.push_back(x);
        ce.hi.push_back(x);
        ce.mean.push_back(frac(sn.first / sn.second));
      }
      ce.spearman = spearman(ce.centre, ce.mean);
    } else {
      // Five bins of equal counts.
      std::vector<std::size_t> idx(xs.size());
      std::iota(idx.begin(), idx.end(), 0);
      std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return xs[a] < xs[b]; });
      const int bins = 5;
      if (idx.size() < 2 * bins) continue;
      for (int b = 0; b < bins; ++b) {
        const std::size_t i0 = idx.size() * b / bins, i1 = idx.size() * (b + 1) / bins;
        double sx = 0, sr = 0;
        for (std::size_t k = i0; k < i1; ++k) sx += xs[idx[k]], sr += rs[idx[k]];
        const auto back = [&](double v) { return c == covariate::stress ? std::exp(v) : v; };
        ce.centre.push_back(back(sx / (i1 - i0)));
        ce.lo.push_back(back(xs[idx[i0]]));
        ce.hi.push_back(back(xs[idx[i1 - 1]]));
        ce.mean.push_back(frac(sr / (i1 - i0)));
      }
      ce.spearman = spearman(xs, rs);
    }
    const auto [mn, mx] = std::minmax_element(ce.mean.begin(), ce.mean.end());
    ce.spread = *mx - *mn;
    s.covariates.push_back(ce);
  }
  std::sort(s.covariates.begin(), s.covariates.end(),
            [](const CovariateEffect& a, const CovariateEffect& b) { return a.spread > b.spread; });
  // Between-test covariates that this dataset varies together.
  const std::vector<std::string> between = {covariate::rate, covariate::slenderness, covariate::temperature};
  for (std::size_t a = 0; a < between.size(); ++a)
    for (std::size_t b = a + 1; b < between.size(); ++b) {
      const auto va = per_test_values(between[a]), vb = per_test_values(between[b]);
      std::vector<double> xa, xb;
      // Logarithms of rate and slenderness, 1/T for temperature (the Arrhenius variable).
      const auto x = [](const std::string& c, double v) {
        return c == covariate::temperature ? 1.0 / (v + 273.15) : std::log(v);
      };
      for (const auto& [t, v] : va) xa.push_back(x(between[a], v)), xb.push_back(x(between[b], vb.at(t)));
      std::set<double> da(xa.begin(), xa.end()), db(xb.begin(), xb.end());
      if (da.size() < 2 || db.size() < 2) continue;
      const double rho = pearson(xa, xb);
      if (std::abs(rho) > 0.9)
        s.collinear.push_back(std::string(label(between[a])) + " and " + label(between[b]) +
                              " vary together across the tests (correlation " + num(rho) + " of ln rate, ln l0/D, 1/T)");
    }
  // Words.
  std::ostringstream w;
  double rms = 0;
  int n = 0;
  for (const Residual& x : e.residuals) rms += x.r * x.r, ++n;
  rms = std::sqrt(rms / std::max(n, 1));
  w << "Relative RMS error " << pct(rms) << " over " << n << " points";
  if (!s.tests.empty()) w << "; worst runs-test z = " << num(s.runs_z_worst) << (s.runs_z_worst < -3 ? " (residuals come in long runs: structure, not noise)" : " (residual signs alternate like noise)");
  w << ".";
  if (!s.covariates.empty()) {
    const CovariateEffect& top = s.covariates.front();
    const auto worst = std::max_element(top.mean.begin(), top.mean.end(),
                                        [](double a, double b) { return std::abs(a) < std::abs(b); }) - top.mean.begin();
    const double m = top.mean[worst];
    w << " Residuals track " << label(top.name) << " most (spread " << pct(top.spread) << ", Spearman " << num(top.spearman) << "): ";
    if (top.name == covariate::platen) {
      w << "on the " << (top.centre[worst] > 0.5 ? "bottom" : "top") << " platen";
    } else if (top.name == covariate::branch) {
      w << "on " << (top.centre[worst] > 0.5 ? "unloading" : "loading");
    } else if (top.between_tests) {
      w << "at " << label(top.name) << " = " << num(top.centre[worst]);
    } else {
      const std::string unit = top.name == covariate::stress ? " Pa" : "";
      if (worst == 0)
        w << "for " << label(top.name) << " below " << num(top.hi[worst]) << unit;
      else
        w << "for " << label(top.name) << " from " << num(top.lo[worst]) << " to " << num(top.hi[worst]) << unit;
    }
    w << " the model " << (m > 0 ? "over" : "under") << "-predicts stress by " << pct(std::abs(m)) << " on average.";
    // The stress-level statement.
    for (const CovariateEffect& c : s.covariates)
      if (c.name == covariate::stress && c.mean.size() >= 2) {
        const double last = c.mean.back();
        w << " Above ~" << num(c.lo.back()) << " Pa the model " << (last > 0 ? "over" : "under") << "-predicts by "
          << pct(std::abs(last)) << " on average.";
      }
    std::vector<std::string> small;
    for (std::size_t k = 1; k < s.covariates.size(); ++k)
      if (s.covariates[k].spread < 0.5 * top.spread)
        small.push_back(std::string(label(s.covariates[k].name)) + " (" + pct(s.covariates[k].spread) + ")");
    if (!small.empty()) {
      w << " Much less along ";
      for (std::size_t k = 0; k < small.size(); ++k) w << (k ? ", " : "") << small[k];
      w << ".";
    }
  }
  for (const std::string& c : s.collinear) w << " Note: " << c << "; residuals along one are residuals along the other.";
  s.statement = w.str();
  return s;
}

}  // namespace fe2dem
