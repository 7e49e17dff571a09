// SPDX-License-Identifier: MIT
#pragma once
// The thesis's laboratory tests read from the records of one stage (rows of the run's
// time series): uniaxial compaction (section 4.3: bottom-wall stress vs volumetric strain,
// soft and stiff regions, unloading and elastic recovery, centre of mass, top vs bottom
// half), hydrostatic compression (section 6.2: p vs volumetric strain, the unloading bulk
// modulus, and a hardening table in the form of Table 7 for Cam Clay) and the triaxial
// test (section 6.3: p, q, q/p vs axial strain, M at the critical state).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "micro/run.h"
#include "micro/stage_record.h"

namespace fe2dem {

/// Uniaxial compaction of the top wall (bottom and sides fixed). Writes `csv`
/// (eps_vol, wall stresses, centre of mass, half volume fractions, branch) and returns
/// the named results for summary.json.
nlohmann::json analyse_compaction(const StageRecord& r, const std::filesystem::path& csv);

/// Hydrostatic compression by the six walls (their mean stress), or of a periodic cell (the
/// particles' Love-Weber pressure). Writes `csv` (p vs eps_vol and the plastic
/// part) and `hardening_csv` (Table 7 form: point, eps_vol_pl, p_c_Pa, plus eps_vol) with
/// `points` rows equally spaced in plastic volumetric strain on the loading branch. With an
/// unloading branch it also fits porous elasticity (fit_porous_unloading): to every
/// unloading branch of the record at once (each from a peak of the volumetric strain down
/// to 2 % of that peak's pressure: load-unload cycles before the last peak count too, when
/// their pressure halves), with
/// each branch's own fit beside it in `porous_elasticity.branches`, and, when
/// `porous_hardening_csv` is given, writes the hardening table that goes with it: in the
/// model's measures (log strain, Kirchhoff pressure: Cam Clay's `measures: log_kirchhoff`),
/// the plastic strain being the log compaction less the porous elastic part
/// kappa_hat ln((p + p_t)/(p_0 + p_t)).
nlohmann::json analyse_hydrostatic(const StageRecord& r, int points, const std::filesystem::path& csv,
                                   const std::filesystem::path& hardening_csv,
                                   const std::filesystem::path& porous_hardening_csv = {});

/// Porous elasticity fitted to an elastic unloading branch (docs/macro.md): the log
/// volume ln V and Kirchhoff pressure p from the peak on, in the model's law
///     ln V - ln V_peak = -kappa_hat ln((p + p_t) / (p_peak + p_t)).
/// kappa_hat by linear least squares in ln V for each p_t, p_t by a search over
/// [1e-6, 1e3] p_peak (log grid, then golden section); `at_bound` when the best p_t is at
/// an end of that range: at the upper end the branch is linear (no pressure dependence of
/// the stiffness to identify), at the lower one it does not reach low enough pressures.
struct PorousFit {
  double kappa_hat = 0, tensile_limit = 0;
  double rms_ln_volume = 0;  ///< RMS misfit of ln V
  std::vector<double> branch_rms;  ///< per branch, in the order given
  std::size_t rows = 0;
  bool at_bound = false;
};
/// Throws fe2dem::Error with fewer than 4 rows or a branch whose pressure does not fall.
PorousFit fit_porous_unloading(const std::vector<double>& ln_volume, const std::vector<double>& pressure);

/// One unloading branch: ln V and Kirchhoff pressure from its peak on.
struct UnloadingBranch {
  std::vector<double> ln_volume, pressure;
};
/// The same law through several unloading branches at once, each from its own peak: one
/// kappa_hat and p_t for all (the branches' squared misfits summed); rows counts them all.
/// A test's cycles from several peaks identify p_t where one branch from a high peak
/// leaves it loose. Throws as above for any branch, and without branches.
PorousFit fit_porous_unloading(const std::vector<UnloadingBranch>& branches);

/// Porous elasticity tied to the yield pressure (Cam Clay's `tensile_limit_ratio`,
/// `modulus_exponent`, `reference_pressure`) through unloading branches from different
/// peaks, each peak taken as the yield pressure p_c it unloads from: branch b follows the
/// porous law with p_t = chi p_b and kappa_hat (p_b / p_ref)^(1 - m), p_ref the highest peak.
/// kappa_hat by linear least squares for each (chi, m); m by a scan over [0, 1] with golden
/// sections, chi likewise over [1e-3, 1e3] (log) inside it. `at_bound` when chi or m ends at
/// an end of its range.
struct TiedPorousFit {
  double kappa_hat = 0, tensile_limit_ratio = 0, modulus_exponent = 1, reference_pressure = 0;
  double rms_ln_volume = 0;
  std::vector<double> branch_rms;  ///< per branch, in the order given
  std::size_t rows = 0;
  bool ratio_at_bound = false, exponent_at_bound = false;
};
/// Throws fe2dem::Error as fit_porous_unloading does, and unless the highest peak is at
/// least twice the lowest (the exponent is not identified otherwise).
TiedPorousFit fit_tied_porous_unloading(const std::vector<UnloadingBranch>& branches);

/// Triaxial test: sides servo-held, bottom fixed, top strain-controlled. Writes `csv`
/// and returns M = q/p averaged over the last quarter of the axial strain (the critical
/// state), the peak q/p and how well the lateral stress was held.
nlohmann::json analyse_triaxial(const StageRecord& r, const std::filesystem::path& csv);

/// The three as the analyses a `fe2dem dem` run provides (`analysis:` compaction,
/// hydrostatic, triaxial).
StageAnalyses thesis_analyses();

}  // namespace fe2dem
