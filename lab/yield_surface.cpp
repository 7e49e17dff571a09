// SPDX-License-Identifier: MIT
#include "lab/yield_surface.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>

#include "base/csv_table.h"
#include "base/error.h"
#include "lab/minimise.h"

namespace fe2dem {

ProbeCurve probe_curve(const CsvTable& t, int segment) {
  const int cs = t.column("segment");
  const int cF[3] = {t.column("F11"), t.column("F22"), t.column("F33")};
  const int cS[3] = {t.column("sxx"), t.column("syy"), t.column("szz")};
  const auto& rows = t.rows();
  std::size_t first = rows.size();
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (int(t.number(rows[i], cs, -1, 1e9)) == segment) {
      first = i;
      break;
    }
  FE2DEM_CHECK(first < rows.size() && first > 0,
               t.file() << ": no rows of segment " << segment << " after a start row (column 'segment')");
  ProbeCurve c;
  double lnF0[3] = {0, 0, 0};
  for (std::size_t i = first - 1; i < rows.size(); ++i) {
    if (i >= first && int(t.number(rows[i], cs, -1, 1e9)) != segment) break;
    double lnF[3], s[3];
    for (int k = 0; k < 3; ++k) {
      lnF[k] = std::log(t.number(rows[i], cF[k], 0, 1e9));
      s[k] = t.number(rows[i], cS[k], -1e300, 1e300);
    }
    if (i == first - 1)
      for (int k = 0; k < 3; ++k) lnF0[k] = lnF[k];
    const double ex = lnF[0] - lnF0[0], ey = lnF[1] - lnF0[1], ez = lnF[2] - lnF0[2];
    c.p.push_back(-(s[0] + s[1] + s[2]) / 3);
    c.q.push_back(0.5 * (s[0] + s[1]) - s[2]);
    c.eps_v.push_back(-(ex + ey + ez));
    c.eps_q.push_back(2.0 / 3.0 * (-ez + 0.5 * (ex + ey)));
  }
  FE2DEM_CHECK(c.p.size() >= 2, t.file() << ": segment " << segment << " has no step after its start");
  return c;
}

namespace {

/// Least squares of y = c0 + c1 s + c2 max(0, s - sb): the coefficients and the SSE.
std::pair<Eigen::Vector3d, double> hinge_fit(const std::vector<double>& s, const std::vector<double>& y, double sb) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Eigen::Vector3d row(1, s[k], std::max(0.0, s[k] - sb));
    A += row * row.transpose();
    b += row * y[k];
  }
  const Eigen::Vector3d c = A.ldlt().solve(b);
  double sse = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double r = c(0) + c(1) * s[k] + c(2) * std::max(0.0, s[k] - sb) - y[k];
    sse += r * r;
  }
  return {c, sse};
}

/// The minimum of f on [lo, hi] (lab/minimise.h) with 60 golden sections.
double minimise_1d(const std::function<double(double)>& f, double lo, double hi, int n = 60) {
  return minimise_scan_golden(f, lo, hi, n, 60).x;
}

}  // namespace

YieldPoint bilinear_yield_point(const ProbeCurve& c, int past, double min_ratio) {
  YieldPoint y;
  const std::size_t n = c.p.size();
  const double dp = c.p.back() - c.p.front(), dq = c.q.back() - c.q.front(), len = std::hypot(dp, dq);
  if (n < 6 || !(len > 0)) {
    y.why = "a probe of " + std::to_string(n) + " rows (6 or more needed) over a stress distance " +
            std::to_string(len) + " Pa";
    return y;
  }
  const double up = dp / len, uq = dq / len;
  std::vector<double> s(n), e(n);
  for (std::size_t k = 0; k < n; ++k) {
    s[k] = up * (c.p[k] - c.p.front()) + uq * (c.q[k] - c.q.front());
    e[k] = up * c.eps_v[k] + uq * c.eps_q[k];
  }
  // The break with two or more points on either side.
  const double lo = s[1], hi = s[n - 2];
  if (!(hi > lo)) {
    y.why = "the probe's stress does not advance along its direction";
    return y;
  }
  double sb = minimise_1d([&](double b) { return hinge_fit(s, e, b).second; }, lo, hi, 200);
  // The post-yield branch curves (hardening, or softening towards the critical state): the
  // line past the break is refitted on the `past` rows after it only, the tangent there.
  // The first row past a break.
  const auto first_row_past = [&](double b) {
    std::size_t k = 0;
    while (k < n && s[k] <= b) ++k;
    return k;
  };
  std::size_t m = n;
  for (int it = 0; it < 20; ++it) {
    const std::size_t mm = std::min(n, first_row_past(sb) + std::size_t(past));
    if (mm == m) break;
    m = mm;
    const std::vector<double> sw(s.begin(), s.begin() + long(m)), ew(e.begin(), e.begin() + long(m));
    sb = minimise_1d([&](double b) { return hinge_fit(sw, ew, b).second; }, sw[1], sw[m - 2], 200);
  }
  const std::vector<double> sw(s.begin(), s.begin() + long(m)), ew(e.begin(), e.begin() + long(m));
  const auto [coef, sse] = hinge_fit(sw, ew, sb);
  y.distance = sb;
  y.p = c.p.front() + up * sb;
  y.q = c.q.front() + uq * sb;
  // The plastic rates: each strain's slope over the rows past the break less its slope over
  // as many rows before it (the elastic tangent there: a chord from the probe's start would
  // carry the elastic law's curvature into the plastic part); 0 where a side has fewer than
  // 2 rows.
  const std::size_t first_past = std::min(first_row_past(sb), m - 1);
  const std::size_t before = first_past >= std::size_t(past) ? first_past - std::size_t(past) : 0;
  const auto rate = [&](const std::vector<double>& v, std::size_t from, std::size_t to) {
    const double r = least_squares_slope(s, v, from, to);
    return std::isfinite(r) ? r : 0.0;
  };
  y.plastic_v = rate(c.eps_v, first_past, m) - rate(c.eps_v, before, first_past);
  y.plastic_q = rate(c.eps_q, first_past, m) - rate(c.eps_q, before, first_past);
  const double s_flow = 0.5 * (s[first_past] + s[m - 1]);
  y.flow_p = c.p.front() + up * s_flow;
  y.flow_q = c.q.front() + uq * s_flow;
  y.rms = std::sqrt(sse / double(m));
  y.compliance_ratio = coef(1) > 0 ? (coef(1) + coef(2)) / coef(1) : 0.0;
  const double tol = 1e-3 * (hi - lo);
  const double hi_w = s[m - 2];
  if (!(coef(1) > 0)) {
    y.why = "the strain along the probe does not grow before the break (slope " + std::to_string(coef(1)) + ")";
  } else if (sb <= lo + tol || sb >= hi_w - tol) {
    y.why = "the break is at the probe's end (no yield inside it: probe further)";
  } else if (y.compliance_ratio < min_ratio) {
    y.why = "the slope grows by " + std::to_string(y.compliance_ratio) + " only (at least " +
            std::to_string(min_ratio) + " expected)";
  } else {
    y.found = true;
  }
  return y;
}

namespace {
const double degree = 180 / std::acos(-1.0);
}  // namespace

double flow_angle(const YieldPoint& y) { return std::atan2(y.plastic_q, y.plastic_v) * degree; }

double cam_clay_meridian_size(double p, double q, double a, double M, double beta, double K, double X) {
  const double d = p + X - a, b = d > 0 ? beta : 1.0, t = q >= 0 ? q : -q / K;
  return std::sqrt(d * d / (b * b) + t * t / (M * M));
}

YieldSurfaceFit fit_yield_surface(const std::vector<YieldPoint>& points, double M, double X, double p_c) {
  const std::size_t needed = p_c > 0 ? 1 : 2;
  FE2DEM_CHECK(points.size() >= needed,
               "yield surface: " << points.size() << " yield point(s), at least " << needed << " needed");
  FE2DEM_CHECK(M > 0 && X >= 0, "yield surface: M = " << M << " and X = " << X << ", expected M > 0, X >= 0");
  double top = 0;
  bool extension = false;
  for (const YieldPoint& y : points) {
    top = std::max(top, y.p + X);
    extension |= y.q < -0.05 * (y.p + X);
  }
  const double beta_lo = 0.05, beta_hi = 20, K_lo = 0.778;
  const auto sse = [&](double a, double beta, double K) {
    double s = 0;
    for (const YieldPoint& y : points) {
      const double r = cam_clay_meridian_size(y.p, y.q, a, M, beta, K, X) / a - 1;
      s += r * r;
    }
    return s;
  };
  // The best a for (beta, K), on ln a; or a known p_c's.
  const auto best_ln_a = [&](double beta, double K) {
    if (p_c > 0) return std::log((p_c + X) / (1 + beta));
    return minimise_1d([&](double la) { return sse(std::exp(la), beta, K); }, std::log(0.01 * top),
                       std::log(10 * top));
  };
  const auto profile = [&](double lb, double K) { return sse(std::exp(best_ln_a(std::exp(lb), K)), std::exp(lb), K); };
  double K = 1;
  double lb = minimise_1d([&](double l) { return profile(l, K); }, std::log(beta_lo), std::log(beta_hi), 100);
  if (extension)
    for (int round = 0; round < 3; ++round) {
      K = minimise_1d([&](double k) { return profile(lb, k); }, K_lo, 1.0, 40);
      lb = minimise_1d([&](double l) { return profile(l, K); }, std::log(beta_lo), std::log(beta_hi), 100);
    }
  YieldSurfaceFit f;
  f.beta = std::exp(lb);
  f.K = K;
  f.a = std::exp(best_ln_a(f.beta, f.K));
  f.p_c = f.a * (1 + f.beta) - X;
  f.rms = std::sqrt(sse(f.a, f.beta, f.K) / double(points.size()));
  for (const YieldPoint& y : points) {
    f.beta_identified |= y.q > 0.05 * (y.p + X) && y.p + X > f.a;
    f.K_identified |= y.q < -0.05 * (y.p + X);
  }
  f.beta_at_bound = f.beta < beta_lo * 1.001 || f.beta > beta_hi / 1.001;
  f.K_at_bound = extension && (f.K < K_lo + 1e-4 || f.K > 1 - 1e-4);
  return f;
}

double cam_clay_size_through(double p, double q, double M, double beta, double K, double X) {
  const double scale = std::abs(p + X) + std::abs(q);
  FE2DEM_CHECK(scale > 0, "yield surface: no surface passes through the unstressed state");
  double lo = std::log(1e-12 * scale), hi = std::log(10 * scale);
  for (int it = 0; it < 200 && hi - lo > 1e-14; ++it) {
    const double mid = 0.5 * (lo + hi), a = std::exp(mid);
    (cam_clay_meridian_size(p, q, a, M, beta, K, X) > a ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

FlowSlopeFit fit_flow_slope(const std::vector<YieldPoint>& points, const YieldSurfaceFit& surface, double M, double X) {
  FE2DEM_CHECK(!points.empty(), "flow slope: no yield points");
  FE2DEM_CHECK(M > 0 && X >= 0, "flow slope: M = " << M << " and X = " << X << ", expected M > 0, X >= 0");
  // Per point: the potential's centre through the flow stress, and the measured angle.
  struct Row {
    double dp, q2, angle;  // p + X - a over b^2, q over K^2 in extension, measured angle
  };
  std::vector<Row> rows;
  FlowSlopeFit f;
  for (const YieldPoint& y : points) {
    const double a = cam_clay_size_through(y.flow_p, y.flow_q, M, surface.beta, surface.K, X);
    const double d = y.flow_p + X - a, b = d > 0 ? surface.beta : 1.0;
    rows.push_back({d / (b * b), y.flow_q >= 0 ? y.flow_q : y.flow_q / (surface.K * surface.K), flow_angle(y)});
    f.sheared_points += std::abs(y.flow_q) > 0.05 * (y.flow_p + X);
  }
  // The potential's normal in (eps_v, eps_q): (d / b^2, t dt/dq / M_g^2).
  const auto sse = [&](double Mg) {
    double s = 0;
    for (const Row& r : rows) {
      const double e = std::remainder(std::atan2(r.q2 / (Mg * Mg), r.dp) * degree - r.angle, 360.0);
      s += e * e;
    }
    return s;
  };
  const double lo = std::log(0.1 * M), hi = std::log(10 * M);
  const double l = minimise_1d([&](double x) { return sse(std::exp(x)); }, lo, hi, 100);
  f.flow_M = std::exp(l);
  f.rms_angle_deg = std::sqrt(sse(f.flow_M) / double(rows.size()));
  f.rms_angle_associated_deg = std::sqrt(sse(M) / double(rows.size()));
  f.identified = f.sheared_points > 0;
  f.at_bound = l < lo + 1e-3 || l > hi - 1e-3;
  return f;
}

}  // namespace fe2dem
