// SPDX-License-Identifier: MIT
// The yield surface from stress probes (lab/yield_surface.h): the bilinear yield point of an
// exactly bilinear curve, and a porous Cam Clay point (macro/'s, through `fe2dem probe`)
// consolidated, unloaded and probed in four directions: its yield points must lie on its own
// surface, the fit must return its beta and K, and the plastic flow past the yield points its
// plastic potential's slope.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "base/error.h"
#include "lab/yield_surface.h"
#include "tests/lab/camclay_measurements.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;

// eps = s / E below s_y = 3, and (s_y + 4 (s - s_y)) / E above: the break at 3 exactly.
TEST(YieldSurface, BilinearYieldPointOfAnExactlyBilinearCurve) {
  ProbeCurve c;
  for (int k = 0; k <= 10; ++k) {
    const double s = 0.5 * k, e = (s < 3 ? s : 3 + 4 * (s - 3)) / 100;
    c.p.push_back(1 + 0.6 * s);  // along the direction (0.6, 0.8) in (p, q)
    c.q.push_back(0.8 * s);
    c.eps_v.push_back(0.6 * e);
    c.eps_q.push_back(0.8 * e);
  }
  const YieldPoint y = bilinear_yield_point(c);
  ASSERT_TRUE(y.found) << y.why;
  EXPECT_NEAR(y.distance, 3, 1e-6);
  EXPECT_NEAR(y.p, 2.8, 1e-6);
  EXPECT_NEAR(y.q, 2.4, 1e-6);
  EXPECT_NEAR(y.compliance_ratio, 4, 1e-6);
  EXPECT_LT(y.rms, 1e-9);
  // A straight line has no yield point.
  for (int k = 0; k <= 10; ++k) c.eps_v[k] = 0.6 * 0.005 * k, c.eps_q[k] = 0.8 * 0.005 * k;
  EXPECT_FALSE(bilinear_yield_point(c).found);
}

// Porous Cam Clay (kappa 0.02 on e0 0.8, p_t = 2 MPa: nearly linear, as the DEM's unloading
// is), M = 0.9, beta = 0.6, K = 0.85, consolidated to 2.4 MPa and unloaded to 1.2 MPa, then
// probed from there towards (p, q) = (3.6, 0), (3.0, 0.9), (2.4, 1.8) and (2.4, -1.5) MPa in
// 24 steps. The bilinear method puts each yield point within 1.5 % of the probe's distance
// to the surface (0.3-0.7 % here: the branches are not quite straight, and the break falls
// between two rows), and the fit on the four points returns beta within 3 % (0.9 %), K
// within 1 % (0.1 %) and p_c within 0.5 % (0.15 %) of the model's.
TEST(YieldSurface, ProbesOfACamClayPointGiveItsBetaAndK) {
  const double M = 0.9, beta = 0.6, K = 0.85, pc = 2.4e6, a = pc / (1 + beta), p0 = 1.2e6;
  CamClayParams c;
  c.M = M, c.beta = beta, c.flow_stress_ratio = K;
  c.porous = PorousElasticity{0.02, 0.8, 2.0e6, 1.0e8};
  c.hardening = HardeningTable({0, 0.05, 0.1, 0.2}, {1.0e5, 1.0e6, 4.0e6, 2.0e7}, "test");
  const std::vector<std::pair<double, double>> targets = {{3.6e6, 0}, {3.0e6, 0.9e6}, {2.4e6, 1.8e6}, {2.4e6, -1.5e6}};
  const std::vector<ProbeCurve> curves =
      test::camclay_yield_probes(c, pc, p0, targets, 24, fs::temp_directory_path() / "fe2dem_yield_surface");
  std::vector<YieldPoint> points;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const ProbeCurve& c = curves[i];
    EXPECT_NEAR(c.p.front(), p0, 1e-2);
    EXPECT_NEAR(c.p.back(), targets[i].first, 1e-2);
    EXPECT_NEAR(c.q.back(), targets[i].second, 1e-2);
    const YieldPoint y = bilinear_yield_point(c);
    ASSERT_TRUE(y.found) << "probe " << i << ": " << y.why;
    // The exact crossing: the ray's distance u where the model's size equals a.
    const double dp = targets[i].first - p0, dq = targets[i].second, len = std::hypot(dp, dq);
    double lo = 0, hi = 1;
    for (int it = 0; it < 100; ++it) {
      const double u = 0.5 * (lo + hi);
      (cam_clay_meridian_size(p0 + u * dp, u * dq, a, M, beta, K, 0) < a ? lo : hi) = u;
    }
    EXPECT_NEAR(y.distance, lo * len, 0.015 * lo * len) << "probe " << i;
    points.push_back(y);
  }
  const YieldSurfaceFit f = fit_yield_surface(points, M, 0);
  EXPECT_TRUE(f.beta_identified);
  EXPECT_TRUE(f.K_identified);
  EXPECT_FALSE(f.beta_at_bound);
  EXPECT_FALSE(f.K_at_bound);
  EXPECT_NEAR(f.beta, beta, 0.03 * beta);
  EXPECT_NEAR(f.K, K, 0.01 * K);
  EXPECT_NEAR(f.p_c, pc, 0.005 * pc);
  // With p_c known (the consolidation's 2.4 MPa), beta and K alone from the three sheared
  // probes: K takes the extension point's 0.5 % alone (1.1 % here).
  const YieldSurfaceFit g = fit_yield_surface({points[1], points[2], points[3]}, M, 0, pc);
  EXPECT_NEAR(g.beta, beta, 0.03 * beta);
  EXPECT_NEAR(g.K, K, 0.02 * K);
  EXPECT_NEAR(g.p_c, pc, 1e-6 * pc);
  EXPECT_THROW(fit_yield_surface({points[0]}, M, 0), Error);
}

// The same point with its plastic potential's slope flow_M hidden (the associated 0.9, a
// steeper 1.6 and a flatter 0.6), probed in 48 steps: the yield points are the surface's
// whatever the flow, the plastic flow past them turns with flow_M, and the flow's angles
// give flow_M back within 3 % (1.0-1.6 % low: the flow of a step is the normal at its end,
// half a row beyond where it is read; 3.4-4 % at 24 steps, 0.4-0.7 % at 96), where
// associated flow misses the angles by 16-21 degrees.
TEST(YieldSurface, ProbesOfANonAssociatedCamClayPointGiveItsFlowSlope) {
  const double M = 0.9, beta = 0.6, K = 0.85, pc = 2.4e6, p0 = 1.2e6;
  CamClayParams c;
  c.M = M, c.beta = beta, c.flow_stress_ratio = K;
  c.porous = PorousElasticity{0.02, 0.8, 2.0e6, 1.0e8};
  c.hardening = HardeningTable({0, 0.05, 0.1, 0.2}, {1.0e5, 1.0e6, 4.0e6, 2.0e7}, "test");
  const std::vector<std::pair<double, double>> targets = {{3.6e6, 0}, {3.0e6, 0.9e6}, {2.4e6, 1.8e6}, {2.4e6, -1.5e6}};
  for (const double flow_M : {0.0, 1.6, 0.6}) {
    SCOPED_TRACE(testing::Message() << "flow_M " << flow_M);
    c.flow_M = flow_M;
    const std::vector<ProbeCurve> curves =
        test::camclay_yield_probes(c, pc, p0, targets, 48, fs::temp_directory_path() / "fe2dem_yield_flow");
    std::vector<YieldPoint> points;
    for (const ProbeCurve& curve : curves) {
      points.push_back(bilinear_yield_point(curve));
      ASSERT_TRUE(points.back().found) << points.back().why;
    }
    const YieldSurfaceFit s = fit_yield_surface(points, M, 0, pc);
    EXPECT_NEAR(s.beta, beta, 0.03 * beta);
    EXPECT_NEAR(s.K, K, 0.02 * K);
    // The isotropic probe flows along eps_v.
    EXPECT_NEAR(flow_angle(points[0]), 0, 1e-6);
    const FlowSlopeFit f = fit_flow_slope(points, s, M, 0);
    const double Mg = c.potential_M();
    EXPECT_TRUE(f.identified);
    EXPECT_FALSE(f.at_bound);
    EXPECT_EQ(f.sheared_points, 3);
    EXPECT_NEAR(f.flow_M, Mg, 0.03 * Mg);
    EXPECT_LT(f.rms_angle_deg, 0.9);
    if (flow_M > 0) EXPECT_GT(f.rms_angle_associated_deg, 14);
  }
  EXPECT_THROW(fit_flow_slope({}, YieldSurfaceFit{}, M, 0), Error);
}

}  // namespace
}  // namespace fe2dem
