// Luding's normal law against its closed forms (thesis eqs. 17-19).
#include "micro/contact/luding_normal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace fe2dem {
namespace {

LudingNormalParams params() {
  LudingNormalParams p;
  p.k1 = 2e6;
  p.k2_max = 1e7;
  p.kc = 2e6;
  p.phi = 0.1;
  p.gamma = 0;
  return p;
}

TEST(LudingNormal, EqualStiffnessesGiveLinearSpringDashpot) {
  LudingNormalParams p;
  p.k1 = p.k2_max = 5e6;
  p.kc = 1e6;  // meaningless when k1 = k2*
  p.phi = 0.3;
  p.gamma = 0.7;
  NormalHistory h;
  for (double delta : {1e-6, 3e-5, 2e-4, 5e-5, 1e-7}) {
    for (double rate : {-2.0, 0.0, 1.5}) {
      const NormalForce f = luding_normal_force(p, delta, rate, 0.004, 0.003, h);
      EXPECT_DOUBLE_EQ(f.total, 5e6 * delta + 0.7 * rate);
      EXPECT_DOUBLE_EQ(luding_normal_energy(p, delta, p.delta_star(0.004, 0.003), h),
                       0.5 * 5e6 * delta * delta);
    }
  }
}

TEST(LudingNormal, DeltaStarAndK2Interpolation) {
  const LudingNormalParams p = params();
  const double a1 = 0.004, a2 = 0.002;
  const double dstar = p.delta_star(a1, a2);
  EXPECT_DOUBLE_EQ(dstar, 1e7 / (1e7 - 2e6) * 0.1 * 2 * a1 * a2 / (a1 + a2));
  EXPECT_DOUBLE_EQ(p.delta_star(a1, HUGE_VAL), 1e7 / 8e6 * 0.1 * 2 * a1);  // wall limit
  EXPECT_DOUBLE_EQ(p.k2(0.5 * dstar, dstar), 2e6 + 8e6 * 0.5);
  EXPECT_DOUBLE_EQ(p.k2(2 * dstar, dstar), 1e7);
}

// Load to delta_max, unload to zero: the path of eq. 17 point by point.
TEST(LudingNormal, LoadingUnloadingAndAdhesiveBranch) {
  const LudingNormalParams p = params();
  const double dstar = p.delta_star(0.004, 0.004);
  const double dmax = 0.4 * dstar;
  const double k2 = p.k1 + (p.k2_max - p.k1) * 0.4;
  const double delta0 = dmax * (1 - p.k1 / k2);
  NormalHistory h;
  const int n = 400;
  for (int i = 1; i <= n; ++i) {
    const double d = dmax * i / n;
    EXPECT_NEAR(luding_normal_force(p, d, 0, 0.004, 0.004, h).total, p.k1 * d, 1e-9 * p.k1 * dmax);
  }
  EXPECT_DOUBLE_EQ(h.delta_max, dmax);
  double f_min = 0, d_at_min = 0;
  for (int i = n; i >= 1; --i) {
    const double d = dmax * i / n;
    const double f = luding_normal_force(p, d, 0, 0.004, 0.004, h).total;
    const double expected = std::max(k2 * (d - delta0), -p.kc * d);
    // Above the adhesive line the unloading branch is exact.
    if (k2 * (d - delta0) > -p.kc * d) EXPECT_NEAR(f, expected, 1e-9 * p.k1 * dmax);
    if (f < f_min) {
      f_min = f;
      d_at_min = d;
    }
  }
  // Pull-off: the largest attraction where the k2 line meets -kc delta.
  const double d_min = k2 * delta0 / (k2 + p.kc);
  EXPECT_NEAR(d_at_min, d_min, dmax / n);
  EXPECT_NEAR(f_min, -p.kc * d_min, p.kc * dmax / n);
}

TEST(LudingNormal, ReloadingFromTheAdhesiveBranchIsContinuous) {
  const LudingNormalParams p = params();
  const double dstar = p.delta_star(0.004, 0.004);
  NormalHistory h;
  const double dmax = 0.6 * dstar;
  luding_normal_force(p, dmax, 0, 0.004, 0.004, h);
  const double d_low = 0.05 * dmax;  // well on the adhesive branch
  const double f_low = luding_normal_force(p, d_low, 0, 0.004, 0.004, h).total;
  EXPECT_DOUBLE_EQ(f_low, -p.kc * d_low);
  EXPECT_LT(h.delta_max, dmax);  // delta_max was lowered to keep reloading continuous
  // A small reload step moves along the k2(delta_max) line from the current point.
  const double k2 = p.k2(h.delta_max, dstar);
  const double f_up = luding_normal_force(p, d_low * 1.01, 0, 0.004, 0.004, h).total;
  EXPECT_NEAR(f_up, f_low + k2 * 0.01 * d_low, 1e-9 * std::abs(f_low));
}

TEST(LudingNormal, BeyondDeltaStarSlopeIsK2Star) {
  const LudingNormalParams p = params();
  const double dstar = p.delta_star(0.004, 0.004);
  NormalHistory h;
  const double f_star = luding_normal_force(p, dstar, 0, 0.004, 0.004, h).total;
  EXPECT_NEAR(f_star, p.k1 * dstar, 1e-9 * p.k1 * dstar);
  const double f_beyond = luding_normal_force(p, 1.5 * dstar, 0, 0.004, 0.004, h).total;
  EXPECT_NEAR(f_beyond - f_star, p.k2_max * 0.5 * dstar, 1e-9 * f_star);
  // Unloading from beyond delta*: the same k2* line.
  const double f_back = luding_normal_force(p, 1.2 * dstar, 0, 0.004, 0.004, h).total;
  EXPECT_NEAR(f_beyond - f_back, p.k2_max * 0.3 * dstar, 1e-9 * f_star);
}

TEST(LudingNormal, ConstantK2VariantUnloadsWithK2Star) {
  LudingNormalParams p = params();
  p.constant_k2 = true;
  const double dstar = p.delta_star(0.004, 0.004);
  EXPECT_TRUE(std::isinf(dstar));
  NormalHistory h;
  luding_normal_force(p, 1e-3, 0, 0.004, 0.004, h);
  const double f = luding_normal_force(p, 0.9e-3, 0, 0.004, 0.004, h).total;
  EXPECT_NEAR(f, p.k1 * 1e-3 - p.k2_max * 0.1e-3, 1e-6);
}

}  // namespace
}  // namespace fe2dem
