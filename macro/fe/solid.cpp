// SPDX-License-Identifier: MIT
// Solid: construction, the SNES driver (callbacks, convergence test, linear solver) and the
// step control (solve, accept, reject). State I/O: solid_state.cpp; averages, reactions and
// fields: solid_post.cpp.
#include "macro/fe/solid.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "base/clock.h"
#include "base/error.h"
#include "macro/fe/petsc_check.h"

// A public PETSc function (manual page PetscObjectStateGet) that 3.18 declares only in
// petsc/private/petscimpl.h.
PETSC_EXTERN PetscErrorCode PetscObjectStateGet(PetscObject, PetscObjectState*);

namespace fe2dem {

namespace {

std::vector<std::unique_ptr<MaterialPoint>> one(const MaterialPoint& p) {
  std::vector<std::unique_ptr<MaterialPoint>> v;
  v.push_back(p.clone());
  return v;
}

}  // namespace

Solid::Solid(const MacroDeck& deck, const std::vector<std::unique_ptr<MaterialPoint>>& prototypes,
             MPI_Comm comm, const std::string& extra_petsc_options)
    : comm_(comm) {
  FE2DEM_CHECK(!prototypes.empty(), "a solid needs at least one material prototype");
  mesh_ = std::make_unique<FeMesh>(deck.mesh, deck.file, comm_);
  FE2DEM_PETSC(DMCreateMatrix(mesh_->dm(), &J_));
  FE2DEM_PETSC(DMCreateGlobalVector(mesh_->dm(), &X_));
  for (Vec* v : {&Xn_, &Xprev_, &R_, &fext_}) FE2DEM_PETSC(VecDuplicate(X_, v));
  FE2DEM_PETSC(DMCreateLocalVector(mesh_->dm(), &Xloc_));
  for (Vec v : {X_, Xn_, Xprev_, fext_}) FE2DEM_PETSC(VecSet(v, 0));
  integrator_ = std::make_unique<ElementIntegrator>(*mesh_, prototypes, deck.mesh.fbar);
  bnd_ = std::make_unique<Boundaries>(deck, *mesh_);
  if (deck.drum) {
    drum_ = std::make_unique<DrumContact>(deck, *mesh_, *prototypes[0]);
    // The drum's unknowns couple every node in contact with every other: entries outside
    // the mesh's pattern, which follow the contact along the surface.
    if (drum_->couples_nodes()) {
      FE2DEM_PETSC(MatSetOption(J_, MAT_NEW_NONZERO_LOCATIONS, PETSC_TRUE));
      FE2DEM_PETSC(MatSetOption(J_, MAT_NEW_NONZERO_LOCATION_ERR, PETSC_FALSE));
      FE2DEM_PETSC(MatSetOption(J_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_FALSE));
    }
  }

  const MaterialPoint& prototype = *prototypes[0];
  const int dim = mesh_->dim();
  // Force scale for the absolute Newton tolerance: the material's stiffness times the
  // mesh's cross-section.
  const double E = prototype.stiffness_scale();
  force_scale_ = E * std::pow(mesh_->size(), dim - 1);
  // Constrained rows carry the stiffness of one element (E h^(dim-2)) instead of 1, so that
  // they do not stand out by 1e6 from the rest of the matrix (AMG and Krylov suffer).
  double vol = 0;
  for (double w : mesh_->weights()) vol += w;
  MPI_Allreduce(MPI_IN_PLACE, &vol, 1, MPI_DOUBLE, MPI_SUM, comm_);
  const double h = std::pow(vol / double(mesh_->global_cells()), 1.0 / dim);
  bc_scale_ = E * std::pow(h, dim - 2);
  max_iterations_ = deck.steps.max_iterations;
  // A trial's stress is known to its stress resolution; the residual cannot be resolved
  // below that fraction of the element forces, and Newton stops at a few times it.
  force_tolerance_ = deck.steps.force_tolerance.value_or(3 * prototype.stress_resolution());
  // Below the material's stress floor the resolution is absolute: the element forces of a
  // stress of that size (an unstressed FE2 layer at t = 0 has element forces near zero).
  double unit_flux = integrator_->unit_stress_flux();
  MPI_Allreduce(MPI_IN_PLACE, &unit_flux, 1, MPI_DOUBLE, MPI_SUM, comm_);
  force_floor_ = prototype.stress_floor() * std::sqrt(unit_flux);
  configure_solver(deck.petsc_options + " " + extra_petsc_options);
}

Solid::Solid(const MacroDeck& deck, const MaterialPoint& prototype, MPI_Comm comm,
             const std::string& extra_petsc_options)
    : Solid(deck, one(prototype), comm, extra_petsc_options) {}

Solid::~Solid() {
  SNESDestroy(&snes_);
  MatDestroy(&J_);
  MatDestroy(&Jmf_);
  for (Vec* v : {&X_, &Xn_, &Xprev_, &R_, &Xloc_, &fext_}) VecDestroy(v);
}

void Solid::configure_solver(const std::string& options) {
  FE2DEM_PETSC(SNESCreate(comm_, &snes_));
  FE2DEM_PETSC(SNESSetFunction(snes_, R_, form_function, this));
  FE2DEM_PETSC(SNESSetJacobian(snes_, J_, J_, form_jacobian, this));
  KSP ksp;
  PC pc;
  FE2DEM_PETSC(SNESGetKSP(snes_, &ksp));
  FE2DEM_PETSC(KSPGetPC(ksp, &pc));
  std::string defaults;
  // A drum's unknowns couple every node in contact: GAMG under GMRES then leaves Newton
  // linear (a factor ~0.05 an iteration on the elastic rolling deck, quadratic with MUMPS),
  // so plane-strain problems with a drum are factored up to 2e5 dofs, 3D ones up to 2e4 (a
  // one-cell strip of the Cam Clay roller, 6.5e3 dofs: 406 s under GAMG, 81 s factored).
  const bool coupled = drum_ && drum_->couples_nodes() && mesh_->global_dofs() <= (mesh_->dim() == 2 ? 200000 : 20000);
  int ranks = 1;
  MPI_Comm_size(comm_, &ranks);
  if (mesh_->global_dofs() <= 2000 || coupled) {
    // Direct (MUMPS) for small problems. Above ~2000 dofs GAMG is faster (1.2 s against
    // 3.3 s for two steps on 1e3 hexahedra, Debian's reference BLAS under MUMPS).
    FE2DEM_PETSC(KSPSetType(ksp, KSPPREONLY));
    FE2DEM_PETSC(PCSetType(pc, PCLU));
    if (coupled && ranks == 1) {
      // A drum's step starts from a new pattern, which MUMPS analyses anew, and its dense
      // kernels run on the reference BLAS: PETSc's own LU in nested-dissection order takes a
      // fifth off (a 1.5 m Cam Clay roller: 42.6 s against 52.9 s over 160 steps).
      FE2DEM_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERPETSC));
      FE2DEM_PETSC(PCFactorSetMatOrderingType(pc, MATORDERINGND));
    } else {
      FE2DEM_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
    }
  } else {
    // GMRES with smoothed-aggregation AMG on the rigid-body near-null space, the levels
    // smoothed by 3 GMRES iterations on Jacobi. The plastic tangent is not symmetric and
    // dP/dF of a stressed body is indefinite in rotation: CG and GAMG's default Chebyshev
    // smoother (which assume SPD) stall - 11 cut-backs in 24 steps and ~230 Krylov
    // iterations per solve on 1e4 hexahedra, against none and ~14 - and SOR breaks down on
    // the zero diagonals GAMG's coarse operators get from the constrained rows (1e5 cells).
    FE2DEM_PETSC(KSPSetType(ksp, KSPGMRES));
    FE2DEM_PETSC(KSPGMRESSetRestart(ksp, 100));
    FE2DEM_PETSC(PCSetType(pc, PCGAMG));
    defaults = "-mg_levels_ksp_type gmres -mg_levels_ksp_max_it 3 -mg_levels_pc_type jacobi ";
    FE2DEM_PETSC(KSPSetTolerances(ksp, 1e-8, PETSC_DEFAULT, PETSC_DEFAULT, 1000));
    Vec xyz;
    FE2DEM_PETSC(VecDuplicate(X_, &xyz));
    const VertexCoordinates coords(mesh_->dm());
    PetscScalar* xa;
    FE2DEM_PETSC(VecGetArray(xyz, &xa));
    for (PetscInt v = mesh_->vertex_begin(); v < mesh_->vertex_end(); ++v) {
      const PetscInt g = mesh_->global_dof(v, 0);
      if (g < 0) continue;
      for (int i = 0; i < mesh_->dim(); ++i) xa[g - mesh_->row_begin() + i] = coords(v)[i];
    }
    FE2DEM_PETSC(VecRestoreArray(xyz, &xa));
    FE2DEM_PETSC(VecSetBlockSize(xyz, mesh_->dim()));
    MatNullSpace ns;
    FE2DEM_PETSC(MatNullSpaceCreateRigidBody(xyz, &ns));
    FE2DEM_PETSC(MatSetNearNullSpace(J_, ns));
    FE2DEM_PETSC(MatNullSpaceDestroy(&ns));
    FE2DEM_PETSC(VecDestroy(&xyz));
  }
  // Defaults: ||R|| below 1e-13 E L^(dim-1) or 1e-10 of the step's initial residual;
  // -snes_atol, -snes_rtol, ... in the options override them.
  FE2DEM_PETSC(SNESSetTolerances(snes_, 1e-13 * force_scale_, 1e-10, 1e-14, max_iterations_, -1));
  FE2DEM_PETSC(SNESSetConvergenceTest(snes_, converged, this, nullptr));
  // A Jacobian that form_jacobian could not evaluate stops the solve (PETSc checks only on
  // request, and the linear solve would otherwise go on with a matrix never assembled).
  FE2DEM_PETSC(SNESSetCheckJacobianDomainError(snes_, PETSC_TRUE));
  // Our defaults first, so that the deck's and the command line's options override them.
  FE2DEM_PETSC(PetscOptionsInsertString(nullptr, (defaults + options).c_str()));
  FE2DEM_PETSC(SNESSetFromOptions(snes_));
  {  // what the options left: a factorisation applied once (the matrix-free retry's preconditioner)
    KSPType kt;
    PCType pt;
    FE2DEM_PETSC(KSPGetType(ksp, &kt));
    FE2DEM_PETSC(PCGetType(pc, &pt));
    direct_ = std::string(kt) == KSPPREONLY && std::string(pt) == PCLU;
  }
  history_.assign(1001, 0.0);
  FE2DEM_PETSC(SNESSetConvergenceHistory(snes_, history_.data(), nullptr, 1000, PETSC_TRUE));
}

std::string Solid::linear_solver() const {
  KSP ksp;
  PC pc;
  KSPType kt;
  PCType pt;
  MatSolverType st = nullptr;
  FE2DEM_PETSC(SNESGetKSP(snes_, &ksp));
  FE2DEM_PETSC(KSPGetPC(ksp, &pc));
  FE2DEM_PETSC(KSPGetType(ksp, &kt));
  FE2DEM_PETSC(PCGetType(pc, &pt));
  std::string s = std::string(kt) + " + " + pt;
  if (std::string(pt) == PCLU || std::string(pt) == PCCHOLESKY) {
    FE2DEM_PETSC(PCFactorGetMatSolverType(pc, &st));
    if (st) s += std::string(" (") + st + ")";
  }
  return s;
}

bool Solid::evaluate(Vec X) {
  const auto t0 = std::chrono::steady_clock::now();
  FE2DEM_PETSC(DMGlobalToLocalBegin(mesh_->dm(), X, INSERT_VALUES, Xloc_));
  FE2DEM_PETSC(DMGlobalToLocalEnd(mesh_->dm(), X, INSERT_VALUES, Xloc_));
  PetscInt n;
  FE2DEM_PETSC(VecGetLocalSize(Xloc_, &n));
  const PetscScalar* u;
  FE2DEM_PETSC(VecGetArrayRead(Xloc_, &u));
  // Every rank must take the same branch (the trials end in a collective).
  if (on_every_rank(cache_ok_ && cached_u_.size() == std::size_t(n) && std::equal(u, u + n, cached_u_.begin()))) {
    FE2DEM_PETSC(VecRestoreArrayRead(Xloc_, &u));
    return true;
  }
  const bool ok = integrator_->evaluate(u, dt_);
  cached_u_.assign(u, u + n);
  FE2DEM_PETSC(VecRestoreArrayRead(Xloc_, &u));
  // This rank's own trials, before it waits for the others (the load balance).
  t_material_ += seconds_since(t0);
  ++n_residuals_;
  cache_ok_ = on_every_rank(ok);
  return cache_ok_;
}

bool Solid::on_every_rank(bool ok) const {
  int local = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&local, &all, 1, MPI_INT, MPI_MIN, comm_);
  return all == 1;
}

void Solid::residual(Vec x, Vec f) {
  const auto t0 = std::chrono::steady_clock::now();
  double flux = integrator_->assemble_force(f);
  MPI_Allreduce(MPI_IN_PLACE, &flux, 1, MPI_DOUBLE, MPI_SUM, comm_);
  force_flux_ = std::sqrt(flux);
  FE2DEM_PETSC(VecAXPY(f, -1.0, fext_));
  if (drum_) drum_->subtract_forces(f);
  // Constrained rows: u_i - u_i(t).
  bnd_->constrain_residual(f, x, time_, bc_scale_);
  t_assembly_ += seconds_since(t0);
}

// PETSc's tests (atol, rtol, stol, divergence), and, for a material whose stress is known
// only to a relative accuracy (a DEM RVE's hold tolerance), ||R|| <= force_tolerance times
// the norm of the element force vectors - the forces that flow through the nodes, which
// do not cancel at equilibrium as the assembled internal forces do (Abaqus' criterion
// compares the residual with a time-averaged element force in the same spirit), added in
// quadrature to those of a stress at the material's stress floor.
PetscErrorCode Solid::converged(SNES snes, PetscInt it, PetscReal xnorm, PetscReal snorm,
                                PetscReal fnorm, SNESConvergedReason* reason, void* ctx) {
  PetscFunctionBeginUser;
  PetscCall(SNESConvergedDefault(snes, it, xnorm, snorm, fnorm, reason, nullptr));
  const auto* s = static_cast<const Solid*>(ctx);
  if (*reason == SNES_CONVERGED_ITERATING && s->force_tolerance_ > 0 &&
      fnorm <= s->force_tolerance_ * std::hypot(s->force_flux_, s->force_floor_))
    *reason = SNES_CONVERGED_FNORM_ABS;
  PetscFunctionReturn(0);
}

// The callbacks turn a failed material evaluation into a domain error (SNES then stops and
// the step is cut back) and any other exception into a PETSc error that carries its text.
PetscErrorCode Solid::form_function(SNES snes, Vec x, Vec f, void* ctx) {
  PetscFunctionBeginUser;
  auto* s = static_cast<Solid*>(ctx);
  try {
    if (!s->evaluate(x) || (s->drum_ && !s->drum_->evaluate(x, s->time_))) {
      PetscCall(SNESSetFunctionDomainError(snes));
      PetscCall(VecSet(f, NAN));
      PetscFunctionReturn(0);
    }
    s->residual(x, f);
  } catch (const std::exception& e) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "%s", e.what());
  }
  PetscFunctionReturn(0);
}

// The assembled Jacobian goes into the preconditioning matrix P; with -snes_mf_operator the
// operator A is PETSc's matrix-free difference of the residual (a check of P's consistency).
PetscErrorCode Solid::form_jacobian(SNES snes, Vec x, Mat A, Mat P, void* ctx) {
  PetscFunctionBeginUser;
  auto* s = static_cast<Solid*>(ctx);
  try {
    if (!s->evaluate(x) || (s->drum_ && !s->drum_->evaluate(x, s->time_))) {
      PetscCall(SNESSetJacobianDomainError(snes));
      PetscFunctionReturn(0);
    }
    // The deferred tangents count as material time; a rank that fails tells the others.
    const auto tm = std::chrono::steady_clock::now();
    const bool ok = s->integrator_->complete_tangents();
    s->t_material_ += seconds_since(tm);
    if (!s->on_every_rank(ok)) {
      PetscCall(SNESSetJacobianDomainError(snes));
      PetscFunctionReturn(0);
    }
    const auto t0 = std::chrono::steady_clock::now();
    s->integrator_->assemble_jacobian(P);
    if (s->drum_) s->drum_->add_jacobian(P);
    s->bnd_->constrain_jacobian(P, s->bc_scale_);
    if (A != P) {
      PetscCall(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
      PetscCall(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
    }
    ++s->n_jacobians_;
    s->t_assembly_ += seconds_since(t0);
  } catch (const std::exception& e) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "%s", e.what());
  }
  PetscFunctionReturn(0);
}

void Solid::set_max_iterations(int n) {
  max_iterations_ = n;
  FE2DEM_PETSC(SNESSetTolerances(snes_, PETSC_DEFAULT, PETSC_DEFAULT, PETSC_DEFAULT, n, PETSC_DEFAULT));
}

void Solid::use_matrix_free(bool on) {
  if (on == matrix_free_) return;
  FE2DEM_CHECK(!on || direct_, "a matrix-free solve needs the direct solver to precondition it");
  KSP ksp;
  FE2DEM_PETSC(SNESGetKSP(snes_, &ksp));
  if (on) {
    if (!Jmf_) FE2DEM_PETSC(MatCreateSNESMF(snes_, &Jmf_));
    FE2DEM_PETSC(SNESSetJacobian(snes_, Jmf_, J_, form_jacobian, this));
    FE2DEM_PETSC(KSPSetType(ksp, KSPGMRES));
    FE2DEM_PETSC(KSPSetTolerances(ksp, 1e-10, PETSC_DEFAULT, PETSC_DEFAULT, 200));
  } else {
    FE2DEM_PETSC(SNESSetJacobian(snes_, J_, J_, form_jacobian, this));
    FE2DEM_PETSC(KSPSetType(ksp, KSPPREONLY));
  }
  matrix_free_ = on;
}

Solid::StepResult Solid::solve(double t, double dt, bool matrix_free) {
  use_matrix_free(matrix_free);
  time_ = t;
  dt_ = dt;
  cache_ok_ = false;
  FE2DEM_PETSC(VecCopy(Xn_, X_));
  if (dt_last_ > 0) {
    FE2DEM_PETSC(VecAXPY(X_, dt / dt_last_, Xn_));
    FE2DEM_PETSC(VecAXPY(X_, -dt / dt_last_, Xprev_));
  }
  bnd_->set_values(X_, t);
  bnd_->external_force(fext_, t);
  if (drum_) drum_->begin_step();
  if (drum_ && drum_->couples_nodes()) {
    // The drum's coupling block follows the contact: each step starts from the mesh's
    // pattern, so that the matrix (and a factorisation's ordering) depends on this step's
    // contact only and a restart repeats the run bit for bit. (Every Jacobian would cost 4x
    // in the elastic rolling example: MUMPS analyses each new pattern.) No assembly here:
    // a final assembly of the emptied matrix would squeeze out the preallocation, and every
    // insertion of the next Jacobian would reallocate (half the run time on 4818 dofs).
    FE2DEM_PETSC(MatResetPreallocation(J_));
  }
  StepResult r;
  // Newton; with an augmented-Lagrangian drum, again from the converged state after each
  // multiplier update until the multipliers settle.
  for (int augmentation = 0;; ++augmentation) {
    const auto t0 = std::chrono::steady_clock::now();
    FE2DEM_PETSC(SNESSolve(snes_, nullptr, X_));
    t_solve_ += seconds_since(t0);
    PetscInt lits;
    FE2DEM_PETSC(SNESGetLinearSolveIterations(snes_, &lits));
    n_linear_ += lits;
    SNESConvergedReason reason;
    FE2DEM_PETSC(SNESGetConvergedReason(snes_, &reason));
    r.converged = reason > 0;
    r.reason = SNESConvergedReasons[reason];
    const bool domain = reason == SNES_DIVERGED_FUNCTION_DOMAIN || reason == SNES_DIVERGED_JACOBIAN_DOMAIN;
    if (domain && !integrator_->last_error().empty())
      r.reason += " (" + integrator_->last_error() + ")";
    else if (domain && drum_ && !drum_->last_error().empty())
      r.reason += " (" + drum_->last_error() + ")";
    integrator_->clear_error();
    PetscInt its, nh;
    FE2DEM_PETSC(SNESGetIterationNumber(snes_, &its));
    r.iterations += static_cast<int>(its);
    PetscReal* h;
    FE2DEM_PETSC(SNESGetConvergenceHistory(snes_, &h, nullptr, &nh));
    r.residual_norms.insert(r.residual_norms.end(), h, h + nh);
    r.augmentations = augmentation;
    if (!r.converged || !drum_ || augmentation == drum_->max_augmentations()) break;
    if (!drum_->evaluate(X_, t) || !drum_->augment()) break;
  }
  // The accepted state's trials (and drum contact), for commit().
  if (r.converged) r.converged = evaluate(X_) && (!drum_ || drum_->evaluate(X_, t));
  return r;
}

void Solid::release(std::size_t b) {
  bnd_->release(b);
  cache_ok_ = false;
  released_this_step_ = true;
  dt_last_ = 0;  // the step is solved again without the predictor
}

void Solid::accept() {
  FE2DEM_CHECK(cache_ok_, "accept() without a converged solve");
  integrator_->commit();
  if (drum_) drum_->commit();
  // After a release the last increment is the body's recovery, not a trend to follow (a
  // cohesionless material extrapolated into tension has no unique state): no predictor
  // from it.
  FE2DEM_PETSC(VecCopy(released_this_step_ ? X_ : Xn_, Xprev_));
  FE2DEM_PETSC(VecCopy(X_, Xn_));
  dt_last_ = dt_;
  released_this_step_ = false;
}

void Solid::reject() {
  FE2DEM_PETSC(VecCopy(Xn_, X_));
  cache_ok_ = false;
}

}  // namespace fe2dem
