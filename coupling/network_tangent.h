// SPDX-License-Identifier: MIT
#pragma once
// The stiffness of a periodic DEM packing's contact network, condensed onto the cell's
// deformation (docs/fe2.md, "The condensed tangent").
//
// Perturb a relaxed packing by a homogeneous displacement gradient G (delta H = G H) and
// by fluctuations q of every particle's translation and rotation. Each contact's
// linearised force follows from its current branch of the law - k1 while loading, k2
// unloading, -kc on the adhesive branch, the normal force's geometric term f_n/|r|, a
// sticking tangential spring (kt on the tangent plane), a sliding one (Coulomb's return:
// the limit follows the normal force, kt acts across the slip direction), sticking rolling
// and torsion springs. Equilibrium of the fluctuations, A_ff q + A_fG G = 0, is solved with
// a sparse LU (particles without contacts are left out, the rest regularised by a relative
// `regularisation` on the diagonal, which fixes the free rigid translation and any floppy
// mode), and the Love-Weber stress's change gives
//   d(sigma V)/dG = S_G - S_q A_ff^-1 A_fG        (condensed)
//   d(sigma V)/dG = S_G                           (affine, Voigt: q = 0).
#include <vector>

#include "macro/material/material_point.h"
#include "micro/system.h"

namespace fe2dem {

struct NetworkTangent {
  Mat9 dsigmaV_dG = Mat9::Zero();  ///< d(sigma V)_ab / dG_cd at (voigt9(a,b), voigt9(c,d)), N m
  int contacts = 0;                ///< touching particle-particle contacts
  int active_particles = 0;        ///< particles with at least one contact
  int rattlers = 0;                ///< particles with fewer than two contacts
};

/// The network tangent of a relaxed periodic system; `affine` skips the condensation.
/// `loading` (per entry of s.pairs(), optional) marks the contacts whose normal law is on
/// its loading branch - for a trial, those whose largest overlap grew during it (a contact
/// that loaded and then backed off a little while the cell was held responds to the
/// increment with k1: its delta_max moves with it); without it, delta = delta_max decides.
NetworkTangent network_tangent(const System& s, bool affine, double regularisation = 1e-9,
                               const std::vector<char>* loading = nullptr);

/// dP/dF at deformation gradient F (relative to a reference of volume V0) from
/// d(sigma V)/dG and the Cauchy stress sigma: P = (sigma V / V0) F^-T, G = dF F^-1.
Mat9 first_piola_tangent(const Mat9& dsigmaV_dG, const Mat3& sigma, const Mat3& F, double V,
                         double V0);

/// The spatial tangent dsigma_ab/dG_cd (G = dF F^-1) of any material point's response.
Mat9 spatial_tangent(const Mat3& P, const Mat9& dPdF, const Mat3& F);
/// The 6x6 Voigt matrix (xx yy zz yz xz xy; engineering shear strains) of the symmetric
/// part of a spatial tangent.
Eigen::Matrix<double, 6, 6> voigt6(const Mat9& spatial);

}  // namespace fe2dem
