// SPDX-License-Identifier: MIT
#pragma once
// Modified Cam Clay in the form of Abaqus's "critical state (clay) plasticity" (thesis
// section 6.1): yield surface of eq. 33 in the p-t plane,
//     (1/b^2) (p/a - 1)^2 + (t/(M a))^2 - 1 = 0,  b = beta for p > a (wet side), 1 otherwise,
// t = q/g with g = 2K / (1 + K + (1 - K)(r/q)^3) (eq. 36), a = p_c / (1 + beta) (eq. 39),
// optionally shifted by a hydrostatic tensile strength X as Abaqus's tension hardening does
// (p - p_t in place of p, p_t = -X, a = (p_c - p_t) / (1 + beta)),
// associated flow, p_c tabulated against the plastic volumetric strain; linear elasticity
// (the thesis's) or Abaqus's porous elasticity (pressure-dependent bulk modulus,
// `PorousElasticity`).
//
// Finite strain (Simo's exponential map): Hencky elastic strain e = 1/2 ln b_e with the
// Kirchhoff stress tau = lambda tr(e) I + 2 mu e; the plastic flow is integrated with the
// exponential map, so the return mapping is the small-strain one on the principal values of
// the trial elastic log strain (backward Euler, local Newton). The stresses p, q, r of the
// yield function are the Kirchhoff ones; p is compression positive, the plastic volumetric
// strain compaction positive. The tangent is the algorithmic (consistent) one.
#include <memory>
#include <optional>
#include <string>

#include "macro/material/material_point.h"
#include "macro/material/hardening.h"
#include "base/types.h"

namespace fe2dem {

/// Abaqus's porous elasticity ("Elastic behavior of porous materials") in logarithmic
/// strains, hyperelastic: with e_v = tr e the elastic volumetric log strain (extension
/// positive) and e_dev its deviator, psi = psi_v(e_v) + G e_dev:e_dev, where psi_v gives
///     (kappa / (1 + e0)) ln((p + p_t) / p_t) = -e_v,  i.e.  p = p_t (exp(-e_v / kappa_hat) - 1)
/// at zero shear (kappa_hat = kappa / (1 + e0)): unloading is a straight line of slope
/// -kappa_hat in the ln V - ln(p + p_t) plane and the bulk modulus K = (p + p_t) / kappa_hat
/// grows with the pressure. Abaqus writes J_el - 1 where this has ln J_el (the same to
/// first order). The unstressed state is the reference (p_0 = 0), so the elastic tensile
/// limit p_t must be positive: the unstressed material's bulk modulus is p_t / kappa_hat.
/// The shear modulus G is constant, or proportional to K at constant Poisson's ratio,
/// G = 3 (1 - 2 nu) / (2 (1 + nu)) p_t exp(-e_v / kappa_hat) / kappa_hat: from the
/// potential, which adds (G / kappa_hat) e_dev:e_dev to the pressure (the coupling that
/// keeps the law conservative, as in Houlsby's and Borja's hyperelastic Cam Clay; convex
/// while q / (p + p_t) < sqrt(6 c), c = G / K: near the critical state line for usual M,
/// not on the dry side of a large surface at p ~ p_t). Abaqus's constant-nu option is
/// hypoelastic instead.
///
/// Tied to the plastic state (fe2dem's extension, for a packing whose unloading stiffness
/// depends on the pressure it was loaded to as well as on the current one): with
/// tensile_limit_ratio chi > 0 the tensile limit follows the yield pressure, p_t = chi p_c,
/// and with modulus_exponent m != 1 the slope does, kappa_hat(p_c) = kappa_hat (p_c /
/// reference_pressure)^(1 - m), so that the bulk modulus at the yield pressure, (1 + chi)
/// p_c / kappa_hat(p_c), grows as p_c^m (chi and m as Collins and Houlsby's K ~ p^n
/// p_c^(1-n) interpolates between the two). p_c is the hardening table's at the current
/// plastic strain: inside the surface the law is the porous one above, with the constants
/// of the last yield pressure reached; each unloading branch is one Abaqus porous law.
struct PorousElasticity {
  double kappa = 0;          ///< logarithmic bulk modulus (slope of e against ln p)
  double e0 = 0;             ///< initial void ratio
  double tensile_limit = 0;  ///< p_t (Pa) > 0 (unused when tensile_limit_ratio > 0)
  double shear_modulus = 0;  ///< G (Pa); 0: from Poisson's ratio (CamClayParams::nu)
  double tensile_limit_ratio = 0;  ///< chi = p_t / p_c; 0: p_t = tensile_limit
  double modulus_exponent = 1;     ///< m; 1: kappa constant
  double reference_pressure = 0;   ///< where kappa holds when m != 1 (Pa)
  double kappa_hat() const { return kappa / (1 + e0); }
  bool tied() const { return tensile_limit_ratio > 0 || modulus_exponent != 1; }
};

/// Deck keys are Abaqus's (E, nu, M, beta, K); the members say what they are.
struct CamClayParams {
  double youngs_modulus = 0;  ///< E (Pa); unused with porous elasticity
  double nu = 0;              ///< Poisson's ratio (porous elasticity: when shear_modulus is 0)
  std::optional<PorousElasticity> porous;  ///< absent: linear (Hencky) elasticity
  bool plastic = true;        ///< false: Hencky elasticity only
  double M = 1;               ///< slope of the critical state line in the p-t plane
  /// The plastic potential's slope where the flow is not associated: the plastic strain
  /// follows the normal of the ellipse of the same centre a and wet-side shape with slope
  /// flow_M in place of M (fe2dem's extension; Abaqus's model is associated). The critical
  /// state stays at p = a, t = M a (no volumetric flow there whatever flow_M is); on the
  /// wet side a larger flow_M gives more volumetric and less deviatoric flow at a stress
  /// (the normal is ((p - a) / b^2, t / flow_M^2)), so a mold, whose plastic flow must be
  /// oedometric, climbs to a higher stress ratio: its lateral stress (K0) falls. 0:
  /// associated (flow_M = M).
  double flow_M = 0;
  double potential_M() const { return flow_M > 0 ? flow_M : M; }
  double beta = 1;            ///< wet-side shape of the yield surface (b for p > a)
  /// Abaqus's K: the ratio of the flow stress in triaxial tension to that in triaxial
  /// compression (the deviatoric section's shape, eq. 36), not a bulk modulus.
  double flow_stress_ratio = 1;
  double initial_plastic_strain = 0;  ///< Abaqus's eps_in^pl: where on the table a sample starts
  /// Hashiguchi's subloading surface (fe2dem's extension; 0: off, Abaqus's model): the
  /// stress lies on a surface similar to the yield surface about the tension point (p = -X,
  /// q = 0), of size R a, 0 < R <= 1, and loading on it is plastic: R grows with the plastic
  /// strain, dR = U(R) |deps_pl|, U = -u ln R, towards the yield surface (R = 1, where the
  /// model is Cam Clay again), and follows the stress down on unloading. So a sample yields
  /// gradually instead of at a kink, and a reloading inside the yield surface compacts and
  /// dissipates: a closed stress cycle ratchets. u is this member; larger u, sharper yield.
  double subloading_u = 0;
  /// The smallest R (the unstressed state's, whose R is 0 without a tensile strength).
  static constexpr double kSubloadingRatioMin = 1e-6;
  /// Hydrostatic tensile strength X = -p_t >= 0 (Pa; Abaqus's tension hardening, here a
  /// constant): the ellipse spans p in [-X, p_c] instead of [0, p_c], so the unstressed
  /// state lies inside the elastic domain. 0 (the default) is the thesis's model.
  double tensile_strength = 0;
  HardeningTable hardening;

  /// Throws fe2dem::Error (prefixed by `where`) on values outside the model's domain:
  /// E > 0, -1 < nu < 0.5, M > 0, flow_M >= 0, beta > 0, 0.778 <= K <= 1 (convexity of the deviatoric
  /// section); porous: kappa > 0, e0 > 0, p_t > 0 (or chi > 0), G > 0 or a valid nu, 0 <= m
  /// <= 1 with a reference pressure > 0 when m != 1, tied only when plastic.
  void validate(const std::string& where) const;
  /// Linear elasticity's Lame constants.
  double lame_lambda() const { return youngs_modulus * nu / ((1 + nu) * (1 - 2 * nu)); }
  double shear_modulus() const { return youngs_modulus / (2 * (1 + nu)); }

  /// Porous elasticity's kappa_hat and p_t at plastic volumetric strain eps_vol_pl (tied:
  /// at its p_c), and their derivatives with respect to it.
  struct PorousConstants {
    double kappa_hat = 0, tensile_limit = 0, dkappa_hat = 0, dtensile_limit = 0;
  };
  PorousConstants porous_constants(double eps_vol_pl) const;
  /// Principal Kirchhoff stresses of the principal elastic log strains e at plastic
  /// volumetric strain eps_vol_pl, their derivatives D = dtau_A/de_B (symmetric: both laws
  /// have a potential) and dtau_A/deps_vol_pl at fixed e (zero unless the porous law is
  /// tied to the plastic state).
  struct Elastic {
    Vec3 tau;
    Mat3 D;
    Vec3 dtau_dk = Vec3::Zero();
  };
  Elastic elastic(const Vec3& e, double eps_vol_pl) const;
  /// Stored elastic energy per unit reference volume at elastic log strains e (the
  /// potential of elastic() at the same plastic strain).
  double elastic_energy(const Vec3& e, double eps_vol_pl) const;
  /// Young's modulus at pressure p (compression positive) and plastic volumetric strain
  /// eps_vol_pl: E, or porous elasticity's.
  double youngs_modulus_at(double p, double eps_vol_pl) const;
  /// Size a of the yield surface at plastic volumetric strain eps_vol_pl: (p_c - p_t)/(1 + beta).
  double a(double eps_vol_pl) const {
    return (hardening.p_c(eps_vol_pl) + tensile_strength) / (1 + beta);
  }
};

/// Yield function in the degree-one form F = sqrt(((p - a)/b)^2 + (t/M)^2) - a (the same
/// surface as eq. 33 and the same flow direction, but a stress-like value, which keeps the
/// local Newton well scaled far outside the surface) and its derivatives with respect to
/// the principal Kirchhoff stresses and a.
struct YieldDerivatives {
  double F = 0, F_a = 0;
  Vec3 n = Vec3::Zero();  ///< dF/dtau_A
  Mat3 H = Mat3::Zero();  ///< d2F/dtau_A dtau_B
  Vec3 h = Vec3::Zero();  ///< d2F/dtau_A da
};
/// K = 1 in closed form; otherwise (or with `autodiff`) by nested forward AutoDiff.
YieldDerivatives cam_clay_yield(const CamClayParams& p, const Vec3& tau, double a,
                                bool autodiff = false);
/// The plastic potential's (the same surface with slope potential_M()); its n is the flow's
/// direction.
YieldDerivatives cam_clay_potential(const CamClayParams& p, const Vec3& tau, double a, bool autodiff = false);

/// Backward-Euler return on principal values (small strain in log strains).
struct PrincipalReturn {
  Vec3 tau = Vec3::Zero();        ///< principal Kirchhoff stresses
  Vec3 e_elastic = Vec3::Zero();  ///< principal elastic log strains
  Mat3 D = Mat3::Zero();          ///< dtau_A / de_trial_B (algorithmic)
  double eps_vol_pl = 0;               ///< plastic volumetric strain after the step
  double dlambda = 0;
  double subloading_ratio = 1;  ///< R after the step (1 without a subloading surface)
  bool plastic = false;
  int iterations = 0;
};
/// Throws fe2dem::Error when the local Newton does not converge. R_n: the subloading
/// surface's ratio at the step's start (unused without one).
PrincipalReturn cam_clay_return(const CamClayParams& p, const Vec3& e_trial, double eps_vol_pl_n, double R_n = 1);
/// The return with the subloading surface (macro/material/cam_clay_subloading.cpp).
PrincipalReturn subloading_return(const CamClayParams& p, const Vec3& e_trial, double eps_vol_pl_n, double R_n);
/// The subloading ratio R of the surface through the principal stresses tau at surface size
/// a (F(tau, R a) = 0 by bisection), in [kSubloadingRatioMin, 1].
double subloading_ratio(const CamClayParams& p, const Vec3& tau, double a);

/// Mean stress and equivalent stresses of a (Kirchhoff or Cauchy) stress tensor,
/// tension-positive: p = -tr/3, q = Mises, t = q/g.
double pressure(const Mat3& s);
double mises(const Mat3& s);

/// The finite-strain material point (Hencky elasticity + Cam Clay by the exponential map).
class HenckyCamClay final : public MaterialPoint {
 public:
  explicit HenckyCamClay(std::shared_ptr<const CamClayParams> p);
  /// The response with its tangent deferred (deferred_tangent()).
  MaterialResponse trial(const Mat3& F_new, double dt) override;
  Mat9 deferred_tangent() override;
  void commit() override;
  std::unique_ptr<MaterialPoint> clone() const override {
    return std::make_unique<HenckyCamClay>(*this);
  }
  void pack(std::vector<double>& out) const override;
  const double* unpack(const double* in, const double* end) override;
  /// Young's modulus (porous elasticity: at the committed yield pressure p_c, the stiffest
  /// the elastic domain holds; at the unstressed state when elastic).
  double stiffness_scale() const override;
  /// Plastic: the compaction modulus dp_c/deps_vol^pl at the committed state (at most 10
  /// times stiffness_scale()), since a loose layer yields as soon as a tool touches it.
  double contact_modulus() const override;
  double plastic_volumetric_strain() const { return eps_vol_pl_; }
  double subloading_ratio() const { return R_; }

 private:
  std::shared_ptr<const CamClayParams> p_;
  Mat3 Cp_inv_ = Mat3::Identity();  ///< committed inverse plastic right Cauchy-Green tensor
  double eps_vol_pl_ = 0;                ///< committed plastic volumetric strain
  double R_ = 1;                         ///< committed subloading ratio
  Mat3 Cp_inv_trial_ = Mat3::Identity();
  double eps_vol_pl_trial_ = 0;
  double R_trial_ = 1;
  bool has_trial_ = false;
  /// What the last trial's tangent is computed from.
  struct Trial {
    Mat3 A, Finv, Q;  ///< Cp^-1 F^T (db = dF A + A^T dF^T), F^-1, eigenvectors of the trial b
    Vec3 lb, e_tr, tau_p;  ///< eigenvalues of b, trial log strains, principal Kirchhoff stresses
    Mat3 D, tau;           ///< algorithmic dtau_A/de_B, Kirchhoff stress
  } last_;
};

}  // namespace fe2dem
