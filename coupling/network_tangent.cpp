// SPDX-License-Identifier: MIT
#include "coupling/network_tangent.h"

#include <Eigen/SparseCore>
#include <Eigen/UmfPackSupport>
#include <cmath>
#include <vector>

#include "base/error.h"

namespace fe2dem {

namespace {

using Mat3x12 = Eigen::Matrix<double, 3, 12>;
using Mat3x9 = Eigen::Matrix<double, 3, 9>;

Mat3 skew(const Vec3& n) {
  Mat3 s;
  s << 0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0;
  return s;
}

}  // namespace

NetworkTangent network_tangent(const System& s, bool affine, double regularisation,
                               const std::vector<char>* loading) {
  FE2DEM_CHECK(s.cell, "the network tangent needs a periodic cell");
  const Particles& P = s.particles;
  const std::size_t n_part = P.size();
  const ContactLaw& law = s.particle_law;

  // Particles in the network and their dof blocks.
  std::vector<int> contacts_of(n_part, 0);
  for (const ParticlePair& p : s.pairs())
    if (p.touching) ++contacts_of[p.i], ++contacts_of[p.j];
  NetworkTangent out;
  std::vector<int> block(n_part, -1);
  for (std::size_t i = 0; i < n_part; ++i) {
    if (contacts_of[i] > 0) block[i] = out.active_particles++;
    if (contacts_of[i] < 2) ++out.rattlers;
  }
  const int n = 6 * out.active_particles;

  std::vector<Eigen::Triplet<double>> A_ff;
  Eigen::MatrixXd A_fG = Eigen::MatrixXd::Zero(n, 9);
  Eigen::MatrixXd S_q = Eigen::MatrixXd::Zero(9, n);
  Mat9 S_G = Mat9::Zero();
  double k_sum = 0;

  const Mat3 I = Mat3::Identity();
  FE2DEM_CHECK(!loading || loading->size() == s.pairs().size(),
               "network tangent: " << loading->size() << " loading flags for " << s.pairs().size() << " pairs");
  for (std::size_t c = 0; c < s.pairs().size(); ++c) {
    const ParticlePair& p = s.pairs()[c];
    if (!p.touching) continue;
    ++out.contacts;
    const Vec3 r = s.branch(p);
    const double d = r.norm();
    const Vec3 nrm = r / d;
    const Mat3 nn = nrm * nrm.transpose(), Pt = I - nn, nx = skew(nrm);
    const double a_i = P.radius[p.i], a_j = P.radius[p.j];
    const ContactLevers lever = contact_levers<false>(a_i, a_j, p.delta);
    const double ai = lever.i, aj = lever.j;
    const Vec3& f = p.force;

    const double kn = luding_normal_slope(law.normal, p.history.normal, p.delta, a_i, a_j,
                                   loading ? int((*loading)[c]) : -1);
    k_sum += std::abs(kn);
    const Mat3 N = -kn * nn + (p.fn / d) * Pt;
    Mat3 Md = Mat3::Zero(), S = Mat3::Zero();
    if (law.sliding.active()) {
      const double kt = law.sliding.k;
      const Vec3 ft = f - f.dot(nrm) * nrm;
      if (p.history.sliding.sliding && ft.norm() > 0) {
        // Coulomb's return: the limit follows the normal force, the spring acts across.
        const Vec3 t = ft.normalized();
        const bool shifted = law.adhesion_in_friction && !law.normal.is_linear();
        const double k_limit = kn + (shifted ? law.normal.kc : 0.0);
        Md = -kt * (Pt - t * t.transpose());
        S = -law.sliding.mu_dynamic * k_limit * t * nrm.transpose();
      } else {
        Md = -kt * Pt;
      }
    }
    // Rolling and torsion springs (sticking only) on the relative rotation.
    Mat3 Q = Mat3::Zero();
    const double a_red = ai * aj / (ai + aj);
    if (law.rolling.active() && !p.history.rolling.sliding) Q -= law.rolling.k * a_red * a_red * Pt;
    if (law.torsion.active() && !p.history.torsion.sliding) Q -= law.torsion.k * a_red * a_red * nn;

    // Kinematics of the local dofs [u_i, theta_i, u_j, theta_j] and of G.
    Mat3x12 Br = Mat3x12::Zero(), Bd = Mat3x12::Zero(), Bt = Mat3x12::Zero();
    Br.block<3, 3>(0, 0) = I;
    Br.block<3, 3>(0, 6) = -I;
    Bd = Br;
    Bd.block<3, 3>(0, 3) = ai * nx;
    Bd.block<3, 3>(0, 9) = aj * nx;
    Bt.block<3, 3>(0, 3) = I;
    Bt.block<3, 3>(0, 9) = -I;
    Mat3x9 BG = Mat3x9::Zero();  // (G r)_a = G_ab r_b
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) BG(a, voigt9(a, b)) = r[b];

    const Mat3x12 Af = (N + S) * Br + Md * Bd, At = S * Br + Md * Bd, AQ = Q * Bt;
    const Mat3x9 AfG = (N + S + Md) * BG, AtG = (S + Md) * BG;
    Eigen::Matrix<double, 12, 12> local;
    Eigen::Matrix<double, 12, 9> localG;
    local << Af, -ai * nx * At + AQ, -Af, -aj * nx * At - AQ;
    localG << AfG, -ai * nx * AtG, -AfG, -aj * nx * AtG;

    const int bi = 6 * block[p.i], bj = 6 * block[p.j];
    const auto dof = [&](int m) { return m < 6 ? bi + m : bj + m - 6; };
    for (int m = 0; m < 12; ++m) {
      for (int c = 0; c < 12; ++c)
        if (local(m, c) != 0) A_ff.emplace_back(dof(m), dof(c), local(m, c));
      A_fG.row(dof(m)) += localG.row(m);
    }
    // sigma V = -sum f (x) r:  d(sigma V)_ab = -(df_a r_b + f_a dr_b).
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const int row = voigt9(a, b);
        for (int m = 0; m < 12; ++m) {
          const double v = -(Af(a, m) * r[b] + f[a] * Br(b, m));
          if (v != 0) S_q(row, dof(m)) += v;
        }
        S_G.row(row) -= AfG.row(a) * r[b] + f[a] * BG.row(b);
      }
  }
  out.dsigmaV_dG = S_G;
  if (affine || n == 0) return out;

  // Regularisation: a small spring to ground on every dof, scaled by the mean contact
  // stiffness (translations) and by k a^2 (rotations).
  const double k_mean = k_sum / out.contacts;
  for (std::size_t i = 0; i < n_part; ++i) {
    if (block[i] < 0) continue;
    const double a = P.radius[i];
    for (int m = 0; m < 6; ++m)
      A_ff.emplace_back(6 * block[i] + m, 6 * block[i] + m,
                        -regularisation * k_mean * (m < 3 ? 1.0 : a * a));
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(A_ff.begin(), A_ff.end());
  A.makeCompressed();
  // UMFPACK (SuiteSparse, as PETSc ships it): on the 1000-particle RVE it factorises and
  // solves in 0.47 s where Eigen's SparseLU with COLAMD takes 0.94 s (docs/fe2.md).
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  FE2DEM_CHECK(lu.info() == Eigen::Success, "the contact network's stiffness could not be factorised ("
                                                << out.contacts << " contacts, " << out.active_particles
                                                << " particles)");
  const Eigen::MatrixXd X = lu.solve(A_fG);
  out.dsigmaV_dG = S_G - S_q * X;
  return out;
}

Mat9 first_piola_tangent(const Mat9& dsigmaV_dG, const Mat3& sigma, const Mat3& F, double V,
                         double V0) {
  const Mat3 Fi = F.inverse();
  const Mat3 tau = sigma * (V / V0);
  // dP_aJ/dG_cd = d(sigma V)_ab/dG_cd Fi_Jb / V0 - tau_ad Fi_Jc.
  Mat9 dPdG = Mat9::Zero();
  for (int a = 0; a < 3; ++a)
    for (int J = 0; J < 3; ++J)
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d) {
          double v = -tau(a, d) * Fi(J, c);
          for (int b = 0; b < 3; ++b) v += dsigmaV_dG(voigt9(a, b), voigt9(c, d)) * Fi(J, b) / V0;
          dPdG(voigt9(a, J), voigt9(c, d)) = v;
        }
  // dG_cd/dF_kL = delta_ck Fi_Ld.
  Mat9 dPdF = Mat9::Zero();
  for (int row = 0; row < 9; ++row)
    for (int k = 0; k < 3; ++k)
      for (int L = 0; L < 3; ++L)
        for (int d = 0; d < 3; ++d) dPdF(row, voigt9(k, L)) += dPdG(row, voigt9(k, d)) * Fi(L, d);
  return dPdF;
}

Mat9 spatial_tangent(const Mat3& P, const Mat9& dPdF, const Mat3& F) {
  const double J = F.determinant();
  const Mat3 PFt = P * F.transpose();
  const Mat3 sigma = PFt / J;
  Mat9 c = Mat9::Zero();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) {
          double v = (b == k ? PFt(a, d) : 0.0);
          for (int I = 0; I < 3; ++I)
            for (int L = 0; L < 3; ++L) v += dPdF(voigt9(a, I), voigt9(k, L)) * F(d, L) * F(b, I);
          c(voigt9(a, b), voigt9(k, d)) = v / J - (k == d ? sigma(a, b) : 0.0);
        }
  return c;
}

Eigen::Matrix<double, 6, 6> voigt6(const Mat9& c) {
  constexpr int ij[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  Eigen::Matrix<double, 6, 6> v;
  for (int I = 0; I < 6; ++I)
    for (int J = 0; J < 6; ++J) {
      const auto [a, b] = ij[I];
      const auto [k, l] = ij[J];
      const double rows_kl = 0.5 * (c(voigt9(a, b), voigt9(k, l)) + c(voigt9(b, a), voigt9(k, l)));
      const double rows_lk = 0.5 * (c(voigt9(a, b), voigt9(l, k)) + c(voigt9(b, a), voigt9(l, k)));
      v(I, J) = k == l ? rows_kl : 0.5 * (rows_kl + rows_lk);
    }
  return v;
}

}  // namespace fe2dem
