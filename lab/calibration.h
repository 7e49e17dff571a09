// SPDX-License-Identifier: MIT
#pragma once
// Cam Clay from one DEM material's virtual tests (the thesis's chapter 6, over seeds): the
// hydrostatic test's hardening table and elasticity (linear: the unloading bulk modulus;
// porous: kappa, e0, p_t) and the triaxial tests' critical state line, each with its
// scatter over the seeds, and the Cam Clay material they make. The runs are made by the
// caller (`fe2dem calibrate`); this is the arithmetic on their analyses' summaries
// (lab/protocols.h), so it can be checked on any data.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fe2dem {

struct CalibrationRuns {
  std::vector<nlohmann::json> hydrostatic;            ///< per seed: a `hydrostatic` analysis
  std::vector<double> pressures;                      ///< the triaxial tests' confinements (Pa)
  std::vector<std::vector<nlohmann::json>> triaxial;  ///< [pressure][seed]: a `triaxial` analysis
};

struct CalibrationOptions {
  double nu = 0.3;  ///< Poisson's ratio: not identified by these tests, stated
  int points = 11;  ///< hardening table rows
};

/// Mean, sample standard deviation (0 for one value) and the values.
nlohmann::json scatter(const std::vector<double>& values);

/// The calibration (docs/compare.md): `porous_elasticity`, `linear_elasticity`,
/// `hardening` (log strain, Kirchhoff pressure, with the porous elastic part removed),
/// `hardening_linear` (engineering strain, Cauchy pressure, the linear elastic part
/// removed), `critical_state` (per confinement; the line q = M p + c fitted per seed to the
/// particles' Love-Weber p and q at the critical state, weighted by 1/p^2, and M from the
/// walls as the thesis took it), `not_identified` and `material` (the Cam Clay map a macro
/// deck reads: porous elasticity with a constant shear modulus, nu's at the geometric mean
/// of the table's pressures — the constant-nu law softens in drained shear, docs/macro.md —
/// M and tensile strength c/M from the line, beta = K = 1, the mean hardening table). Throws fe2dem::Error when a run lacks what it needs (no
/// unloading branch, a triaxial without its critical state).
nlohmann::json calibrate_cam_clay(const CalibrationRuns& runs, const CalibrationOptions& opt);

}  // namespace fe2dem
