// SPDX-License-Identifier: MIT
#pragma once
// A bounded one-dimensional minimum: the laboratory's fits of one nonlinear parameter
// (porous elasticity's p_t, a yield point's break, the yield surface's size and shape);
// and the least-squares slope of a straight line (an unloading modulus, a strain rate).
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace fe2dem {

struct ScanMinimum {
  double x = 0;           ///< the minimiser
  bool at_bound = false;  ///< the scan's best point was an end of [lo, hi]
};

/// The minimum of f on [lo, hi]: a scan of grid + 1 equally spaced points, then
/// `iterations` golden sections between the best point's neighbours (f is taken to be
/// unimodal there); the scan's best point where the sections' midpoint is no better.
inline ScanMinimum minimise_scan_golden(const std::function<double(double)>& f, double lo, double hi, int grid,
                                        int iterations) {
  int best = 0;
  double fbest = 1e300;
  for (int i = 0; i <= grid; ++i) {
    const double v = f(lo + (hi - lo) * i / grid);
    if (v < fbest) fbest = v, best = i;
  }
  double a = lo + (hi - lo) * (best > 0 ? best - 1 : 0) / grid;
  double b = lo + (hi - lo) * (best < grid ? best + 1 : grid) / grid;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  for (int it = 0; it < iterations; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (f(c) < f(d)) b = d; else a = c;
  }
  const double x = 0.5 * (a + b);
  return {f(x) <= fbest ? x : lo + (hi - lo) * best / grid, best == 0 || best == grid};
}

/// The least-squares slope dy/dx over rows [from, to) (to is clamped to the rows); NaN with
/// fewer than 2 rows or no spread in x.
inline double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y, std::size_t from = 0,
                                  std::size_t to = std::numeric_limits<std::size_t>::max()) {
  to = std::min({to, x.size(), y.size()});
  if (to < from + 2) return std::numeric_limits<double>::quiet_NaN();
  const double n = double(to - from);
  double mx = 0, my = 0;
  for (std::size_t i = from; i < to; ++i) mx += x[i];
  for (std::size_t i = from; i < to; ++i) my += y[i];
  mx /= n, my /= n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = from; i < to; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace fe2dem
