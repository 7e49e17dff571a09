// SPDX-License-Identifier: MIT
#pragma once
// A deformable periodic triclinic cell. Its columns are the cell vectors: H = [h1 h2 h3];
// a point with fractional coordinates s sits at x = H s. The cell is driven by a velocity
// gradient L (dH/dt = L H), given directly, derived from a target deformation gradient
// reached linearly over the stage, or - component by component - by a servo on the
// Cauchy stress (mixed control, e.g. constant lateral stress in a triaxial path).
// Particles stream affinely with the cell (x' = L x + u, u the fluctuating velocity).
#include <array>
#include <optional>
#include <vector>

#include "base/types.h"

namespace fe2dem {

/// Control of the cell during one stage.
struct CellControl {
  Mat3 velocity_gradient = Mat3::Zero();  ///< prescribed L, 1/s (used where not servoed)
  std::optional<Mat3> target_F;           ///< F reached at the stage end (relative to its start)
  /// Or a deformation history: F (relative to the stage start; the identity first) at equal
  /// fractions of the stage, followed piecewise linearly.
  std::vector<Mat3> F_table;
  double duration = 0;                    ///< stage duration, s (for target_F and F_table)
  std::array<std::array<bool, 3>, 3> servo{};  ///< components under stress control
  Mat3 target_stress = Mat3::Zero();      ///< Cauchy, tension positive, Pa
  double servo_rate = 0;                  ///< largest strain rate of a servoed component, 1/s
  double stress_scale = 0;                ///< stress error giving the full rate, Pa
};

class PeriodicCell {
 public:
  PeriodicCell() = default;
  explicit PeriodicCell(const Mat3& H);

  const Mat3& H() const { return H_; }
  const Mat3& H_inv() const { return H_inv_; }
  const Mat3& L() const { return L_; }
  double volume() const { return H_.determinant(); }
  /// Distance between opposite faces along each cell vector, m.
  Vec3 perpendicular_widths() const;

  void begin_stage(double t0, const CellControl& control);
  /// Whether advance() uses the stress (some component is servo-controlled).
  bool needs_stress() const;
  /// Sets L for the step t -> t + dt from the control and the current stress, then
  /// advances H. Returns the L used (particles stream with it).
  const Mat3& advance(double t, double dt, const Mat3& stress);

  void set_H(const Mat3& H);
  const Mat3& H_stage() const { return H_stage_; }
  double stage_t0() const { return t0_; }
  /// Restart: the stage start and the last L, exactly as saved.
  void restore_stage(const Mat3& H_stage, double t0, const Mat3& L) {
    H_stage_ = H_stage;
    t0_ = t0;
    L_ = L;
  }

 private:
  Mat3 H_ = Mat3::Identity();
  Mat3 H_inv_ = Mat3::Identity();
  Mat3 L_ = Mat3::Zero();
  Mat3 H_stage_ = Mat3::Identity();  ///< H at the stage start
  double t0_ = 0;
  CellControl control_;
};

}  // namespace fe2dem
