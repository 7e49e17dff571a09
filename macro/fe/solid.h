// SPDX-License-Identifier: MIT
#pragma once
// The total-Lagrangian finite-strain solid on a DMPlex mesh: trilinear hexahedra (3D) or
// bilinear plane-strain quadrilaterals (2D), one MaterialPoint per Gauss point, assembly
// into PETSc MPIAIJ matrices and vectors, Newton with PETSc SNES on the assembled
// consistent Jacobian. Its parts: the mesh (mesh.h), the boundaries (boundaries.h), the
// element integrator over the material points (integrator.h); this class is the SNES
// driver and step control (solid.cpp), the state and its checkpoint (solid_state.cpp) and
// the post-processing (solid_post.cpp). Displacement boundary values enter as rows c (u_i - u_i(t)) of the
// residual whose Jacobian rows and columns are replaced by c times the identity, c = E h^(dim-2)
// the stiffness of one element; tractions are nominal (dead) loads per reference area.
//
// State: the committed displacement X_n and the committed material points. solve() works
// from them and commits nothing; accept() commits, reject() restores X_n.
#include <petscdmplex.h>
#include <petscsnes.h>

#include <memory>
#include <string>
#include <vector>

#include "base/hdf5_file.h"
#include "macro/fe/boundaries.h"
#include "macro/fe/deck.h"
#include "macro/fe/drum.h"
#include "macro/fe/integrator.h"
#include "macro/fe/mesh.h"
#include "macro/material/material_point.h"

namespace fe2dem {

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
    int augmentations = 0;  ///< multiplier updates of an augmented-Lagrangian drum
  };
  /// Newton solve for the boundary values at time t (pseudo-time step dt), from the
  /// committed state. The initial guess extrapolates the last accepted increment (scaled
  /// to dt), so that every Gauss point starts with a trial increment and the first
  /// Jacobian is the plastic one where the material flows. `matrix_free`: Newton's
  /// operator is the residual's own directional difference (PETSc's MFFD), solved by GMRES
  /// preconditioned with the assembled Jacobian's factorisation - the retry where Newton on
  /// the assembled Jacobian stalls (docs/roller.md); only with the direct solver.
  StepResult solve(double t, double dt, bool matrix_free = false);
  /// Whether the linear solver is the direct one (a matrix-free retry is possible).
  bool direct_solver() const { return direct_; }
  /// Newton iterations before solve() gives up (initially the deck's steps.max_iterations).
  void set_max_iterations(int n);
  /// Threads over this rank's Gauss points in the trials (the results do not depend on it).
  void set_threads(int n) { integrator_->set_threads(n); }
  int threads() const { return integrator_->threads(); }
  void accept();
  void reject();

  /// Volume averages over the deformed domain, from the last accepted state.
  struct Averages {
    Mat3 sigma = Mat3::Zero();  ///< Cauchy stress, tension positive (Pa)
    double volume = 0, volume0 = 0;
    double plastic_volumetric_strain = 0;  ///< reference-volume average
    double linearised_fraction = 0;  ///< of the Gauss points (adaptive FE2)
  };
  Averages averages() const;
  /// Reaction of every displacement boundary (per deck order, zero for tractions): the
  /// force the support exerts on the body, i.e. the internal force summed over its nodes'
  /// constrained dofs (N; per unit thickness in 2D).
  std::vector<Vec3> reactions();
  /// Prescribed value of a boundary's components at time t.
  Vec3 boundary_value(std::size_t b, double t) const { return bnd_->value(b, t); }
  /// Mean displacement of a boundary's nodes (the components the deck names).
  Vec3 boundary_displacement(std::size_t b) const;
  /// Whether a unilateral boundary is pulled (the body in tension against it).
  bool pulls(std::size_t b, const Vec3& reaction) const { return bnd_->pulls(b, reaction); }
  /// Frees a displacement boundary (traction free from now on).
  void release(std::size_t b);
  bool released(std::size_t b) const { return bnd_->released(b); }

  /// The rigid drum in contact with the surface, if the deck has one (else null); its
  /// state is that of the last evaluation (after solve(): the converged one).
  const DrumContact* drum() const { return drum_.get(); }

  /// Reference position and displacement of every node this rank owns.
  std::vector<std::pair<Vec3, Vec3>> nodal_displacements() const;

  const FeMesh& mesh() const { return *mesh_; }
  int dim() const { return mesh_->dim(); }
  long global_cells() const { return mesh_->global_cells(); }
  long global_dofs() const { return mesh_->global_dofs(); }
  DM dm() const { return mesh_->dm(); }
  Vec solution() const { return X_; }

  /// Data for field output: per local cell, Gauss-point averages.
  struct CellFields {
    std::vector<double> sigma;  ///< 6 per cell, XDMF Tensor6 order: xx xy xz yy yz zz
    std::vector<double> p, q, eps_vol, eps_vol_plastic;
    std::vector<double> centroid, volume0;  ///< reference centroid (3 per cell) and volume
    std::vector<double> stored_energy;      ///< the cell's elastic energy (J; J/m in 2D), NaN if unknown
    std::vector<double> linearised_fraction;  ///< of the cell's Gauss points (adaptive FE2)
    std::vector<double> F;  ///< 9 per cell (row-major): the mean deformation gradient over the reference cell
  };
  CellFields cell_fields() const;
  /// Reference centroids of the local cells.
  std::vector<Vec3> cell_centroids() const;
  /// Local cells' vertex points (closure order).
  const std::vector<PetscInt>& cell_vertices() const { return mesh_->cell_vertices(); }
  int nodes_per_cell() const { return mesh_->nodes_per_cell(); }
  int local_cells() const { return mesh_->local_cells(); }

  /// Committed state (displacement, material points, released boundaries) into `g`, given
  /// on rank 0 only (collective). A restart needs the same mesh and number of ranks.
  void save_state(H5Group* g) const;
  void load_state(const H5Group* g);

  /// Material points of the local cells (cell-major, Gauss point minor).
  std::vector<std::unique_ptr<MaterialPoint>>& material_points() { return integrator_->material_points(); }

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
  bool evaluate(Vec X);  ///< trial at every Gauss point (cached by the values of X; collective)
  /// Whether `ok` holds on every rank (collective).
  bool on_every_rank(bool ok) const;
  void residual(Vec x, Vec f);
  void configure_solver(const std::string& options);

  MPI_Comm comm_;
  std::unique_ptr<FeMesh> mesh_;
  std::unique_ptr<ElementIntegrator> integrator_;
  std::unique_ptr<Boundaries> bnd_;
  std::unique_ptr<DrumContact> drum_;
  Mat J_ = nullptr;
  Mat Jmf_ = nullptr;  ///< the matrix-free operator of a matrix_free solve (created on first use)
  bool direct_ = false, matrix_free_ = false;
  void use_matrix_free(bool on);
  Vec X_ = nullptr, Xn_ = nullptr, Xprev_ = nullptr, R_ = nullptr, Xloc_ = nullptr, fext_ = nullptr;
  SNES snes_ = nullptr;

  // The trials are cached by the values of the local displacements they were made at:
  // SNES's line search evaluates at a work vector and then copies it into the iterate, so
  // the Jacobian (and the accepted state) would otherwise repeat the same trials.
  std::vector<PetscScalar> cached_u_;
  bool cache_ok_ = false;
  double time_ = 0;
  double dt_ = 1;
  double dt_last_ = 0;  ///< the last accepted step (0: none yet), for the predictor
  bool released_this_step_ = false;

  double t_assembly_ = 0, t_material_ = 0;
  long n_residuals_ = 0, n_jacobians_ = 0, n_linear_ = 0;
  double t_solve_ = 0;
  double force_scale_ = 1;
  double force_tolerance_ = 0;  ///< of ||R|| relative to force_flux_ (0: off)
  double force_floor_ = 0;      ///< element-force norm of a stress at the material's stress floor
  double force_flux_ = 0;       ///< (sum over elements of |f_e|^2)^(1/2) at the last residual
  double bc_scale_ = 1;  ///< diagonal of the constrained rows
  int max_iterations_ = 25;
  std::vector<PetscReal> history_;
};

}  // namespace fe2dem
