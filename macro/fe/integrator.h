// SPDX-License-Identifier: MIT
#pragma once
// The element integrator over the material-point interface (as MFEM keeps the
// hyperelastic model apart from its nonlinear form integrator): one MaterialPoint per Gauss
// point of the local cells, deformation gradients from the nodal displacements, the trials,
// and the element forces and consistent stiffness assembled from their responses.
//
// Two element formulations: the standard displacement element (full integration), and
// F-bar (de Souza Neto, Peric, Dutko & Owen 1996), whose material points see
// F_bar = (J_0 / J)^(theta/d) F (in plane strain the in-plane block, d = 2): with theta = 1
// the volume change of the cell's centre J_0 = det F_0 at every point, which removes the
// volumetric locking of full integration under isochoric flow (a Cam Clay layer at its
// critical state, near-incompressible elasticity); theta < 1 keeps the share 1 - theta of
// each point's own volume change, a stiffness against the modes whose volume changes
// cancel at the centre (docs/macro.md, "Elements"). The internal forces are those of the
// Kirchhoff stress tau(F_bar) with the spatial gradients of the actual F, i.e. the nominal
// stress (J_0 / J)^(theta/d) P(F_bar); its linearisation (non-symmetric, with a rank-one
// coupling to F_0) is exact, so that Newton stays quadratic.
#include <petscmat.h>
#include <petscvec.h>

#include <memory>
#include <string>
#include <vector>

#include "base/types.h"
#include "macro/fe/mesh.h"
#include "macro/material/material_point.h"

namespace fe2dem {

class ElementIntegrator {
 public:
  /// One material point per local Gauss point, a clone of one of `prototypes`: each Gauss
  /// point draws one by a hash of its cell's centroid (rounded to 1e-9 of the mesh's size)
  /// and its index in the cell, so that the draw depends neither on the cell numbering nor
  /// on the number of ranks.
  /// `fbar`: F-bar's theta (0: the standard element).
  ElementIntegrator(const FeMesh& mesh, const std::vector<std::unique_ptr<MaterialPoint>>& prototypes,
                    double fbar = 0);

  /// Trials at every local Gauss point for the local displacement vector `u` (step dt), on
  /// threads() threads (each point's trial is independent, so the results do not depend
  /// on their number); false when a material point throws (the message of the first such
  /// point in last_error()). No communication.
  bool evaluate(const PetscScalar* u, double dt);
  void set_threads(int n) { threads_ = n < 1 ? 1 : n; }
  int threads() const { return threads_; }
  const std::string& last_error() const { return last_error_; }
  void clear_error() { last_error_.clear(); }
  /// Fills in the deferred tangents of the last trials (threads as evaluate()); false when
  /// a point throws (its message in last_error()).
  bool complete_tangents();
  /// Adopts the last trial at every point.
  void commit();

  /// Internal forces of the last trials into f (zeroed first, assembled); returns the sum
  /// over the local elements of |f_e|^2.
  double assemble_force(Vec f) const;
  /// The sum over the local elements of |f_e|^2 that a uniform unit nominal stress P = I
  /// gives on the reference mesh: the scale of the element forces of a given stress.
  double unit_stress_flux() const;
  /// The consistent stiffness of the last trials into A (zeroed first, assembled); their
  /// tangents must be complete (complete_tangents()).
  void assemble_jacobian(Mat A) const;

  /// Integrals over one cell's deformed volume of the last trials: tau = integral of the
  /// Cauchy stress (sum of the points' Kirchhoff stresses P F^T w, with the F their
  /// material saw), the deformed and reference volumes, and the reference integrals of the
  /// plastic volumetric strain and of the stored elastic energy.
  struct CellIntegral {
    Mat3 tau = Mat3::Zero();
    Mat3 F = Mat3::Zero();  ///< the integral over the reference cell of the F the points saw (F_bar)
    double volume = 0, volume0 = 0, plastic_volumetric_strain = 0, stored_energy = 0;
    int points = 0, linearised = 0;  ///< Gauss points, and those answered by linearisation
  };
  std::vector<CellIntegral> cell_integrals() const;

  std::vector<std::unique_ptr<MaterialPoint>>& material_points() { return mp_; }
  const std::vector<std::unique_ptr<MaterialPoint>>& material_points() const { return mp_; }

 private:
  /// The global rows of cell c's nodal components, node-major (nodes x dim values).
  void element_dofs(int c, std::vector<PetscInt>& idx) const;

  const FeMesh& mesh_;
  std::vector<std::unique_ptr<MaterialPoint>> mp_;
  std::vector<MaterialResponse> resp_;
  std::vector<Mat3> F_;     ///< the deformation gradient at each point
  std::vector<Mat3> Fm_;    ///< the one its material saw (F_bar, or F)
  std::vector<double> alpha_;  ///< (J_0 / J)^(theta/d) (1 for the standard element)
  std::vector<Mat3> F0_;    ///< F at each cell's centre (F-bar)
  double theta_ = 0;        ///< F-bar's share (0: the standard element)
  std::string last_error_;  ///< of the last failed trial on this rank
  int threads_ = 1;
};

}  // namespace fe2dem
