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

}  // namespace fe2dem
