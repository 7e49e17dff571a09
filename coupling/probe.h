// SPDX-License-Identifier: MIT
#pragma once
// `fe2dem probe INPUT.yaml --out DIR`: one DEM RVE driven along a deformation path
// (docs/fe2.md, "RVE stress probing"): isotropic compression, uniaxial strain
// (oedometric), triaxial with a constant lateral stress (mixed control: the lateral
// stretches are solved for with the RVE's own tangent), simple shear, or an F table.
// Records stress, p, q, the tangent (6x6 Voigt and 9x9 dP/dF), fabric, coordination and
// contact regimes at every step; optionally checks the tangent against finite differences.
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "coupling/rve_spec.h"

namespace fe2dem {

struct ProbePath {
  std::string kind;        ///< isotropic | oedometric | triaxial | simple_shear | table
  double strain = 0;       ///< final strain: compression positive (axial, or per axis), shear gamma
  int steps = 10;
  double lateral_stress = 0;  ///< triaxial: compressive lateral Cauchy stress, Pa
  std::vector<Mat3> table;    ///< table: F at each step
  /// F at step k for the kinematic paths (triaxial: the axial part; lateral from the solve).
  Mat3 F(int k) const;
};

struct ProbeDeck {
  std::string file;
  RveSpec rve;
  ProbePath path;
  int tangent_check_every = 0;  ///< FD tangent check every this many steps (0: none)
  nlohmann::json echo;
};

ProbeDeck load_probe_deck(const std::string& file, const std::vector<std::string>& overrides = {});

/// Runs the probe; outputs in `out` (probe.csv, tangents.h5, tangent_check.csv, summary.json).
nlohmann::json run_probe(const ProbeDeck& deck, const std::filesystem::path& out, std::ostream* log);

}  // namespace fe2dem
