// SPDX-License-Identifier: MIT
#include "macro/fe/integrator.h"

#include <cmath>
#include <cstdint>

#include "base/error.h"
#include "base/hash.h"
#include "base/parallel.h"
#include "macro/fe/petsc_check.h"

namespace fe2dem {

ElementIntegrator::ElementIntegrator(const FeMesh& mesh,
                                     const std::vector<std::unique_ptr<MaterialPoint>>& prototypes,
                                     double fbar)
    : mesh_(mesh), theta_(fbar) {
  FE2DEM_CHECK(!prototypes.empty(), "a solid needs at least one material prototype");
  const int dim = mesh.dim(), nn = mesh.nodes_per_cell(), nq = mesh.gauss_points_per_cell();
  const double L = mesh.size();
  const double* lo = mesh.lower();
  mp_.reserve(static_cast<std::size_t>(mesh.local_cells() * nq));
  const VertexCoordinates coords(mesh.dm());
  const std::vector<PetscInt>& cv = mesh.cell_vertices();
  for (int c = 0; c < mesh.local_cells(); ++c) {
    std::uint64_t key = 0x9e3779b97f4a7c15ULL;
    for (int i = 0; i < dim; ++i) {
      double x = 0;
      for (int a = 0; a < nn; ++a) x += coords(cv[c * nn + a])[i];
      key = splitmix64(key ^ std::uint64_t(std::llround((x / nn - lo[i]) / (1e-9 * L))));
    }
    for (int g = 0; g < nq; ++g)
      mp_.push_back(prototypes[splitmix64(key ^ std::uint64_t(g)) % prototypes.size()]->clone());
  }
  resp_.resize(mp_.size());
  F_.assign(mp_.size(), Mat3::Identity());
  Fm_ = F_;
  alpha_.assign(mp_.size(), 1.0);
  F0_.assign(static_cast<std::size_t>(mesh.local_cells()), Mat3::Identity());
}

namespace {

/// F = I + grad u from the element's nodal displacements and dN/dX (column-major nodes x dim).
Mat3 deformation_gradient(const PetscScalar* u, const PetscInt* ldof, const double* G, int nn, int dim) {
  Mat3 F = Mat3::Identity();
  for (int a = 0; a < nn; ++a) {
    const PetscScalar* ua = u + ldof[a];
    for (int i = 0; i < dim; ++i)
      for (int J = 0; J < dim; ++J) F(i, J) += ua[i] * G[J * nn + a];
  }
  return F;
}

/// Adds a point's share of the element forces, fe_(a i) += w sum_J P_iJ dN_a/dX_J, for a
/// nominal stress P at a point with dN/dX G (column-major nodes x dim).
void add_point_forces(const Mat3& P, const double* G, double w, int nn, int dim, double* fe) {
  for (int a = 0; a < nn; ++a)
    for (int i = 0; i < dim; ++i) {
      double s = 0;
      for (int J = 0; J < dim; ++J) s += P(i, J) * G[J * nn + a];
      fe[a * dim + i] += s * w;
    }
}

}  // namespace

bool ElementIntegrator::evaluate(const PetscScalar* u, double dt) {
  const int dim = mesh_.dim(), nn = mesh_.nodes_per_cell(), nq = mesh_.gauss_points_per_cell();
  const std::vector<PetscInt>& ldof = mesh_.cell_local_dofs();
  for (int c = 0; c < mesh_.local_cells(); ++c) {
    const PetscInt* ld = &ldof[static_cast<std::size_t>(c * nn)];
    double J0 = 1;
    if (theta_ > 0) {
      F0_[c] = deformation_gradient(u, ld, mesh_.dNdX_centre(c), nn, dim);
      J0 = F0_[c].determinant();  // in plane strain F_33 = 1: the in-plane determinant
    }
    for (int g = 0; g < nq; ++g) {
      const std::size_t k = static_cast<std::size_t>(c * nq + g);
      F_[k] = Fm_[k] = deformation_gradient(u, ld, mesh_.dNdX(c, g), nn, dim);
      if (theta_ == 0) continue;
      const double J = F_[k].determinant();
      if (!(J > 0 && J0 > 0)) {
        last_error_ = "an element inverted (det F = " + std::to_string(J) + " at a Gauss point, " +
                      std::to_string(J0) + " at its centre)";
        return false;
      }
      alpha_[k] = std::pow(J0 / J, theta_ / dim);
      Fm_[k].topLeftCorner(dim, dim) *= alpha_[k];
    }
  }
  try {
    parallel_for(mp_.size(), threads_, [&](std::size_t k) { resp_[k] = mp_[k]->trial(Fm_[k], dt); });
  } catch (const Error& e) {
    last_error_ = e.what();
    return false;
  }
  return true;
}

bool ElementIntegrator::complete_tangents() {
  try {
    parallel_for(mp_.size(), threads_, [&](std::size_t k) {
      if (!resp_[k].tangent_deferred) return;
      resp_[k].dPdF = mp_[k]->deferred_tangent();
      resp_[k].tangent_deferred = false;
    });
  } catch (const Error& e) {
    last_error_ = e.what();
    return false;
  }
  return true;
}

void ElementIntegrator::commit() {
  for (auto& m : mp_) m->commit();
}

void ElementIntegrator::element_dofs(int c, std::vector<PetscInt>& idx) const {
  const int dim = mesh_.dim(), nn = mesh_.nodes_per_cell();
  const std::vector<PetscInt>& gdof = mesh_.cell_global_dofs();
  for (int a = 0; a < nn; ++a)
    for (int i = 0; i < dim; ++i) idx[a * dim + i] = gdof[c * nn + a] + i;
}

double ElementIntegrator::assemble_force(Vec f) const {
  const int dim = mesh_.dim(), nn = mesh_.nodes_per_cell(), nq = mesh_.gauss_points_per_cell();
  double flux = 0;
  FE2DEM_PETSC(VecSet(f, 0));
  std::vector<PetscInt> idx(static_cast<std::size_t>(nn * dim));
  std::vector<PetscScalar> fe(idx.size());
  for (int c = 0; c < mesh_.local_cells(); ++c) {
    std::fill(fe.begin(), fe.end(), 0.0);
    for (int g = 0; g < nq; ++g) {
      const std::size_t k = static_cast<std::size_t>(c * nq + g);
      // F-bar's nominal stress alpha P(F_bar)
      add_point_forces(resp_[k].P, mesh_.dNdX(c, g), mesh_.weight(k) * alpha_[k], nn, dim, fe.data());
    }
    element_dofs(c, idx);
    for (double v : fe) flux += v * v;
    FE2DEM_PETSC(VecSetValues(f, nn * dim, idx.data(), fe.data(), ADD_VALUES));
  }
  FE2DEM_PETSC(VecAssemblyBegin(f));
  FE2DEM_PETSC(VecAssemblyEnd(f));
  return flux;
}

double ElementIntegrator::unit_stress_flux() const {
  const int dim = mesh_.dim(), nn = mesh_.nodes_per_cell(), nq = mesh_.gauss_points_per_cell();
  double flux = 0;
  std::vector<double> fe(static_cast<std::size_t>(nn * dim));
  for (int c = 0; c < mesh_.local_cells(); ++c) {
    std::fill(fe.begin(), fe.end(), 0.0);
    for (int g = 0; g < nq; ++g)
      add_point_forces(Mat3::Identity(), mesh_.dNdX(c, g), mesh_.weight(static_cast<std::size_t>(c * nq + g)), nn,
                       dim, fe.data());
    for (double v : fe) flux += v * v;
  }
  return flux;
}

void ElementIntegrator::assemble_jacobian(Mat A) const {
  const int dim = mesh_.dim(), nn = mesh_.nodes_per_cell(), nq = mesh_.gauss_points_per_cell();
  const int nd = nn * dim;
  FE2DEM_PETSC(MatZeroEntries(A));
  std::vector<PetscInt> idx(static_cast<std::size_t>(nd));
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Ke(nd, nd);
  Mat9 Dbar;
  Eigen::VectorXd qa(nd), r0(nd);
  for (int c = 0; c < mesh_.local_cells(); ++c) {
    Ke.setZero();
    if (theta_ > 0) {  // r0_(b k) = F_0^-T : dF_0 / du_(b k) = sum_L F_0^-T(k, L) dN_b/dX_L at the centre
      const Mat3 F0iT = F0_[c].inverse().transpose();
      const double* G0 = mesh_.dNdX_centre(c);
      for (int b = 0; b < nn; ++b)
        for (int kk = 0; kk < dim; ++kk) {
          double s = 0;
          for (int L = 0; L < dim; ++L) s += F0iT(kk, L) * G0[L * nn + b];
          r0[b * dim + kk] = s;
        }
    }
    for (int g = 0; g < nq; ++g) {
      const std::size_t k = static_cast<std::size_t>(c * nq + g);
      const double* G = mesh_.dNdX(c, g);
      FE2DEM_CHECK(!resp_[k].tangent_deferred, "assemble_jacobian: the tangents are not complete");
      const double w = mesh_.weight(k);
      const Mat9* Dp = &resp_[k].dPdF;
      if (theta_ > 0) {
        // d(alpha P(F_bar)) = alpha^2 D dF + c Q (F_0^-T : dF_0 - F^-T : dF), c = theta alpha / d,
        // with Q = P + alpha D : F (in-plane sums in 2D) and D the material's dP/dF at F_bar.
        const double a = alpha_[k], ca = theta_ * a / dim;
        const Mat9& D = resp_[k].dPdF;
        const Mat3 FiT = F_[k].inverse().transpose();
        Mat3 Q = resp_[k].P;
        for (int i = 0; i < dim; ++i)
          for (int J = 0; J < dim; ++J)
            for (int kk = 0; kk < dim; ++kk)
              for (int L = 0; L < dim; ++L) Q(i, J) += a * D(voigt9(i, J), voigt9(kk, L)) * F_[k](kk, L);
        Dbar = a * a * D;
        for (int i = 0; i < dim; ++i)
          for (int J = 0; J < dim; ++J)
            for (int kk = 0; kk < dim; ++kk)
              for (int L = 0; L < dim; ++L) Dbar(voigt9(i, J), voigt9(kk, L)) -= ca * Q(i, J) * FiT(kk, L);
        Dp = &Dbar;
        // The coupling to the centre: K_(a i),(b k) += w c (sum_J Q_iJ dN_a/dX_J) r0_(b k).
        qa.setZero();
        add_point_forces(Q, G, w * ca, nn, dim, qa.data());
        Ke.noalias() += qa * r0.transpose();
      }
      const Mat9& D = *Dp;
      // B_a(i, J) = dN_a/dX_J; K_(a i),(b k) = sum_JL B_a,J D(iJ, kL) B_b,L w
      for (int a = 0; a < nn; ++a)
        for (int i = 0; i < dim; ++i) {
          double t[3][3] = {};  // t[k][L] = sum_J G_aJ D(iJ,kL)
          for (int J = 0; J < dim; ++J) {
            const double gaJ = G[J * nn + a];
            for (int kk = 0; kk < dim; ++kk)
              for (int L = 0; L < dim; ++L) t[kk][L] += gaJ * D(voigt9(i, J), voigt9(kk, L));
          }
          for (int b = 0; b < nn; ++b)
            for (int kk = 0; kk < dim; ++kk) {
              double s = 0;
              for (int L = 0; L < dim; ++L) s += t[kk][L] * G[L * nn + b];
              Ke(a * dim + i, b * dim + kk) += s * w;
            }
        }
    }
    element_dofs(c, idx);
    FE2DEM_PETSC(MatSetValues(A, nd, idx.data(), nd, idx.data(), Ke.data(), ADD_VALUES));
  }
  FE2DEM_PETSC(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  FE2DEM_PETSC(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
}

std::vector<ElementIntegrator::CellIntegral> ElementIntegrator::cell_integrals() const {
  const int nq = mesh_.gauss_points_per_cell();
  std::vector<CellIntegral> out(static_cast<std::size_t>(mesh_.local_cells()));
  for (int c = 0; c < mesh_.local_cells(); ++c) {
    CellIntegral& ci = out[static_cast<std::size_t>(c)];
    for (int g = 0; g < nq; ++g) {
      const std::size_t k = static_cast<std::size_t>(c * nq + g);
      const double w = mesh_.weight(k);
      ci.tau += resp_[k].P * Fm_[k].transpose() * w;
      ci.F += Fm_[k] * w;
      ci.volume += F_[k].determinant() * w;
      ci.volume0 += w;
      ci.plastic_volumetric_strain += resp_[k].plastic_volumetric_strain * w;
      ci.stored_energy += resp_[k].stored_energy * w;
      ++ci.points;
      ci.linearised += resp_[k].linearised;
    }
  }
  return out;
}

}  // namespace fe2dem
