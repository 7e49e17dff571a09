// SPDX-License-Identifier: MIT
#pragma once
// A periodic DEM packing as a material point (docs/fe2.md). F is the deformation gradient
// relative to the prepared sample: the cell is H = F H0.
//
// trial(F_new) copies the committed packing, carries the cell from F_n to F_new linearly
// over sub-steps chosen from a target inertial number I = eps_dot d sqrt(rho / p), then
// holds the cell until the packing is quasi-static by the settings' rule (micro/quasi_static.h;
// with a cap on the steps and a warning when it is reached). It returns
// P = J sigma F^-T and the tangent: the condensed contact-network stiffness, central
// finite differences of the trial map, or the affine (Voigt) estimate. The committed
// packing is never touched by a trial; commit() adopts the last one.
//
// With adaptive evaluation (DemRveSettings::adaptive_strain > 0) the committed packing is
// the last DEM-evaluated state, at F_dem; a point that answered a step by linearisation
// commits F (and so the linearised stress) and keeps that packing, and its next DEM trial
// deforms the packing from F_dem to the trial's F.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "macro/material/material_point.h"
#include "coupling/network_tangent.h"
#include "micro/quasi_static.h"
#include "micro/system.h"

namespace fe2dem {

/// The RVE's hold by default, chosen from the error-cost study (docs/fe2.md, "The hold"):
/// the stress window at 3e-4 with FIRE up to 4 times the deck's time step.
inline QuasiStaticRule default_rve_hold() {
  QuasiStaticRule r;
  r.criterion = QuasiStaticRule::Criterion::StressWindow;
  r.tolerance = 3e-4;
  r.relaxation = QuasiStaticRule::Relaxation::Fire;
  r.fire.dt_max_factor = 4;
  return r;
}

/// The adaptive threshold of an FE2 material (`material: {model: dem_rve}`) whose deck
/// gives none, chosen from the error-cost study on a strip footing and a tilting platen
/// (docs/fe2.md, "Adaptive evaluation"). A DemRve built in code and a probe evaluate every
/// trial (DemRveSettings::adaptive_strain = 0).
inline constexpr double kDefaultAdaptiveStrain = 3e-4;

struct DemRveSettings {
  double inertial_number = 1e-2;  ///< target I of the deformation sub-steps
  int min_substeps = 20;          ///< sub-steps of the smallest increments
  QuasiStaticRule hold = default_rve_hold();  ///< when the held cell counts as quasi-static (cap: a warning)
  /// Relative accuracy of the returned stress (the solver's stress_resolution()); 0: the
  /// hold's tolerance for the stress window, else measured per criterion (docs/fe2.md).
  double stress_resolution = 0;
  double pressure_floor = 1e3;    ///< p used in I (and the stress window's floor) when the packing carries less, Pa
  enum class Tangent { Condensed, FiniteDifference, Affine } tangent = Tangent::Condensed;
  double fd_step = 1e-6;          ///< perturbation of F's components for finite differences
  double regularisation = 1e-9;   ///< of the condensed stiffness (relative to the mean contact's)
  bool track_work = false;        ///< integrate the contact power (Hill-Mandel checks)
  /// Adaptive evaluation (docs/fe2.md): a trial whose F is within `adaptive_strain`
  /// (Frobenius norm of F - F_dem) of the last DEM-evaluated state F_dem returns that
  /// state's linearisation P_dem + A_dem : (F - F_dem) instead of running the DEM, unless
  /// the point has committed `adaptive_max_skips` linearised steps in a row or the trial
  /// reverses the direction of the increment that led to F_dem. The first trial after a
  /// commit decides for the step's Newton iterations: a linearising point runs the DEM only
  /// once its increment passes twice the threshold, and a point that ran the DEM keeps
  /// running it until the next commit, so the trial map switches at most once per step.
  /// 0: every trial runs the DEM.
  double adaptive_strain = 0;
  int adaptive_max_skips = 10;
};

const char* tangent_name(DemRveSettings::Tangent t);
/// The relative stress accuracy a hold rule gives (docs/fe2.md, the error-cost study): its
/// tolerance for the stress window; for the force and energy criteria, the stress error
/// measured at that tolerance against a long hold.
double default_stress_resolution(const QuasiStaticRule& rule);

/// What one trial did.
struct RveTrialRecord {
  std::int64_t substeps = 0, hold_steps = 0;
  bool linearised = false;  ///< answered by the linearisation (adaptive evaluation), no DEM
  bool hold_converged = true;
  double hold_change = 0;  ///< the hold criterion's value at its last check
  double internal_work = 0;  ///< contact work over the trial, J (track_work)
};

class DemRve final : public MaterialPoint {
 public:
  /// `prepared`: an initialised periodic system (its cell is the reference H0).
  DemRve(System prepared, std::shared_ptr<const DemRveSettings> settings);

  /// The response's tangent is deferred (deferred_tangent()) unless the trial linearised.
  MaterialResponse trial(const Mat3& F_new, double dt) override;
  Mat9 deferred_tangent() override;
  void commit() override;
  void pack(std::vector<double>& out) const override;
  const double* unpack(const double* in, const double* end) override;
  double stiffness_scale() const override;
  double stress_resolution() const override;
  double stress_floor() const override { return settings_->pressure_floor; }
  std::unique_ptr<MaterialPoint> clone() const override { return std::make_unique<DemRve>(*this); }

  /// The tangent of the last trial by `method` (finite differences re-run trials from the
  /// committed state; the last trial is kept). After a linearised trial: the last DEM
  /// state's tangent, whatever the method.
  Mat9 tangent(DemRveSettings::Tangent method);
  /// The network tangent of the last trial's state (diagnostics: contacts, rattlers).
  NetworkTangent network(bool affine) const;

  const System& committed_system() const { return committed_; }
  const System& trial_system() const { return trial_; }
  const Mat3& committed_F() const { return F_n_; }
  /// F of the committed packing (the last DEM evaluation): committed_F() unless the point
  /// skipped the DEM since.
  const Mat3& dem_F() const { return F_dem_; }
  const Mat3& trial_F() const { return F_trial_; }
  const RveTrialRecord& last_record() const { return record_; }
  /// Contact work accumulated by committed trials since the start, J (track_work).
  double committed_work() const { return work_n_; }
  double reference_volume() const { return V0_; }
  const DemRveSettings& settings() const { return *settings_; }
  /// Trials of every RVE of this process that reached the hold's max_steps (the first is reported
  /// on stderr).
  static long unsettled_trials() { return unsettled_trials_; }
  /// Trials of every RVE of this process: those that ran the DEM, their DEM steps
  /// (deformation and hold), and those answered by linearisation.
  static long dem_trials() { return dem_trials_; }
  static long long dem_steps() { return dem_steps_; }
  static long linearised_trials() { return linearised_trials_; }
  /// Adds the counts of the run before a restart.
  static void resume_counts(long unsettled, long dem, long long steps, long linearised) {
    unsettled_trials_ += unsettled;
    dem_trials_ += dem;
    dem_steps_ += steps;
    linearised_trials_ += linearised;
  }

 private:
  /// Relaxes a copy of the committed packing at F_new; n_sub > 0 forces the sub-step count.
  System relax(const Mat3& F_new, std::int64_t n_sub, RveTrialRecord& rec) const;
  std::int64_t substeps_for(const Mat3& F_new) const;
  /// Per trial pair: whether its normal law loaded during the trial (delta_max grew).
  std::vector<char> loaded_in_trial() const;
  Mat3 first_piola(const System& s, const Mat3& F) const;
  /// Whether a trial at F_new may answer by the linearisation of the last DEM state, with
  /// the threshold scaled by `factor`.
  bool may_linearise(const Mat3& F_new, double factor) const;

  std::shared_ptr<const DemRveSettings> settings_;
  Mat3 H0_ = Mat3::Identity();
  double V0_ = 0, d_mean_ = 0;
  System committed_, trial_;
  Mat3 F_n_ = Mat3::Identity(), F_trial_ = Mat3::Identity();
  // The last DEM evaluation: its F, stress and tangent, the increment that led to it, and
  // the linearised steps committed since (-1: no DEM evaluation yet, nothing to linearise).
  Mat3 F_dem_ = Mat3::Identity(), P_dem_ = Mat3::Zero(), dF_dem_ = Mat3::Zero();
  Mat9 A_dem_ = Mat9::Zero();
  int skips_ = -1;
  /// How the trials since the last commit answered (not packed: a restored state starts a step).
  enum class StepMode { Undecided, Linearise, Dem } step_mode_ = StepMode::Undecided;
  MaterialResponse response_;  ///< of the last trial (its dPdF once tangent_ready_)
  bool tangent_ready_ = false;
  double work_n_ = 0;
  RveTrialRecord record_;
  bool has_trial_ = false;
  static std::atomic<long> unsettled_trials_, dem_trials_, linearised_trials_;
  static std::atomic<long long> dem_steps_;
};

}  // namespace fe2dem
