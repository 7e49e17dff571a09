// SPDX-License-Identifier: MIT
#pragma once
// A periodic DEM packing as a material point (docs/fe2.md). F is the deformation gradient
// relative to the prepared sample: the cell is H = F H0.
//
// trial(F_new) copies the committed packing, carries the cell from F_n to F_new linearly
// over sub-steps chosen from a target inertial number I = eps_dot d sqrt(rho / p), then
// holds the cell until the Love-Weber stress changes by less than a tolerance over a
// window (with a cap on the steps and a warning when it is reached). It returns
// P = J sigma F^-T and the tangent: the condensed contact-network stiffness, central
// finite differences of the trial map, or the affine (Voigt) estimate. The committed
// packing is never touched by a trial; commit() adopts the last one.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "macro/material/material_point.h"
#include "coupling/network_tangent.h"
#include "micro/system.h"

namespace fe2dem {

struct DemRveSettings {
  double inertial_number = 1e-3;  ///< target I of the deformation sub-steps
  int min_substeps = 20;          ///< sub-steps of the smallest increments
  double hold_tolerance = 1e-4;   ///< |sigma(t) - sigma(t - window)| / |sigma(t)| to stop holding
  int hold_window = 200;          ///< DEM steps per hold window
  std::int64_t max_hold_steps = 20000;  ///< cap on the hold (a warning when reached)
  double pressure_floor = 1e3;    ///< p used in I when the packing carries less, Pa
  enum class Tangent { Condensed, FiniteDifference, Affine } tangent = Tangent::Condensed;
  double fd_step = 1e-6;          ///< perturbation of F's components for finite differences
  double regularisation = 1e-9;   ///< of the condensed stiffness (relative to the mean contact's)
  bool track_work = false;        ///< integrate the contact power (Hill-Mandel checks)
};

const char* tangent_name(DemRveSettings::Tangent t);

/// What one trial did.
struct RveTrialRecord {
  std::int64_t substeps = 0, hold_steps = 0;
  bool hold_converged = true;
  double hold_change = 0;  ///< relative stress change over the last window
  double internal_work = 0;  ///< contact work over the trial, J (track_work)
};

class DemRve final : public MaterialPoint {
 public:
  /// `prepared`: an initialised periodic system (its cell is the reference H0).
  DemRve(System prepared, std::shared_ptr<const DemRveSettings> settings);

  MaterialResponse trial(const Mat3& F_new, double dt) override;
  void commit() override;
  void pack(std::vector<double>& out) const override;
  const double* unpack(const double* in, const double* end) override;
  double stiffness_scale() const override;
  double stress_resolution() const override { return settings_->hold_tolerance; }
  std::unique_ptr<MaterialPoint> clone() const override { return std::make_unique<DemRve>(*this); }

  /// The tangent of the last trial by `method` (finite differences re-run trials from the
  /// committed state; the last trial is kept).
  Mat9 tangent(DemRveSettings::Tangent method);
  /// The network tangent of the last trial's state (diagnostics: contacts, rattlers).
  NetworkTangent network(bool affine) const;

  const System& committed_system() const { return committed_; }
  const System& trial_system() const { return trial_; }
  const Mat3& committed_F() const { return F_n_; }
  const Mat3& trial_F() const { return F_trial_; }
  const RveTrialRecord& last_record() const { return record_; }
  /// Contact work accumulated by committed trials since the start, J (track_work).
  double committed_work() const { return work_n_; }
  double reference_volume() const { return V0_; }
  const DemRveSettings& settings() const { return *settings_; }
  /// Trials of every RVE of this process that reached max_hold_steps (the first is reported
  /// on stderr).
  static long unsettled_trials() { return unsettled_trials_; }

 private:
  /// Relaxes a copy of the committed packing at F_new; n_sub > 0 forces the sub-step count.
  System relax(const Mat3& F_new, std::int64_t n_sub, RveTrialRecord& rec) const;
  std::int64_t substeps_for(const Mat3& F_new) const;
  /// Per trial pair: whether its normal law loaded during the trial (delta_max grew).
  std::vector<char> loaded_in_trial() const;
  Mat3 first_piola(const System& s, const Mat3& F) const;

  std::shared_ptr<const DemRveSettings> settings_;
  Mat3 H0_ = Mat3::Identity();
  double V0_ = 0, d_mean_ = 0;
  System committed_, trial_;
  Mat3 F_n_ = Mat3::Identity(), F_trial_ = Mat3::Identity();
  double work_n_ = 0;
  RveTrialRecord record_;
  bool has_trial_ = false;
  static std::atomic<long> unsettled_trials_;
};

}  // namespace fe2dem
