// SPDX-License-Identifier: MIT
#pragma once
// A material point driven along the homogeneous load paths of the laboratory's virtual
// tests, the way a one-element FE model of each test would load it:
//   uniaxial_strain  a rigid mold: F = diag(1, 1, 1 - eps), eps the axial (= volumetric)
//                    strain; outputs the axial and lateral compressive Cauchy stresses;
//   isotropic        F = (1 - eps)^(1/3) I, eps the volumetric strain 1 - V/V0; outputs p;
//   isotropic_stress the same under stress control (a cell servo's cycles): the record's
//                    abscissa is the mean Cauchy stress p, the isotropic stretch found for
//                    it; outputs the volumetric strain (from the consolidated state);
//   simple_shear     uniaxial strain to `compaction` (F_zz = 1 - c), then simple shear at
//                    that height, F_xz = gamma (1 - c), eps = gamma: the probe's and the DEM
//                    cell's composition; outputs the shear stress sigma_xz and p;
//   triaxial         consolidated isotropically to the confinement, then F_zz = F0 (1 - eps)
//                    with the lateral Cauchy stress held at -confinement (F_xx = F_yy found by
//                    a bracketed secant search); outputs q = sigma_lateral - sigma_axial
//                    (compression positive) and the volumetric strain since the consolidation
//                    (compaction positive: the dilatancy).
// A mold or walls path given a confinement starts there too: consolidated isotropically to
// it (a sample prepared at that pressure), its strain from the consolidated state.
// Strains are compression positive, stresses compression positive. On unloading the
// platens leave the sample where the stress they carry vanishes (a platen cannot pull), as
// the DEM's walls and the FE model's unilateral platen do: walls on every side leave it
// unstressed; a mold's top platen leaves it free to expand upwards (sigma_zz = 0) while the
// sides keep the lateral stress they hold; the state stays there for the records after.
// Each record is reached in sub-steps of at most `max_increment`.
#include <string>
#include <vector>

#include "base/types.h"
#include "macro/material/material_point.h"

namespace fe2dem {

enum class PathKind { uniaxial_strain, isotropic, isotropic_stress, simple_shear, triaxial };

/// "uniaxial_strain", "isotropic", "isotropic_stress", "simple_shear", "triaxial"; throws
/// fe2dem::Error on another name.
PathKind path_kind(const std::string& name);
const char* path_kind_name(PathKind k);

struct PathResponse {
  /// Per record: uniaxial_strain: axial stress, lateral stress; isotropic: p;
  /// isotropic_stress: volumetric strain; simple_shear: shear stress, p; triaxial: q,
  /// volumetric strain.
  std::vector<std::vector<double>> channels;
  std::vector<double> volumetric_strain;  ///< per record (triaxial: since the consolidation)
  bool ok = true;
  std::string error;  ///< why the path stopped (a return mapping that failed, no bracket)
};

/// The names of a path's output channels, in PathResponse::channels order.
std::vector<std::string> path_channels(PathKind k);
/// Whether a channel is a strain (volumetric_strain) rather than a stress.
bool is_strain_channel(const std::string& name);

/// Drives a copy of `point` (its committed state is the sample's initial state) through the
/// strains `strain` (record by record, in the order given: loading, then unloading; for
/// isotropic_stress the mean stresses, Pa).
/// `confinement` (Pa) is the triaxial's lateral stress, and for the other kinds the
/// isotropic stress they start from (0: the material's own initial state); `compaction`
/// the simple shear's uniaxial strain before it. A failure ends the path with ok = false
/// and the remaining records NaN.
PathResponse drive_path(const MaterialPoint& point, PathKind kind, const std::vector<double>& strain,
                        double confinement = 0, double max_increment = 1e-3, double compaction = 0);

}  // namespace fe2dem
