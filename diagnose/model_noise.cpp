// SPDX-License-Identifier: MIT
#include "diagnose/model_noise.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <ostream>
#include <tuple>

#include "base/error.h"

namespace fe2dem {

ModelNoise estimate_model_noise(const ForwardModel& fm, const Candidate& c, const Evaluation& at, int replicates,
                                std::ostream* log) {
  ModelNoise n;
  n.seeds.push_back(fm.packing_seed());
  n.heldout_rmse_rel.push_back(at.heldout_rmse_rel);
  std::vector<std::vector<double>> r = {{}};
  for (const Residual& x : at.residuals) r[0].push_back(x.r);
  for (int k = 1; k <= replicates; ++k) {
    auto dk = std::make_unique<Dataset>(fm.dataset());
    dk->settings.seed = fm.packing_seed() + static_cast<std::uint64_t>(k);
    if (log) *log << "[diagnose] model noise: packing " << k << "/" << replicates << " (seed " << *dk->settings.seed << ")" << std::endl;
    auto fk = std::make_unique<ForwardModel>(*dk, nullptr);
    Evaluator ek(*fk);
    const Evaluation e = ek.evaluate(c, at.values);
    FE2DEM_CHECK(e.residuals.size() == at.residuals.size(), "model noise: packing " << k << " scored "
                                                               << e.residuals.size() << " points, not " << at.residuals.size());
    n.seeds.push_back(*dk->settings.seed);
    n.heldout_rmse_rel.push_back(e.heldout_rmse_rel);
    n.datasets.push_back(std::move(dk));
    n.models.push_back(std::move(fk));
    r.emplace_back();
    for (const Residual& x : e.residuals) r.back().push_back(x.r);
  }
  const std::size_t m = r.size(), np = at.residuals.size();
  // Variance across packings per point, pooled over the points of one test, platen and
  // branch (five packings give a poor variance point by point).
  const Dataset& d = fm.dataset();
  std::map<std::tuple<int, bool, int>, std::pair<double, int>> pool;
  const auto group = [&](const Residual& x) {
    return std::make_tuple(x.test, x.other_platen, d.tests[x.test].points[x.point].branch);
  };
  for (std::size_t i = 0; i < np; ++i) {
    double mean = 0, var = 0;
    for (std::size_t j = 0; j < m; ++j) mean += r[j][i] / m;
    for (std::size_t j = 0; j < m; ++j) var += (r[j][i] - mean) * (r[j][i] - mean) / std::max<std::size_t>(1, m - 1);
    auto& [sum, count] = pool[group(at.residuals[i])];
    sum += var;
    ++count;
  }
  n.variance.resize(np);
  double sum = 0;
  int fitted = 0;
  for (std::size_t i = 0; i < np; ++i) {
    const auto& [s, count] = pool[group(at.residuals[i])];
    n.variance[i] = s / count;
    if (!at.residuals[i].heldout) sum += n.variance[i], ++fitted;
  }
  n.scatter_rms = std::sqrt(sum / std::max(1, fitted));
  const double mean = std::accumulate(n.heldout_rmse_rel.begin(), n.heldout_rmse_rel.end(), 0.0) / m;
  double var = 0;
  for (double h : n.heldout_rmse_rel) var += (h - mean) * (h - mean) / std::max<std::size_t>(1, m - 1);
  n.heldout_scatter = mean > 0 ? std::sqrt(var) / mean : 0.0;
  return n;
}

ReplicatedGain replicate_gain(const ModelNoise& n, const Candidate& c, const Evaluation& at, double own_gain) {
  ReplicatedGain g;
  g.per_packing.push_back(own_gain);
  for (std::size_t k = 0; k < n.models.size(); ++k) {
    Evaluator ek(*n.models[k]);
    const Evaluation e = ek.evaluate(c, at.values);
    g.per_packing.push_back(1.0 - e.heldout_rmse_rel / n.heldout_rmse_rel[k + 1]);
  }
  const double m = g.per_packing.size();
  g.mean = std::accumulate(g.per_packing.begin(), g.per_packing.end(), 0.0) / m;
  double var = 0;
  for (double x : g.per_packing) var += (x - g.mean) * (x - g.mean) / std::max(1.0, m - 1);
  g.std_error = std::sqrt(var / m);
  return g;
}

double noisy_bic(const Evaluation& e, const std::vector<double>& v, int k, double* sigma_e) {
  std::vector<double> r2, vm;
  for (std::size_t i = 0; i < e.residuals.size(); ++i) {
    if (e.residuals[i].heldout) continue;
    r2.push_back(e.residuals[i].r * e.residuals[i].r);
    vm.push_back(v.empty() ? 0.0 : v[i]);
  }
  const std::size_t n = r2.size();
  // d/ds of sum ln(s + v) + r^2/(s + v) is sum (s + v - r^2)/(s + v)^2: its root in s >= 0.
  const auto slope = [&](double s) {
    double g = 0;
    for (std::size_t i = 0; i < n; ++i) g += (s + vm[i] - r2[i]) / ((s + vm[i]) * (s + vm[i]));
    return g;
  };
  double lo = 1e-14, hi = 1.0 + 10 * *std::max_element(r2.begin(), r2.end());
  double s = lo;
  if (slope(lo) < 0) {
    for (int it = 0; it < 200 && hi / lo > 1 + 1e-12; ++it) {
      const double mid = std::sqrt(lo * hi);
      (slope(mid) < 0 ? lo : hi) = mid;
    }
    s = std::sqrt(lo * hi);
  }
  double m2 = 0;
  for (std::size_t i = 0; i < n; ++i) m2 += std::log(2 * M_PI * (s + vm[i])) + r2[i] / (s + vm[i]);
  if (sigma_e) *sigma_e = std::sqrt(s);
  return m2 + k * std::log(double(n));
}

}  // namespace fe2dem
