// SPDX-License-Identifier: MIT
#pragma once
// The total-Lagrangian finite-strain solid on a DMPlex mesh: trilinear hexahedra (3D) or
// bilinear plane-strain quadrilaterals (2D), one MaterialPoint per Gauss point, assembly
// into PETSc MPIAIJ matrices and vectors, Newton with PETSc SNES on the assembled
// consistent Jacobian. Displacement boundary values enter as rows c (u_i - u_i(t)) of the
// residual whose Jacobian rows and columns are replaced by c times the identity, c = E h^(dim-2)
// the stiffness of one element; tractions are nominal (dead) loads per reference area.
//
// State: the committed displacement X_n and the committed material points. solve() works
// from them and commits nothing; accept() commits, reject() restores X_n.
#include <petscdmplex.h>
#include <petscsnes.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "macro/material/material_point.h"
#include "base/hdf5_file.h"
#include "macro/fe/deck.h"
#include "macro/fe/element.h"

namespace fe2dem {

/// Read access to the local vertex coordinates of a DMPlex, for the lifetime of the object.
class VertexCoordinates {
 public:
  explicit VertexCoordinates(DM dm);
  ~VertexCoordinates();
  VertexCoordinates(const VertexCoordinates&) = delete;
  VertexCoordinates& operator=(const VertexCoordinates&) = delete;
  /// The coordinates (dim values) of a vertex point.
  const PetscScalar* operator()(PetscInt vertex) const;

 private:
  Vec coords_ = nullptr;
  PetscSection section_ = nullptr;
  const PetscScalar* a_ = nullptr;
};

class Solid {
 public:
  /// Builds (or reads) the mesh, distributes it over `comm` and creates one material point
  /// per Gauss point, a clone of one of `prototypes` (variants, e.g. re-seeded RVEs: each
  /// Gauss point draws one by a hash of its position, the same on any number of ranks).
  /// The first prototype sets the solver's scales. `petsc_options` are inserted before
  /// SNESSetFromOptions (deck first, then the command line's).
  Solid(const MacroDeck& deck, const std::vector<std::unique_ptr<MaterialPoint>>& prototypes,
        MPI_Comm comm, const std::string& extra_petsc_options = "");
  /// One material for every Gauss point.
  Solid(const MacroDeck& deck, const MaterialPoint& prototype, MPI_Comm comm,
        const std::string& extra_petsc_options = "");
  ~Solid();
  Solid(const Solid&) = delete;
  Solid& operator=(const Solid&) = delete;

  struct StepResult {
    bool converged = false;
    int iterations = 0;
    std::string reason;
    std::vector<double> residual_norms;  ///< ||R|| at each Newton iteration (0 = initial)
  };
  /// Newton solve for the boundary values at time t (pseudo-time step dt), from the
  /// committed state. The initial guess extrapolates the last accepted increment (scaled
  /// to dt), so that every Gauss point starts with a trial increment and the first
  /// Jacobian is the plastic one where the material flows.
  StepResult solve(double t, double dt);
  /// Newton iterations before solve() gives up (initially the deck's steps.max_iterations).
  void set_max_iterations(int n);
  void accept();
  void reject();

  /// Volume averages over the deformed domain, from the last accepted state.
  struct Averages {
    Mat3 sigma = Mat3::Zero();  ///< Cauchy stress, tension positive (Pa)
    double volume = 0, volume0 = 0;
    double plastic_volumetric_strain = 0;  ///< reference-volume average
  };
  Averages averages() const;
  /// Reaction of every displacement boundary (per deck order, zero for tractions): the
  /// force the support exerts on the body, i.e. the internal force summed over its nodes'
  /// constrained dofs (N; per unit thickness in 2D).
  std::vector<Vec3> reactions();
  /// Prescribed value of a boundary's components at time t.
  Vec3 boundary_value(std::size_t b, double t) const;
  /// Mean displacement of a boundary's nodes (the components the deck names).
  Vec3 boundary_displacement(std::size_t b) const;
  /// Whether a unilateral boundary is pulled (the body in tension against it).
  bool pulls(std::size_t b, const Vec3& reaction) const;
  /// Frees a displacement boundary (traction free from now on).
  void release(std::size_t b);
  bool released(std::size_t b) const { return released_[b]; }

  /// Reference position and displacement of every node this rank owns.
  std::vector<std::pair<Vec3, Vec3>> nodal_displacements() const;

  int dim() const { return dim_; }
  long global_cells() const { return global_cells_; }
  long global_dofs() const { return global_dofs_; }
  DM dm() const { return dm_; }
  Vec solution() const { return X_; }

  /// Data for field output: per local cell, Gauss-point averages.
  struct CellFields {
    std::vector<double> sigma;  ///< 6 per cell, XDMF Tensor6 order: xx xy xz yy yz zz
    std::vector<double> p, q, eps_vol, eps_vol_plastic;
  };
  CellFields cell_fields() const;
  /// Local cells' vertex points (closure order) and the local section offsets.
  const std::vector<PetscInt>& cell_vertices() const { return cell_vertices_; }
  int nodes_per_cell() const { return ref_->nodes; }
  int local_cells() const { return ncells_; }

  /// Committed state (displacement, material points, released boundaries) into `g`, given
  /// on rank 0 only (collective). A restart needs the same mesh and number of ranks.
  void save_state(H5Group* g) const;
  void load_state(const H5Group* g);

  /// Material points of the local cells (cell-major, Gauss point minor).
  std::vector<std::unique_ptr<MaterialPoint>>& material_points() { return mp_; }

  /// Time (s, this rank) in the material points (trials) and in assembling residual
  /// vectors and Jacobian matrices from their responses.
  double material_seconds() const { return t_material_; }
  double assembly_seconds() const { return t_assembly_; }
  long residual_evaluations() const { return n_residuals_; }
  long jacobian_evaluations() const { return n_jacobians_; }
  /// The linear solver as configured, e.g. "cg + gamg" or "preonly + lu (mumps)".
  std::string linear_solver() const;
  /// Time in SNESSolve (assembly, linear solves, line search) and the Krylov iterations.
  double solve_seconds() const { return t_solve_; }
  long linear_iterations() const { return n_linear_; }

 private:
  static PetscErrorCode form_function(SNES, Vec x, Vec f, void* ctx);
  static PetscErrorCode form_jacobian(SNES, Vec x, Mat A, Mat P, void* ctx);
  static PetscErrorCode converged(SNES, PetscInt it, PetscReal xnorm, PetscReal snorm,
                                  PetscReal fnorm, SNESConvergedReason* reason, void* ctx);
  bool evaluate(Vec X);  ///< trial at every Gauss point (cached by the state of X)
  /// Internal forces into f; returns the sum over local elements of |f_e|^2.
  double assemble_force(Vec f) const;
  void assemble_jacobian(Mat A) const;
  void set_boundary_values(Vec X, double t) const;
  void build_mesh(const MacroDeck& deck);
  void build_boundaries(const MacroDeck& deck);
  void rebuild_constraints();  ///< the active constraints from the map and the released flags
  void configure_solver(const std::string& options);
  PetscInt global_dof(PetscInt vertex, int comp) const;

  MPI_Comm comm_;
  DM dm_ = nullptr;
  Mat J_ = nullptr;
  Vec X_ = nullptr, Xn_ = nullptr, Xprev_ = nullptr, R_ = nullptr, Xloc_ = nullptr, fext_ = nullptr;
  SNES snes_ = nullptr;
  const ReferenceElement* ref_ = nullptr;
  int dim_ = 3, ncells_ = 0, nq_ = 0;
  long global_cells_ = 0, global_dofs_ = 0;
  PetscInt vstart_ = 0, rstart_ = 0;
  PetscSection lsec_ = nullptr, gsec_ = nullptr;
  std::vector<PetscInt> cell_vertices_;  ///< ncells x nodes vertex points
  std::vector<PetscInt> cell_ldof_;      ///< ncells x nodes: offset in the local vector
  std::vector<PetscInt> cell_gdof_;      ///< ncells x nodes: global dof of component 0
  std::vector<double> dNdX_, wdet_;      ///< per Gauss point: nodes x dim, weight * det J0

  std::vector<std::unique_ptr<MaterialPoint>> mp_;
  std::vector<MaterialResponse> resp_;
  std::vector<Mat3> F_;
  PetscObjectState cached_state_ = -1;
  Vec cached_vec_ = nullptr;
  bool cache_ok_ = false;
  std::string last_error_;  ///< of the last failed material evaluation on this rank
  double dt_ = 1;
  double dt_last_ = 0;  ///< the last accepted step (0: none yet), for the predictor
  bool released_this_step_ = false;

  struct Constraint {
    PetscInt row;    ///< global row (owned)
    int boundary, comp;
    Vec3 X;          ///< reference position of the node
  };
  std::vector<Constraint> constraints_;     ///< unique rows, the last boundary naming a dof wins
  std::vector<std::vector<PetscInt>> boundary_rows_;  ///< per boundary: its owned rows
  std::vector<std::vector<int>> boundary_comps_;
  std::vector<BoundarySpec> specs_;
  std::vector<char> released_;
  std::map<PetscInt, Constraint> constraint_map_;  ///< row -> the last boundary naming it
  std::vector<std::array<Vec, 3>> traction_unit_;  ///< per traction boundary: unit loads
  double time_ = 0;

  double t_assembly_ = 0, t_material_ = 0;
  long n_residuals_ = 0, n_jacobians_ = 0, n_linear_ = 0;
  double t_solve_ = 0;
  double force_scale_ = 1;
  double force_tolerance_ = 0;  ///< of ||R|| relative to force_flux_ (0: off)
  double force_flux_ = 0;       ///< (sum over elements of |f_e|^2)^(1/2) at the last residual
  double bc_scale_ = 1;  ///< diagonal of the constrained rows
  int max_iterations_ = 25;
  std::vector<PetscReal> history_;
};

}  // namespace fe2dem
