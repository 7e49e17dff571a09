// SPDX-License-Identifier: MIT
#pragma once
// Cam Clay materials and checks shared by the material-point tests.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "macro/material/cam_clay.h"

namespace fe2dem {
namespace cam_clay_test {

// Table 7 of the thesis (engineering volumetric strain, Cauchy pressure in Pa).
const std::vector<double> kTable7Eps = {0.000, 0.007, 0.028, 0.061, 0.100, 0.143,
                                        0.184, 0.220, 0.248, 0.265, 0.271};
const std::vector<double> kTable7Pc = {5.084e3, 1.327e5, 3.202e5, 8.315e5, 2.161e6, 4.586e6,
                                       8.934e6, 1.411e7, 1.907e7, 2.278e7, 2.418e7};

inline std::shared_ptr<CamClayParams> params(double E, double nu, double M, double beta, double K) {
  auto p = std::make_shared<CamClayParams>();
  p->youngs_modulus = E;
  p->nu = nu;
  p->M = M;
  p->beta = beta;
  p->flow_stress_ratio = K;
  p->hardening = HardeningTable(kTable7Eps, kTable7Pc, "table 7");
  p->validate("test");
  return p;
}

/// Table 7's M = 0.6 with porous elasticity (kappa = 0.02, e0 = 0.8, p_t = 2 kPa) at
/// constant Poisson's ratio 0.3, or at constant shear modulus G when G > 0.
inline std::shared_ptr<CamClayParams> porous_params(double G = 0, double beta = 1, double K = 1) {
  auto p = params(1, 0.3, 0.6, beta, K);
  p->youngs_modulus = 0;
  p->porous = PorousElasticity{0.02, 0.8, 2e3, G};
  p->validate("test");
  return p;
}

inline Mat3 kirchhoff(const MaterialResponse& r, const Mat3& F) { return r.P * F.transpose(); }

/// A trial with its (deferred) tangent filled in.
inline MaterialResponse trial_with_tangent(HenckyCamClay& m, const Mat3& F) {
  MaterialResponse r = m.trial(F, 1);
  EXPECT_TRUE(r.tangent_deferred);
  r.dPdF = m.deferred_tangent();
  return r;
}

inline double tangent_error(HenckyCamClay m, const Mat3& F) {
  const MaterialResponse r = trial_with_tangent(m, F);
  Mat9 fd;
  for (int k = 0; k < 3; ++k)
    for (int L = 0; L < 3; ++L) {
      const double h = 1e-7;
      Mat3 Fp = F, Fm = F;
      Fp(k, L) += h;
      Fm(k, L) -= h;
      const Mat3 dP = (m.trial(Fp, 1).P - m.trial(Fm, 1).P) / (2 * h);
      for (int i = 0; i < 3; ++i)
        for (int J = 0; J < 3; ++J) fd(voigt9(i, J), voigt9(k, L)) = dP(i, J);
    }
  return (r.dPdF - fd).norm() / fd.norm();
}

inline Mat3 deformation(double vol, double shear, double rot) {
  // A compaction, a non-axisymmetric stretch and a rotation: no two principal values equal.
  Mat3 U;
  U << std::exp(-vol / 3 + shear), 0.3 * shear, 0, 0.3 * shear, std::exp(-vol / 3 - 0.4 * shear),
      0.1 * shear, 0, 0.1 * shear, std::exp(-vol / 3 - 0.6 * shear);
  const Mat3 R = Eigen::AngleAxisd(rot, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  return R * U;
}

}  // namespace cam_clay_test
}  // namespace fe2dem
