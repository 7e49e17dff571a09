// SPDX-License-Identifier: MIT
#include "macro/material/cam_clay.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iomanip>
#include <unsupported/Eigen/AutoDiff>

#include "base/error.h"

namespace fe2dem {

void CamClayParams::validate(const std::string& where) const {
  if (porous) {
    const PorousElasticity& e = *porous;
    if (!(e.kappa > 0)) FE2DEM_FAIL(where << ": elasticity kappa = " << e.kappa << ", expected > 0");
    if (!(e.e0 > 0)) FE2DEM_FAIL(where << ": elasticity e0 = " << e.e0 << ", expected > 0");
    if (!(e.tensile_limit_ratio >= 0))
      FE2DEM_FAIL(where << ": elasticity tensile_limit_ratio = " << e.tensile_limit_ratio << ", expected > 0");
    if (e.tensile_limit_ratio == 0 && !(e.tensile_limit > 0))
      FE2DEM_FAIL(where << ": elasticity tensile_limit = " << e.tensile_limit
                        << " Pa, expected > 0 (it is the unstressed material's stiffness, "
                           "K0 = tensile_limit (1 + e0) / kappa)");
    if (!(e.modulus_exponent >= 0 && e.modulus_exponent <= 1))
      FE2DEM_FAIL(where << ": elasticity modulus_exponent = " << e.modulus_exponent
                        << ", expected in [0, 1] (the bulk modulus at the yield pressure grows as p_c^m)");
    if (e.modulus_exponent != 1 && !(e.reference_pressure > 0))
      FE2DEM_FAIL(where << ": elasticity reference_pressure = " << e.reference_pressure
                        << " Pa, expected > 0 (the yield pressure at which kappa holds, needed when "
                           "modulus_exponent is not 1)");
    if (e.tied() && !plastic)
      FE2DEM_FAIL(where << ": elasticity tied to the yield pressure (tensile_limit_ratio or modulus_exponent) "
                           "needs a plastic material");
    if (!(e.shear_modulus >= 0))
      FE2DEM_FAIL(where << ": elasticity shear_modulus = " << e.shear_modulus << " Pa, expected > 0");
    if (e.shear_modulus == 0 && !(nu > -1 && nu < 0.5))
      FE2DEM_FAIL(where << ": elasticity nu = " << nu << ", expected in (-1, 0.5)");
  } else {
    if (!(youngs_modulus > 0)) FE2DEM_FAIL(where << ": E = " << youngs_modulus << " Pa, expected > 0");
    if (!(nu > -1 && nu < 0.5)) FE2DEM_FAIL(where << ": nu = " << nu << ", expected in (-1, 0.5)");
  }
  if (!plastic) return;
  if (!(M > 0)) FE2DEM_FAIL(where << ": M = " << M << ", expected > 0");
  if (!(beta > 0)) FE2DEM_FAIL(where << ": beta = " << beta << ", expected > 0");
  if (!(flow_M >= 0)) FE2DEM_FAIL(where << ": flow_M = " << flow_M << ", expected > 0 (or 0: associated flow)");
  if (!(flow_stress_ratio >= 0.778 && flow_stress_ratio <= 1))
    FE2DEM_FAIL(where << ": K = " << flow_stress_ratio
                      << ", expected in [0.778, 1] (below 0.778 the yield surface's deviatoric "
                         "section is not convex)");
  if (!(tensile_strength >= 0))
    FE2DEM_FAIL(where << ": tensile_strength = " << tensile_strength << " Pa, expected >= 0");
  if (!(subloading_u >= 0))
    FE2DEM_FAIL(where << ": subloading_u = " << subloading_u << ", expected > 0 (or 0: no subloading surface)");
  if (!(initial_plastic_strain >= 0))
    FE2DEM_FAIL(where << ": initial_plastic_strain = " << initial_plastic_strain
                      << ", expected >= 0");
  if (hardening.strains().empty()) FE2DEM_FAIL(where << ": no hardening table");
}

namespace {

/// Porous elasticity's potential psi = psi_v(e_v) + G(e_v) s, s = e_dev:e_dev, with
/// psi_v = kappa_hat p_t (exp(-e_v/kappa_hat) - 1) + p_t e_v (dpsi_v/de_v = -(P - p_t),
/// P = p_t exp(-e_v/kappa_hat)) and G constant or c P / kappa_hat: its value, the
/// derivatives of psi_v and G with respect to e_v, and those of dpsi_v, G and dG with respect
/// to the constants p_t (suffix _t) and kappa_hat (_k).
struct PorousTerms {
  double P, psi_v, dpsi_v, d2psi_v, G, dG, d2G;
  double dpsi_v_t, dpsi_v_k, G_t, G_k, dG_t, dG_k;
};

PorousTerms porous_terms(double kh, double pt, double shear_modulus, double nu, double ev) {
  PorousTerms t;
  t.P = pt * std::exp(-ev / kh);
  // P - p_t by expm1: where p_t is much larger than the stress (a small tensile limit's
  // opposite), exp(...) - 1 would keep few of its digits and the return mapping's
  // tolerance on the yield function could not be met near zero stress.
  const double em1 = std::expm1(-ev / kh), P_minus_pt = pt * em1;
  t.psi_v = kh * P_minus_pt + pt * ev;
  t.dpsi_v = -P_minus_pt;
  t.d2psi_v = t.P / kh;
  t.dpsi_v_t = -em1;
  t.dpsi_v_k = -t.P * ev / (kh * kh);
  if (shear_modulus > 0) {
    t.G = shear_modulus;
    t.dG = t.d2G = t.G_t = t.G_k = t.dG_t = t.dG_k = 0;
  } else {
    t.G = 1.5 * (1 - 2 * nu) / (1 + nu) * t.P / kh;
    t.dG = -t.G / kh;
    t.d2G = t.G / (kh * kh);
    t.G_t = t.G / pt;
    t.G_k = t.G * (ev - kh) / (kh * kh);
    t.dG_t = -t.G_t / kh;
    t.dG_k = -t.G_k / kh + t.G / (kh * kh);
  }
  return t;
}

}  // namespace

CamClayParams::PorousConstants CamClayParams::porous_constants(double eps_vol_pl) const {
  const PorousElasticity& pe = *porous;
  PorousConstants c{pe.kappa_hat(), pe.tensile_limit, 0, 0};
  if (!pe.tied()) return c;
  const double pc = hardening.p_c(eps_vol_pl), dpc = hardening.slope(eps_vol_pl);
  if (pe.tensile_limit_ratio > 0) {
    c.tensile_limit = pe.tensile_limit_ratio * pc;
    c.dtensile_limit = pe.tensile_limit_ratio * dpc;
  }
  if (pe.modulus_exponent != 1) {
    const double x = 1 - pe.modulus_exponent;
    c.kappa_hat *= std::pow(pc / pe.reference_pressure, x);
    c.dkappa_hat = c.kappa_hat * x * dpc / pc;
  }
  return c;
}

CamClayParams::Elastic CamClayParams::elastic(const Vec3& e, double eps_vol_pl) const {
  Elastic r;
  if (!porous) {
    r.D = lame_lambda() * Mat3::Ones() + 2 * shear_modulus() * Mat3::Identity();
    r.tau = r.D * e;
    return r;
  }
  const double ev = e.sum();
  const Vec3 ed = e - ev / 3 * Vec3::Ones(), one = Vec3::Ones();
  const PorousConstants pc = porous_constants(eps_vol_pl);
  const PorousTerms t = porous_terms(pc.kappa_hat, pc.tensile_limit, porous->shear_modulus, nu, ev);
  const double s = ed.squaredNorm();
  // tau_A = dpsi/de_A = psi_v' + G' s + 2 G ed_A; D = d2psi/de_A de_B.
  r.tau = (t.dpsi_v + t.dG * s) * one + 2 * t.G * ed;
  r.D = (t.d2psi_v + t.d2G * s) * Mat3::Ones() + 2 * t.dG * (ed * one.transpose() + one * ed.transpose()) +
        2 * t.G * (Mat3::Identity() - Mat3::Ones() / 3);
  if (porous->tied()) {
    const Vec3 tau_t = (t.dpsi_v_t + t.dG_t * s) * one + 2 * t.G_t * ed;
    const Vec3 tau_k = (t.dpsi_v_k + t.dG_k * s) * one + 2 * t.G_k * ed;
    r.dtau_dk = tau_t * pc.dtensile_limit + tau_k * pc.dkappa_hat;
  }
  return r;
}

double CamClayParams::elastic_energy(const Vec3& e, double eps_vol_pl) const {
  const double ev = e.sum();
  if (!porous) return 0.5 * lame_lambda() * ev * ev + shear_modulus() * e.squaredNorm();
  const PorousConstants pc = porous_constants(eps_vol_pl);
  const PorousTerms t = porous_terms(pc.kappa_hat, pc.tensile_limit, porous->shear_modulus, nu, ev);
  return t.psi_v + t.G * (e - ev / 3 * Vec3::Ones()).squaredNorm();
}

double CamClayParams::youngs_modulus_at(double p, double eps_vol_pl) const {
  if (!porous) return youngs_modulus;
  const PorousElasticity& pe = *porous;
  const PorousConstants c = porous_constants(eps_vol_pl);
  const double K = std::max(p + c.tensile_limit, c.tensile_limit) / c.kappa_hat;
  if (pe.shear_modulus == 0) return 3 * K * (1 - 2 * nu);
  const double G = pe.shear_modulus;
  return 9 * K * G / (3 * K + G);
}

namespace {

using AD1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 4, 1>>;
using AD2 = Eigen::AutoDiffScalar<Eigen::Matrix<AD1, 4, 1>>;

double val(double x) { return x; }
double val(const AD1& x) { return x.value(); }
double val(const AD2& x) { return x.value().value(); }

/// Phi(tau_1, tau_2, tau_3, a) for any scalar type (x[3] = a).
template <class T>
T yield_function(const CamClayParams& c, const T* x, double M) {
  const T p0 = -(x[0] + x[1] + x[2]) / 3.0;
  const T s0 = x[0] + p0, s1 = x[1] + p0, s2 = x[2] + p0;
  const T p = p0 + c.tensile_strength;  // p - p_t
  const T q2 = 1.5 * (s0 * s0 + s1 * s1 + s2 * s2);
  T t2;
  if (c.flow_stress_ratio == 1.0) {
    t2 = q2;
  } else {
    const double scale = val(p) * val(p) + val(x[3]) * val(x[3]);
    if (val(q2) <= 1e-24 * scale) {
      // On the hydrostatic axis the Lode angle is undefined; q^2 / g^2 is C1 there with
      // zero gradient whatever g, so any g in [K, 1] gives the same derivatives to O(q^2).
      const double g = 2 * c.flow_stress_ratio / (1 + c.flow_stress_ratio);
      t2 = q2 / (g * g);
    } else {
      using std::sqrt;
      const T q = sqrt(q2);
      // (r/q)^3 = (27/2) det(S) / q^3 = cos(3 theta), in [-1, 1].
      const T xi = 13.5 * s0 * s1 * s2 / (q2 * q);
      const T h = (1 + c.flow_stress_ratio) + (1 - c.flow_stress_ratio) * xi;
      t2 = q2 * h * h / (4 * c.flow_stress_ratio * c.flow_stress_ratio);
    }
  }
  const double b = val(p) > val(x[3]) ? c.beta : 1.0;
  const T d = p - x[3];
  using std::sqrt;
  return sqrt(d * d / (b * b) + t2 / (M * M)) - x[3];
}

}  // namespace

namespace {

/// The surface of eq. 33 with the slope M (the yield function's, or the plastic potential's).
YieldDerivatives surface_derivatives(const CamClayParams& c, const Vec3& tau, double a, bool autodiff, double M) {
  if (c.flow_stress_ratio == 1.0 && !autodiff) {
    // K = 1 in closed form: with d = p - a and S = d^2/b^2 + q^2/M^2, F = sqrt(S) - a,
    // grad F = g / sqrt(S) - e_a and hess F = (hess S / 2) / sqrt(S) - g g^T / sqrt(S)^3,
    // g = grad S / 2; dq^2/dtau_A = 3 s_A.
    const double p0 = -tau.sum() / 3;
    const Vec3 s = tau + p0 * Vec3::Ones();
    const double p = p0 + c.tensile_strength;  // p - p_t
    const double b2 = (p > a ? c.beta * c.beta : 1.0), M2 = M * M;
    const double d = p - a;
    const double S = d * d / b2 + 1.5 * s.squaredNorm() / M2;
    const double R = std::sqrt(S);
    YieldDerivatives y;
    y.F = R - a;
    if (R == 0) {  // at the centre of the ellipse (never on the surface): no direction
      y.F_a = -1;
      return y;
    }
    const Vec3 g = -d / (3 * b2) * Vec3::Ones() + 1.5 / M2 * s;
    const double ga = -d / b2;
    y.n = g / R;
    y.F_a = ga / R - 1;
    const Mat3 Stt = Mat3::Ones() / (9 * b2) + 1.5 / M2 * (Mat3::Identity() - Mat3::Ones() / 3);
    const double R3 = R * S;
    y.H = Stt / R - g * g.transpose() / R3;
    y.h = Vec3::Constant(1 / (3 * b2)) / R - g * ga / R3;
    return y;
  }
  AD2 x[4];
  const double v[4] = {tau[0], tau[1], tau[2], a};
  for (int i = 0; i < 4; ++i) {
    x[i].value() = AD1(v[i], Eigen::Matrix<double, 4, 1>::Unit(i));
    for (int j = 0; j < 4; ++j)
      x[i].derivatives()(j) = AD1(i == j ? 1.0 : 0.0, Eigen::Matrix<double, 4, 1>::Zero());
  }
  const AD2 F = yield_function(c, x, M);
  YieldDerivatives y;
  y.F = F.value().value();
  for (int i = 0; i < 3; ++i) {
    y.n[i] = F.value().derivatives()(i);
    for (int j = 0; j < 3; ++j) y.H(i, j) = F.derivatives()(i).derivatives()(j);
    y.h[i] = F.derivatives()(i).derivatives()(3);
  }
  y.F_a = F.value().derivatives()(3);
  return y;
}

}  // namespace

YieldDerivatives cam_clay_yield(const CamClayParams& c, const Vec3& tau, double a, bool autodiff) {
  return surface_derivatives(c, tau, a, autodiff, c.M);
}

YieldDerivatives cam_clay_potential(const CamClayParams& c, const Vec3& tau, double a, bool autodiff) {
  return surface_derivatives(c, tau, a, autodiff, c.potential_M());
}

namespace {

/// The surface's value and d/dtau only (one level of forward differentiation), at slope M.
void surface_gradient(const CamClayParams& c, const Vec3& tau, double a, double M, double& F, Vec3& n) {
  if (c.flow_stress_ratio == 1.0) {
    const YieldDerivatives y = surface_derivatives(c, tau, a, false, M);
    F = y.F;
    n = y.n;
    return;
  }
  AD1 x[4];
  const double v[4] = {tau[0], tau[1], tau[2], a};
  for (int i = 0; i < 4; ++i) x[i] = AD1(v[i], Eigen::Matrix<double, 4, 1>::Unit(i));
  const AD1 f = yield_function(c, x, M);
  F = f.value();
  n = f.derivatives().head<3>();
}

}  // namespace

PrincipalReturn cam_clay_return(const CamClayParams& c, const Vec3& e_trial, double eps_vol_pl_n, double R_n) {
  if (c.plastic && c.subloading_u > 0) return subloading_return(c, e_trial, eps_vol_pl_n, R_n);
  const CamClayParams::Elastic trial = c.elastic(e_trial, eps_vol_pl_n);
  PrincipalReturn r;
  r.e_elastic = e_trial;
  r.tau = trial.tau;
  r.D = trial.D;
  r.eps_vol_pl = eps_vol_pl_n;
  if (!c.plastic) return r;
  const double a_n = c.a(eps_vol_pl_n);
  const double x0[4] = {r.tau[0], r.tau[1], r.tau[2], a_n};
  if (yield_function(c, x0, c.M) <= 1e-12 * a_n) return r;
  // Phi is divided by the P-wave modulus (at the trial state) so that every residual is a
  // strain: the line search's merit function then weighs them alike.
  const double s = trial.D.diagonal().mean();

  using Vec5 = Eigen::Matrix<double, 5, 1>;
  using Mat5 = Eigen::Matrix<double, 5, 5>;
  Vec3 e = e_trial;
  double dl = 0, eps_vol_pl = eps_vol_pl_n;
  const Vec3 one = Vec3::Ones();
  const bool associated = c.potential_M() == c.M;
  Mat5 J;
  for (int it = 0; it < 60; ++it) {
    const double a = c.a(eps_vol_pl);
    const double ap = c.hardening.slope(eps_vol_pl) / (1 + c.beta);
    const CamClayParams::Elastic el = c.elastic(e, eps_vol_pl);
    const Mat3& C = el.D;
    const Vec3& tau = el.tau;
    const YieldDerivatives y = cam_clay_yield(c, tau, a);
    // The flow direction: the yield surface's normal, or the plastic potential's.
    const YieldDerivatives g = associated ? y : cam_clay_potential(c, tau, a);
    Vec5 R;
    R.head<3>() = e - e_trial + dl * g.n;
    R[3] = y.F / s;
    R[4] = eps_vol_pl - eps_vol_pl_n + dl * g.n.sum();
    // The plastic strain acts through the surface's size a and, with an elasticity tied to
    // the plastic state, through the stress at fixed elastic strain (el.dtau_dk; the terms
    // are added last so that without it they add exact zeros).
    const Vec3 dn_dk_tied = g.H * el.dtau_dk;
    J.setZero();
    J.topLeftCorner<3, 3>() = Mat3::Identity() + dl * g.H * C;
    J.block<3, 1>(0, 3) = g.n;
    J.block<3, 1>(0, 4) = dl * g.h * ap + dl * dn_dk_tied;
    J.block<1, 3>(3, 0) = (y.n.transpose() * C) / s;
    J(3, 4) = y.F_a * ap / s + y.n.dot(el.dtau_dk) / s;
    J.block<1, 3>(4, 0) = dl * one.transpose() * g.H * C;
    J(4, 3) = g.n.sum();
    J(4, 4) = 1 + dl * one.dot(g.h) * ap + dl * one.dot(dn_dk_tied);
    const double strain_tol = 1e-13 * std::max(1.0, e_trial.cwiseAbs().maxCoeff());
    // Phi cannot be resolved better than the round-off of the stress computed from
    // e = e_trial - dlambda n, i.e. (lambda + 2 mu) eps |e_trial|.
    const double phi_tol = 1e-12 * a + 8e-16 * C.diagonal().maxCoeff() * e_trial.cwiseAbs().maxCoeff();  // Pa
    if (R.head<3>().cwiseAbs().maxCoeff() < strain_tol && std::abs(y.F) < phi_tol &&
        std::abs(R[4]) < strain_tol) {
      r.iterations = it;
      r.plastic = true;
      r.e_elastic = e;
      r.tau = tau;
      r.eps_vol_pl = eps_vol_pl;
      r.dlambda = dl;
      // Algorithmic tangent: J dx = [I; 0; 0] de_trial.
      Eigen::Matrix<double, 5, 3> rhs = Eigen::Matrix<double, 5, 3>::Zero();
      rhs.topRows<3>() = Mat3::Identity();
      const Eigen::Matrix<double, 5, 3> dx = J.partialPivLu().solve(rhs);
      r.D = C * dx.topRows<3>() + el.dtau_dk * dx.row(4);
      return r;
    }
    // Newton step with backtracking on the residual norm (the trial may lie far outside
    // a small surface, and the hardening table has kinks).
    const Vec5 dx = J.partialPivLu().solve(-R);
    const auto residual_norm = [&](const Vec3& e1, double dl1, double k1) {
      double F1, G1;
      Vec3 n1;
      const Vec3 tau1 = c.elastic(e1, k1).tau;
      surface_gradient(c, tau1, c.a(k1), c.M, F1, n1);
      if (!associated) surface_gradient(c, tau1, c.a(k1), c.potential_M(), G1, n1);  // the flow's direction
      Vec5 R1;
      R1.head<3>() = e1 - e_trial + dl1 * n1;
      R1[3] = F1 / s;
      R1[4] = k1 - eps_vol_pl_n + dl1 * n1.sum();
      return R1.norm();
    };
    const double r0 = R.norm();
    double step = 1;
    bool decreased = false;
    for (int ls = 0; ls < 12 && !decreased; ++ls) {
      const double dl1 = std::max(0.0, dl + step * dx[3]);
      decreased = residual_norm(e + step * dx.head<3>(), dl1, eps_vol_pl + step * dx[4]) < (1 - 1e-4 * step) * r0;
      if (!decreased) step *= 0.5;
    }
    // Near convergence the merit function sits at round-off and cannot decrease: take the
    // full Newton step then.
    if (!decreased) step = 1;
    e += step * dx.head<3>();
    dl = std::max(0.0, dl + step * dx[3]);  // the consistency parameter is non-negative
    eps_vol_pl += step * dx[4];
  }
  FE2DEM_FAIL("Cam Clay return mapping did not converge in 60 iterations (trial elastic log "
              "strains "
              << std::setprecision(17) << e_trial[0] << " " << e_trial[1] << " " << e_trial[2]
              << ", plastic volumetric strain " << eps_vol_pl_n << ")");
}

double pressure(const Mat3& s) { return -s.trace() / 3; }

double mises(const Mat3& s) {
  const Mat3 d = s - s.trace() / 3 * Mat3::Identity();
  return std::sqrt(1.5 * (d.array() * d.array()).sum());
}

namespace {

/// (ln x - ln y)/(x - y), stable as x -> y (limit 1/y).
double log_divided_difference(double x, double y) {
  const double z = x / y - 1;
  if (std::abs(z) < 1e-4) return (1 - z / 2 + z * z / 3 - z * z * z / 4) / y;
  return std::log(x / y) / (x - y);
}

}  // namespace

HenckyCamClay::HenckyCamClay(std::shared_ptr<const CamClayParams> p)
    : p_(std::move(p)), eps_vol_pl_(p_->initial_plastic_strain), eps_vol_pl_trial_(eps_vol_pl_) {
  // The unstressed state lies on every subloading surface when there is no tensile
  // strength (the centre of similarity): R starts at its floor then.
  if (p_->plastic && p_->subloading_u > 0) R_ = R_trial_ = fe2dem::subloading_ratio(*p_, Vec3::Zero(), p_->a(eps_vol_pl_));
}

MaterialResponse HenckyCamClay::trial(const Mat3& F, double) {
  const double detF = F.determinant();
  FE2DEM_CHECK(detF > 0 && std::isfinite(detF),
               "deformation gradient with det F = " << detF << " (element inverted)");
  Mat3 b = F * Cp_inv_ * F.transpose();
  b = 0.5 * (b + b.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Mat3> es(b);
  const Vec3 lb = es.eigenvalues();
  const Mat3 Q = es.eigenvectors();
  Vec3 e_tr;
  for (int i = 0; i < 3; ++i) e_tr[i] = 0.5 * std::log(lb[i]);
  const PrincipalReturn ret = cam_clay_return(*p_, e_tr, eps_vol_pl_, R_);

  const Mat3 tau = Q * ret.tau.asDiagonal() * Q.transpose();
  const Mat3 Finv = F.inverse();
  MaterialResponse out;
  out.P = tau * Finv.transpose();
  out.plastic = ret.plastic;
  out.plastic_volumetric_strain = ret.eps_vol_pl;
  out.yield_size = p_->plastic ? p_->hardening.p_c(ret.eps_vol_pl) : NAN;
  // The energy of the elastic log strains per unit reference volume (tau = dpsi/de).
  out.stored_energy = p_->elastic_energy(ret.e_elastic, ret.eps_vol_pl);
  // The tangent waits for deferred_tangent(): the solver needs it only where it assembles a
  // Jacobian, not at a line search's trial points.
  out.tangent_deferred = true;
  last_ = Trial{Cp_inv_ * F.transpose(), Finv, Q, lb, e_tr, ret.tau, ret.D, tau};

  Vec3 be;
  for (int i = 0; i < 3; ++i) be[i] = std::exp(2 * ret.e_elastic[i]);
  Cp_inv_trial_ = Finv * (Q * be.asDiagonal() * Q.transpose()) * Finv.transpose();
  Cp_inv_trial_ = 0.5 * (Cp_inv_trial_ + Cp_inv_trial_.transpose()).eval();
  eps_vol_pl_trial_ = ret.eps_vol_pl;
  R_trial_ = ret.subloading_ratio;
  has_trial_ = true;
  return out;
}

Mat9 HenckyCamClay::deferred_tangent() {
  FE2DEM_CHECK(has_trial_, "deferred_tangent() without a trial");
  const Trial& t = last_;
  // d(ln b) in the eigenbasis of b is Gamma o (Q^T db Q) (Daleckii-Krein); the isotropic
  // function tau(e) acts with D on the diagonal and with the divided differences
  // (tau_A - tau_B)/(e_A - e_B) on the off-diagonal entries.
  Mat3 Gam, Theta = Mat3::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Gam(i, j) = i == j ? 1 / t.lb[i] : log_divided_difference(t.lb[i], t.lb[j]);
      if (i == j) continue;
      const double de = t.e_tr[i] - t.e_tr[j];
      Theta(i, j) = std::abs(de) < 1e-7 ? 0.5 * (t.D(i, i) - t.D(i, j) + t.D(j, j) - t.D(j, i))
                                        : (t.tau_p[i] - t.tau_p[j]) / de;
    }
  // For dF = e_k e_L^T: db = dF A + (dF A)^T with A = Cp^-1 F^T, so that
  // Q^T db Q = u_k w_L^T + w_L u_k^T with u_k = Q^T e_k and w_L = Q^T A^T e_L; and
  // d(F^-T) = -F^-T dF^T F^-T contributes -(tau F^-T e_L) (e_k^T F^-T).
  const Mat3 FinvT = t.Finv.transpose();
  const Mat3 U = t.Q.transpose();
  const Mat3 W = t.Q.transpose() * t.A.transpose();
  const Mat3 C = t.tau * FinvT, QtFinvT = t.Q.transpose() * FinvT;
  Mat9 dPdF;
  for (int k = 0; k < 3; ++k)
    for (int L = 0; L < 3; ++L) {
      const Mat3 M = U.col(k) * W.col(L).transpose();
      const Mat3 dep = 0.5 * Gam.cwiseProduct(M + M.transpose());
      Mat3 dtp = Theta.cwiseProduct(dep);
      dtp.diagonal() = t.D * dep.diagonal();
      const Mat3 dP = t.Q * dtp * QtFinvT - C.col(L) * FinvT.row(k);
      for (int i = 0; i < 3; ++i)
        for (int J = 0; J < 3; ++J) dPdF(voigt9(i, J), voigt9(k, L)) = dP(i, J);
    }
  return dPdF;
}

double HenckyCamClay::stiffness_scale() const {
  return p_->youngs_modulus_at(p_->plastic ? p_->hardening.p_c(eps_vol_pl_) : 0.0, eps_vol_pl_);
}

double HenckyCamClay::contact_modulus() const {
  const double E10 = 10 * stiffness_scale();
  if (!p_->plastic) return E10;
  const double H = p_->hardening.slope(eps_vol_pl_);
  return H > 0 ? std::min(H, E10) : E10;
}

void HenckyCamClay::commit() {
  FE2DEM_CHECK(has_trial_, "commit() without a trial");
  Cp_inv_ = Cp_inv_trial_;
  eps_vol_pl_ = eps_vol_pl_trial_;
  R_ = R_trial_;
}

void HenckyCamClay::pack(std::vector<double>& out) const {
  out.insert(out.end(), Cp_inv_.data(), Cp_inv_.data() + 9);
  out.push_back(eps_vol_pl_);
  if (p_->subloading_u > 0) out.push_back(R_);  // both sides know the material
}

const double* HenckyCamClay::unpack(const double* in, const double* end) {
  const std::ptrdiff_t n = p_->subloading_u > 0 ? 11 : 10;
  FE2DEM_CHECK(end - in >= n, "packed Cam Clay state is truncated");
  Cp_inv_ = Eigen::Map<const Mat3>(in);
  eps_vol_pl_ = in[9];
  if (n == 11) R_ = in[10];
  has_trial_ = false;
  return in + n;
}

}  // namespace fe2dem
