// The diagnosis's two bounded derivative-free searches (diagnose/fit.h: the project's
// Nelder-Mead and NLopt's BOBYQA) against closed-form minima: Rosenbrock's valley, and a
// weighted quadratic whose minimum lies outside the box (the bounded minimum is the
// projection: two parameters end at a bound), asserted to about 2 % of the initial steps
// (Nelder-Mead's stop).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "diagnose/fit.h"

namespace fe2dem {
namespace {

using Search = std::vector<double> (*)(const std::function<double(const std::vector<double>&)>&, std::vector<double>,
                                       const std::vector<double>&, const std::vector<double>&,
                                       const std::vector<double>&, int);

struct Outcome {
  std::vector<double> x;
  int evaluations = 0;
};

Outcome minimise(Search search, const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                 std::vector<double> step, std::vector<double> lo, std::vector<double> hi, int budget) {
  Outcome o;
  const auto counted = [&](const std::vector<double>& x) {
    ++o.evaluations;
    return f(x);
  };
  o.x = search(counted, x0, step, lo, hi, budget);
  return o;
}

TEST(Optimizers, BothFindTheClosedFormMinimaInsideAndOnTheBox) {
  const auto rosenbrock = [](const std::vector<double>& x) {
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  };
  const std::vector<double> c = {0.5, -3, 2, 0.1}, w = {1, 4, 0.5, 10};
  const auto quadratic = [&](const std::vector<double>& x) {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) s += w[i] * (x[i] - c[i]) * (x[i] - c[i]);
    return s;
  };
  const std::vector<double> bounded = {0.5, -1, 1, 0.1};  // c projected on [-1, 1]^4
  for (Search search : {Search(nelder_mead), Search(bobyqa)}) {
    SCOPED_TRACE(search == Search(bobyqa) ? "bobyqa" : "nelder_mead");
    const Outcome r = minimise(search, rosenbrock, {-1.2, 1}, {0.5, 0.5}, {-2, -2}, {2, 2}, 3000);
    EXPECT_NEAR(r.x[0], 1, 0.02);
    EXPECT_NEAR(r.x[1], 1, 0.04);
    EXPECT_LE(r.evaluations, 3000);
    const Outcome q = minimise(search, quadratic, {0, 0, 0, 0}, {0.3, 0.3, 0.3, 0.3}, {-1, -1, -1, -1}, {1, 1, 1, 1}, 500);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(q.x[i], bounded[i], 0.006) << i;
    std::printf("[optimizers] %s: Rosenbrock %d evaluations, bounded quadratic %d\n",
                search == Search(bobyqa) ? "bobyqa" : "nelder_mead", r.evaluations, q.evaluations);
  }
}

// A rejected point (f = inf: a model run that went unstable) is skipped by both.
TEST(Optimizers, ARejectedRegionIsSteppedAround) {
  const auto f = [](const std::vector<double>& x) {
    if (x[0] > 0.8) return std::numeric_limits<double>::infinity();
    return (x[0] - 0.5) * (x[0] - 0.5) + 2 * (x[1] + 0.25) * (x[1] + 0.25);
  };
  for (Search search : {Search(nelder_mead), Search(bobyqa)}) {
    const Outcome o = minimise(search, f, {0.2, 0.2}, {0.3, 0.3}, {-1, -1}, {1, 1}, 400);
    EXPECT_NEAR(o.x[0], 0.5, 0.006);
    EXPECT_NEAR(o.x[1], -0.25, 0.006);
  }
}

}  // namespace
}  // namespace fe2dem
