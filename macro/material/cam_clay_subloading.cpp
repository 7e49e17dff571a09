// SPDX-License-Identifier: MIT
// Cam Clay's return mapping with Hashiguchi's subloading surface (CamClayParams::subloading_u):
// the stress on the surface F(tau, R a) = 0, similar to the yield surface about the tension
// point, with R evolving as dR = U(R) |deps_pl|, U = -u ln R. Backward Euler on the principal
// values as the plain return does (macro/material/cam_clay.cpp), with R a sixth unknown.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <iomanip>

#include "base/error.h"
#include "macro/material/cam_clay.h"

namespace fe2dem {

double subloading_ratio(const CamClayParams& c, const Vec3& tau, double a) {
  const double r_min = CamClayParams::kSubloadingRatioMin;
  const auto F = [&](double R) { return cam_clay_yield(c, tau, R * a).F; };
  if (F(r_min) <= 0) return r_min;  // at the centre of similarity (on every surface), or within the floor
  if (F(1) >= 0) return 1;          // on or outside the yield surface
  // F decreases with the surface's size: bisection on ln R.
  double lo = std::log(r_min), hi = 0;
  for (int i = 0; i < 100 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (F(std::exp(mid)) > 0 ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

PrincipalReturn subloading_return(const CamClayParams& c, const Vec3& e_trial, double eps_vol_pl_n, double R_n) {
  const double r_min = CamClayParams::kSubloadingRatioMin;
  const CamClayParams::Elastic trial = c.elastic(e_trial, eps_vol_pl_n);
  PrincipalReturn r;
  r.e_elastic = e_trial;
  r.tau = trial.tau;
  r.D = trial.D;
  r.eps_vol_pl = eps_vol_pl_n;
  r.subloading_ratio = R_n;
  const double a_n = c.a(eps_vol_pl_n);
  if (cam_clay_yield(c, r.tau, R_n * a_n).F <= 1e-12 * a_n) {
    // Inside the subloading surface: elastic, and the surface shrinks to the stress.
    r.subloading_ratio = std::min(R_n, subloading_ratio(c, r.tau, a_n));
    return r;
  }
  const double s = trial.D.diagonal().mean();  // Phi as a strain, as the plain return does
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  const double u = c.subloading_u;
  const bool associated = c.potential_M() == c.M;
  const Vec3 one = Vec3::Ones();
  const auto U = [&](double R) { return -u * std::log(R); };
  // x = (e, dlambda, eps_vol_pl, R).
  Vec3 e = e_trial;
  double dl = 0, k = eps_vol_pl_n, R = std::max(R_n, r_min);
  const auto residual = [&](const Vec3& e1, double dl1, double k1, double R1) {
    const Vec3 tau = c.elastic(e1, k1).tau;
    const double A = R1 * c.a(k1);
    const YieldDerivatives y = cam_clay_yield(c, tau, A);
    const Vec3 n = associated ? y.n : cam_clay_potential(c, tau, A).n;
    Vec6 R6;
    R6.head<3>() = e1 - e_trial + dl1 * n;
    R6[3] = y.F / s;
    R6[4] = k1 - eps_vol_pl_n + dl1 * n.sum();
    R6[5] = R1 - R_n - dl1 * U(R1) * n.norm();
    return R6;
  };
  // R's own equation solved exactly at given (e, dlambda, eps_vol_pl): G(R) = R - R_n + dl u
  // ln R |n(R)| rises from G(R_n) <= 0 to G(1) = 1 - R_n >= 0; regula falsi (Illinois) in
  // that bracket. At a large u the linearised row is stiff, so Newton on all six unknowns
  // alone creeps; with R eliminated each iteration it converges as the plain return does.
  const auto solve_R = [&](const Vec3& e1, double dl1, double k1) {
    if (dl1 <= 0) return std::max(R_n, r_min);
    const Vec3 tau = c.elastic(e1, k1).tau;
    const double a1 = c.a(k1);
    const auto G = [&](double R1) {
      const YieldDerivatives y = cam_clay_yield(c, tau, R1 * a1);
      const Vec3 n = associated ? y.n : cam_clay_potential(c, tau, R1 * a1).n;
      return R1 - R_n - dl1 * U(R1) * n.norm();
    };
    double lo = std::max(R_n, r_min), hi = 1, glo = G(lo), ghi = G(hi);
    if (glo >= 0) return lo;
    if (ghi <= 0) return hi;
    int side = 0;
    for (int i = 0; i < 100 && hi - lo > 1e-15; ++i) {
      const double x = (lo * ghi - hi * glo) / (ghi - glo), gx = G(x);
      if (std::abs(gx) < 1e-15) return x;
      if (gx < 0) {
        lo = x, glo = gx;
        if (side == -1) ghi *= 0.5;
        side = -1;
      } else {
        hi = x, ghi = gx;
        if (side == 1) glo *= 0.5;
        side = 1;
      }
    }
    return 0.5 * (lo + hi);
  };
  Mat6 J;
  for (int it = 0; it < 80; ++it) {
    const double a = c.a(k), ap = c.hardening.slope(k) / (1 + c.beta), A = R * a;
    const CamClayParams::Elastic el = c.elastic(e, k);
    const Mat3& C = el.D;
    const YieldDerivatives y = cam_clay_yield(c, el.tau, A);
    const YieldDerivatives g = associated ? y : cam_clay_potential(c, el.tau, A);
    const double N = g.n.norm();
    const Vec3 nu = N > 0 ? Vec3(g.n / N) : Vec3::Zero();
    Vec6 Rv;
    Rv.head<3>() = e - e_trial + dl * g.n;
    Rv[3] = y.F / s;
    Rv[4] = k - eps_vol_pl_n + dl * g.n.sum();
    Rv[5] = R - R_n - dl * U(R) * N;
    // d(n)/de = H C, d(n)/dk = H dtau/dk + h R a', d(n)/dR = h a.
    const Mat3 dn_de = g.H * C;
    const Vec3 dn_dk = g.H * el.dtau_dk + g.h * (R * ap), dn_dR = g.h * a;
    J.setZero();
    J.topLeftCorner<3, 3>() = Mat3::Identity() + dl * dn_de;
    J.block<3, 1>(0, 3) = g.n;
    J.block<3, 1>(0, 4) = dl * dn_dk;
    J.block<3, 1>(0, 5) = dl * dn_dR;
    J.block<1, 3>(3, 0) = (y.n.transpose() * C) / s;
    J(3, 4) = (y.n.dot(el.dtau_dk) + y.F_a * R * ap) / s;
    J(3, 5) = y.F_a * a / s;
    J.block<1, 3>(4, 0) = dl * one.transpose() * dn_de;
    J(4, 3) = g.n.sum();
    J(4, 4) = 1 + dl * one.dot(dn_dk);
    J(4, 5) = dl * one.dot(dn_dR);
    J.block<1, 3>(5, 0) = -dl * U(R) * nu.transpose() * dn_de;
    J(5, 3) = -U(R) * N;
    J(5, 4) = -dl * U(R) * nu.dot(dn_dk);
    J(5, 5) = 1 + dl * u / R * N - dl * U(R) * nu.dot(dn_dR);
    const double strain_tol = 1e-13 * std::max(1.0, e_trial.cwiseAbs().maxCoeff());
    const double phi_tol = 1e-12 * a + 8e-16 * C.diagonal().maxCoeff() * e_trial.cwiseAbs().maxCoeff();
    if (Rv.head<3>().cwiseAbs().maxCoeff() < strain_tol && std::abs(y.F) < phi_tol && std::abs(Rv[4]) < strain_tol &&
        std::abs(Rv[5]) < 1e-13) {
      r.iterations = it;
      r.plastic = true;
      r.e_elastic = e;
      r.tau = el.tau;
      r.eps_vol_pl = k;
      r.dlambda = dl;
      r.subloading_ratio = R;
      Eigen::Matrix<double, 6, 3> rhs = Eigen::Matrix<double, 6, 3>::Zero();
      rhs.topRows<3>() = Mat3::Identity();
      const Eigen::Matrix<double, 6, 3> dx = J.partialPivLu().solve(rhs);
      r.D = C * dx.topRows<3>() + el.dtau_dk * dx.row(4);
      return r;
    }
    // Newton with backtracking on the residual norm, dlambda >= 0, R from its own equation.
    const Vec6 dx = J.partialPivLu().solve(-Rv);
    const auto merit = [&](Vec6 v) { return v.head<5>().norm(); };
    const double r0 = merit(Rv);
    const auto at = [&](double step) {
      const Vec3 e1 = e + step * dx.head<3>();
      const double dl1 = std::max(0.0, dl + step * dx[3]), k1 = k + step * dx[4];
      return std::make_tuple(e1, dl1, k1, solve_R(e1, dl1, k1));
    };
    double step = 1;
    bool decreased = false;
    for (int ls = 0; ls < 12 && !decreased; ++ls) {
      const auto [e1, dl1, k1, R1] = at(step);
      decreased = merit(residual(e1, dl1, k1, R1)) < (1 - 1e-4 * step) * r0;
      if (!decreased) step *= 0.5;
    }
    if (!decreased) step = 1;  // at round-off the merit function cannot decrease
    std::tie(e, dl, k, R) = at(step);
  }
  FE2DEM_FAIL("Cam Clay subloading return did not converge in 80 iterations (trial elastic log strains "
              << std::setprecision(17) << e_trial[0] << " " << e_trial[1] << " " << e_trial[2]
              << ", plastic volumetric strain " << eps_vol_pl_n << ", R " << R_n << ")");
}

}  // namespace fe2dem
