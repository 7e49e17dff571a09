// SPDX-License-Identifier: MIT
#pragma once
// `fe2dem probe INPUT.yaml --out DIR`: one material point driven along a deformation path
// (docs/fe2.md, "RVE stress probing"): a DEM RVE (`rve:`) or any registered material
// (`material:`, e.g. a calibrated Cam Clay), optionally consolidated first under an
// isotropic stress, then one or several segments, each isotropic compression (to a strain,
// or under stress control to a mean stress: load-unload cycles), uniaxial strain
// (oedometric), triaxial with a constant lateral stress (mixed control: the lateral
// stretches are solved for with the point's own tangent), an axisymmetric stress path to a
// mean stress p and deviator q (stress probes: both stretches solved for), simple shear or
// an F table.
// Records stress, p, q and the tangent (6x6 Voigt and 9x9 dP/dF) at every step, and for a
// DEM RVE its fabric, coordination and contact regimes; optionally checks an RVE's tangent
// against finite differences.
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "coupling/rve_spec.h"
#include "macro/material/registry.h"

namespace fe2dem {

/// One segment of a path. Segments compose as the stages of a DEM deck's periodic cell do:
/// the total F is the segment's F times the F where the segment started.
struct ProbeSegment {
  std::string kind;        ///< isotropic | oedometric | triaxial | stress | simple_shear | table
  double strain = 0;       ///< final strain: compression positive (axial, or per axis), shear gamma
  int steps = 10;
  double lateral_stress = 0;  ///< triaxial: compressive lateral Cauchy stress, Pa
  /// isotropic under stress control (instead of `strain`): the compressive mean Cauchy
  /// stress reached at the segment's end, linearly from its start's, Pa (0: strain control)
  double pressure = 0;
  /// stress: the compressive mean Cauchy stress and the deviator q = sigma_lateral -
  /// sigma_zz (> 0 in triaxial compression, < 0 in extension) at the segment's end, reached
  /// linearly in (p, q) from its start's, with F = diag(l, l, a) F_start, Pa
  double p = 0, q = 0;
  std::vector<Mat3> table;    ///< table: the segment's F at each step (identity first)
  /// The segment's F at its step k for the kinematic kinds (triaxial: the axial part; the
  /// lateral stretch comes from the solve).
  Mat3 F(int k) const;
};

struct ProbePath {
  std::vector<ProbeSegment> segments;
  int steps() const;
};

/// An isotropic consolidation before the path: the mean Cauchy stress raised to `pressure`
/// in `steps` equal increments, each by Newton on the isotropic stretch with the point's
/// tangent. The path's F is then relative to the consolidated state.
struct ProbeConsolidation {
  double pressure = 0;  ///< compressive, Pa
  int steps = 10;
};

struct ProbeDeck {
  std::string file;
  std::optional<RveSpec> rve;                     ///< `rve:` (a DEM RVE), or
  std::shared_ptr<const MaterialModel> material;  ///< `material:` (a registered model)
  std::optional<ProbeConsolidation> consolidate;
  ProbePath path;
  int tangent_check_every = 0;  ///< FD tangent check every this many steps (0: none; RVE only)
  nlohmann::json echo;
};

ProbeDeck load_probe_deck(const std::string& file, const std::vector<std::string>& overrides = {});

/// Runs the probe; outputs in `out` (probe.csv, tangents.h5, tangent_check.csv, summary.json).
nlohmann::json run_probe(const ProbeDeck& deck, const std::filesystem::path& out, std::ostream* log);

}  // namespace fe2dem
