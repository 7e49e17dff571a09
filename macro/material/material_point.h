// SPDX-License-Identifier: MIT
#pragma once
// The material-point interface (docs/design.md, "The interfaces that matter"): the one seam
// between the scales. Cam Clay, Hencky elasticity and the DEM RVE all implement it.
//
// Newton iterations call trial() repeatedly from the same committed state; commit() adopts
// the last trial once the macro step has converged; a rejected (cut-back) step never
// commits, so the committed state is exactly the one of the last accepted step.
#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

namespace fe2dem {

using Mat9 = Eigen::Matrix<double, 9, 9>;

/// Index of component (i, J) of a 3x3 tensor flattened row by row: 3 i + J.
inline constexpr int voigt9(int i, int J) { return 3 * i + J; }

struct MaterialResponse {
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();  ///< first Piola-Kirchhoff stress (Pa)
  Mat9 dPdF = Mat9::Zero();                     ///< dP_iJ / dF_kL at (voigt9(i,J), voigt9(k,L))
  /// dPdF is not filled in: the point computes it on demand (deferred_tangent()).
  bool tangent_deferred = false;
  // Diagnostics (NaN where a material has no such quantity).
  double plastic_volumetric_strain = std::numeric_limits<double>::quiet_NaN();  ///< compaction positive
  double yield_size = std::numeric_limits<double>::quiet_NaN();  ///< hydrostatic yield stress p_c (Pa)
  /// Elastic energy stored per unit reference volume (J/m^3): what unloading would give back.
  double stored_energy = std::numeric_limits<double>::quiet_NaN();
  bool plastic = false;  ///< the step left the elastic domain
  /// Answered from the linearisation of an earlier evaluation, not by the model (adaptive
  /// FE2: the DEM RVE skipped its DEM run).
  bool linearised = false;
};

class MaterialPoint {
 public:
  virtual ~MaterialPoint() = default;
  /// Response at deformation gradient F_new, from the committed state; does not change it.
  /// `dt` is the length of the step in the solver's load-stepping time, for materials with a
  /// rate; the rate-independent ones (Hencky elasticity, Cam Clay, the quasi-static DEM
  /// RVE) ignore it.
  virtual MaterialResponse trial(const Eigen::Matrix3d& F_new, double dt) = 0;
  /// The tangent of the last trial when its response deferred it (tangent_deferred): a DEM
  /// RVE condenses its contact network only for the trials the solver assembles a Jacobian
  /// at (not for the last one of a converged step). Points that never defer need not
  /// override it.
  virtual Mat9 deferred_tangent() { return Mat9::Constant(std::numeric_limits<double>::quiet_NaN()); }
  /// Adopts the state of the last trial.
  virtual void commit() = 0;
  /// The committed state appended to `out` as doubles (a few for Cam Clay, a whole
  /// particle packing for a DEM RVE): checkpoints of many points and MPI transfers go
  /// through this.
  virtual void pack(std::vector<double>& out) const = 0;
  /// Restores a state written by pack() starting at `in` (at most up to `end`); returns
  /// the end of what it read.
  virtual const double* unpack(const double* in, const double* end) = 0;
  /// A stiffness of the material in its committed state (Pa), the scale of the solver's
  /// tolerances and constraint rows: Young's modulus, or a DEM packing's affine modulus.
  virtual double stiffness_scale() const = 0;
  /// The relative accuracy of the stress a trial returns: 0 where it is exact to round-off
  /// (Cam Clay's return mapping); a DEM RVE's stress is known to its hold tolerance. Newton
  /// cannot reduce the residual below this fraction of the forces the elements carry, and
  /// the solver accepts a residual of that size.
  virtual double stress_resolution() const { return 0; }
  /// The stress (Pa) below which that accuracy stops scaling with the stress: a trial's
  /// stress is known to stress_resolution() x max(|stress|, stress_floor()). 0 for Cam Clay;
  /// a DEM RVE's hold measures its stress window against its pressure floor.
  virtual double stress_floor() const { return 0; }
  /// The modulus (Pa) of a contact penalty that a rigid tool pressed into the material
  /// meets, per unit of element size: 10 E by default. A material that yields under the
  /// tool offers much less than E, and a penalty that stiff stalls Newton (docs/roller.md).
  virtual double contact_modulus() const { return 10 * stiffness_scale(); }
  virtual std::unique_ptr<MaterialPoint> clone() const = 0;
};

}  // namespace fe2dem
