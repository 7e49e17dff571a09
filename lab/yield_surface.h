// SPDX-License-Identifier: MIT
#pragma once
// The yield surface from stress probes (docs/compare.md, "Yield points"): a point
// consolidated and unloaded, then loaded along a straight axisymmetric stress path in
// (p, q) (`fe2dem probe`, `kind: stress`), yields where its compliance along the probe
// jumps; the yield points of several probe directions give Cam Clay's wet-side shape beta
// and, with probes in triaxial extension, Abaqus's K. The arithmetic on the probes' curves,
// so it can be checked on any data (a Cam Clay point's own probes: tests/lab).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fe2dem {

class CsvTable;

/// One probe: compressive mean Cauchy stress p, deviator q = sigma_lateral - sigma_axial
/// (> 0 in triaxial compression), and the work-conjugate log strains from the probe's start
/// (compression positive): eps_v = -ln det F, eps_q = (2/3)(-ln F_zz + (ln F_xx + ln F_yy)/2).
struct ProbeCurve {
  std::vector<double> p, q, eps_v, eps_q;
};

/// The curve of segment `segment` (1-based, as probe.csv numbers them; its start is the
/// previous segment's last row) of a probe.csv (columns F11 F22 F33 sxx syy szz segment).
/// Throws naming the file when the segment has fewer than 2 rows.
ProbeCurve probe_curve(const CsvTable& probe_csv, int segment);

struct YieldPoint {
  bool found = false;        ///< a compliance jump inside the probe (not at its ends)
  double p = 0, q = 0;       ///< the stress at the yield point, Pa
  double distance = 0;       ///< from the probe's start in (p, q), Pa
  double compliance_ratio = 0;  ///< the post-yield slope over the pre-yield one
  double rms = 0;            ///< of the bilinear fit, in strain
  /// The plastic flow past the break: the slopes d eps_v / ds and d eps_q / ds over the
  /// `past` rows after the break less their slopes over as many rows before it (the
  /// probe's own elastic tangent for the same stress direction), per Pa of stress distance
  /// s; and the stress where that direction is taken, midway along the rows past the break.
  double plastic_v = 0, plastic_q = 0;
  double flow_p = 0, flow_q = 0;
  std::string why;           ///< when not found
};

/// The yield point of a probe by the bilinear method: along the probe direction d (start to
/// end in (p, q), unit), the conjugate strain eps_d = d_p eps_v + d_q eps_q against the
/// stress distance s is fitted by two straight lines joined at s_y (least squares over s_y);
/// the yield point is at s_y. The post-yield branch curves (hardening; softening towards the
/// critical state), so the second line is then refitted on the `past` rows after the break
/// only, until the break stays (its tangent there, not a chord). Found when s_y is inside
/// the probe with at least two rows on either side and the slope grows past it by
/// `min_ratio` or more.
YieldPoint bilinear_yield_point(const ProbeCurve& c, int past = 4, double min_ratio = 1.5);

/// The angle of the plastic flow (plastic_v, plastic_q) from the eps_v axis towards eps_q, in
/// degrees (a uniaxial strain's is 33.7, a critical state's 90).
double flow_angle(const YieldPoint& y);

/// Cam Clay's yield size on the triaxial meridians (macro/material/cam_clay.h, Abaqus's
/// form): sqrt((p + X - a)^2 / b^2 + t^2 / M^2) with b = beta on the wet side (p + X > a),
/// 1 on the dry side, and t = q in compression (q >= 0), |q| / K in extension.
double cam_clay_meridian_size(double p, double q, double a, double M, double beta, double K, double X);

struct YieldSurfaceFit {
  double a = 0, beta = 1, K = 1;  ///< surface size (Pa), wet-side shape, extension ratio
  double p_c = 0;                 ///< the isotropic yield pressure a (1 + beta) - X, Pa
  double rms = 0;                 ///< RMS of (size / a - 1) over the points
  bool beta_identified = false;   ///< a compression point on the wet side with q > 0
  bool K_identified = false;      ///< a point in extension
  bool beta_at_bound = false, K_at_bound = false;
};

/// a, beta (in [0.05, 20]) and K (in [0.778, 1], Abaqus's convexity bound; 1 unless a point
/// is in extension) minimising the squared relative sizes (size / a - 1) over the yield
/// points, with M and the tensile strength X given (the critical state's). With the
/// isotropic yield pressure p_c known (> 0: the preconsolidation of probes consolidated
/// and unloaded), a = (p_c + X) / (1 + beta) and only beta and K are fitted (one point is
/// then enough). Throws fe2dem::Error when too few points are given.
YieldSurfaceFit fit_yield_surface(const std::vector<YieldPoint>& points, double M, double X, double p_c = 0);

/// The isotropic size a of the Cam Clay surface of shape (M, beta, K, X) through the stress
/// (p, q): cam_clay_meridian_size(p, q, a, ...) = a (one root: the difference falls with a).
double cam_clay_size_through(double p, double q, double M, double beta, double K, double X);

struct FlowSlopeFit {
  double flow_M = 0;                ///< the plastic potential's slope (cam_clay.h's flow_M)
  double rms_angle_deg = 0;             ///< RMS of the flow angles' misfit at flow_M, degrees
  double rms_angle_associated_deg = 0;  ///< the same with flow_M = M (associated flow)
  int sheared_points = 0;           ///< points with |q| > 0.05 (p + X): they identify flow_M
  bool identified = false, at_bound = false;
};

/// The slope M_g of Cam Clay's plastic potential (macro/material/cam_clay.h: the surface's
/// ellipse, the same centre and shape, with M_g in place of M) whose normal at each yield
/// point's flow stress (flow_p, flow_q) points closest in angle to its measured plastic flow
/// (plastic_v, plastic_q): least squares of the angles, M_g in [0.1, 10] M. The potential's
/// centre is that of the surface of `surface`'s shape through the flow stress (the point
/// has hardened past its yield point). An isotropic point's flow is volumetric whatever M_g:
/// identified with a sheared point. Throws fe2dem::Error without points.
FlowSlopeFit fit_flow_slope(const std::vector<YieldPoint>& points, const YieldSurfaceFit& surface, double M, double X);

}  // namespace fe2dem
