// SPDX-License-Identifier: MIT
// The continuum diagnosis (diagnose/continuum.h): the material-point paths against closed
// forms and against the finite element model of the same tests, and the diagnosis on data
// the finite element solver made with an extension hidden in its material.
#include <gtest/gtest.h>

#include <petscsys.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "base/csv_table.h"
#include "base/error.h"
#include "base/hash.h"
#include "base/input.h"
#include "diagnose/continuum.h"
#include "diagnose/material_paths.h"
#include "macro/fe/deck.h"
#include "macro/fe/run.h"
#include "macro/material/cam_clay_material.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;

const std::string kSource = FE2DEM_SOURCE_DIR;
const std::string kMaterial = kSource + "/data/calibrated/thesis_material_camclay.yaml";

std::shared_ptr<const CamClayParams> calibrated(const std::vector<std::string>& set = {}) {
  std::vector<std::string> changes;
  for (const auto& s : set) changes.push_back("material." + s);
  InputMap f = InputMap::load(kMaterial, changes);
  InputMap m = f.map("material");
  m.string("model");
  return read_cam_clay_params(m, fs::path(kMaterial).parent_path(), true);
}

TEST(MaterialPaths, IsotropicPorousElasticityIsItsClosedForm) {
  // Elastic throughout (the surface far away): p J = p_t (exp(-ln J / kappa_hat) - 1).
  auto p = std::make_shared<CamClayParams>(*calibrated());
  p->initial_plastic_strain = p->hardening.strain_at(3e7, "test");
  const HenckyCamClay point(p);
  const std::vector<double> e = {0.005, 0.01, 0.02, 0.03, 0.02, 0.01};
  const PathResponse r = drive_path(point, PathKind::isotropic, e);
  ASSERT_TRUE(r.ok) << r.error;
  const double pt = p->porous->tensile_limit, kh = p->porous->kappa_hat();
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double J = 1 - e[k];
    const double expected = pt * (std::exp(-std::log(J) / kh) - 1) / J;
    EXPECT_NEAR(r.channels[0][k], expected, 1e-9 * expected) << "record " << k;
  }
}

TEST(MaterialPaths, AConfinedIsotropicPathStartsFromTheConsolidatedState) {
  // Elastic throughout: consolidated to p0 = 6e5 Pa at J0 with p0 J0 = p_t (J0^(-1/kappa_hat)
  // - 1), then strains from there, J = J0 (1 - e), out and back in (a cycle).
  auto p = std::make_shared<CamClayParams>(*calibrated());
  p->initial_plastic_strain = p->hardening.strain_at(3e7, "test");
  const HenckyCamClay point(p);
  const std::vector<double> e = {0.0, 0.004, 0.008, 0.002, -0.001, 0.006};
  const PathResponse r = drive_path(point, PathKind::isotropic, e, 6e5);
  ASSERT_TRUE(r.ok) << r.error;
  const double pt = p->porous->tensile_limit, kh = p->porous->kappa_hat();
  EXPECT_NEAR(r.channels[0][0], 6e5, 1e-3);
  // J0 from the consolidation: solve p_t (J^(-1/kh) - 1) / J = 6e5 by bisection.
  double lo = 0.5, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (pt * (std::pow(m, -1 / kh) - 1) / m > 6e5 ? lo : hi) = m;
  }
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double J = lo * (1 - e[k]);
    const double expected = pt * (std::pow(J, -1 / kh) - 1) / J;
    EXPECT_NEAR(r.channels[0][k], expected, 1e-6 * expected) << "record " << k;
    EXPECT_NEAR(r.volumetric_strain[k], e[k], 1e-14) << "record " << k;
  }
}

TEST(MaterialPaths, IsotropicLoadingFollowsTheHardeningTable) {
  // On the hydrostatic axis Cam Clay yields at p = p_c: the Kirchhoff pressure equals the
  // table at the plastic strain left when the porous law's elastic strain is taken off.
  const auto p = calibrated();
  const HenckyCamClay point(p);
  std::vector<double> e;
  for (int k = 1; k <= 20; ++k) e.push_back(0.015 * k);
  const PathResponse r = drive_path(point, PathKind::isotropic, e);
  ASSERT_TRUE(r.ok) << r.error;
  const double pt = p->porous->tensile_limit, kh = p->porous->kappa_hat();
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double J = 1 - e[k], tau = r.channels[0][k] * J;
    const double eps_pl = -std::log(J) - kh * std::log((tau + pt) / pt);
    EXPECT_NEAR(tau, p->hardening.p_c(eps_pl), 1e-6 * tau) << "record " << k;
  }
}

TEST(MaterialPaths, SimpleShearOfLinearElasticityIsHenckysClosedForm) {
  // Elastic throughout (a linear law, consolidated to p0 = 1.5e7 Pa at the middle of a 3e7 Pa
  // surface, q inside it): F = J0^(1/3) (I + gamma e_x (x) e_z) gives the Kirchhoff
  // shear 2 mu e_xz, e_xz = 2 asinh(gamma/2) / sqrt(gamma^2 + 4), so sigma_xz = 2 mu e_xz / J0,
  // and p stays p0 = -K ln J0 / J0. After a uniaxial strain c the shear is F_xz = gamma
  // (1 - c) at that height: the volume stays 1 - c.
  auto p = std::make_shared<CamClayParams>(*calibrated());
  p->porous.reset();
  p->youngs_modulus = 1e8;
  p->nu = 0.25;
  p->initial_plastic_strain = p->hardening.strain_at(3e7, "test");
  p->validate("test");
  const HenckyCamClay point(p);
  const std::vector<double> g = {0.02, 0.05, 0.08};  // q up to about half of the surface's M a
  const double p0 = 1.5e7;
  const PathResponse r = drive_path(point, PathKind::simple_shear, g, p0);
  ASSERT_TRUE(r.ok) << r.error;
  const double mu = 1e8 / (2 * 1.25), K = 1e8 / (3 * 0.5);
  double lo = 0.5, hi = 1;  // J0 from -K ln J / J = p0
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (-K * std::log(m) / m > p0 ? lo : hi) = m;
  }
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double exz = 2 * std::asinh(g[k] / 2) / std::sqrt(g[k] * g[k] + 4);
    EXPECT_NEAR(r.channels[0][k], 2 * mu * exz / lo, 1e-9 * mu) << "gamma " << g[k];
    EXPECT_NEAR(r.channels[1][k], p0, 1e-9 * mu) << "gamma " << g[k];
  }
  const PathResponse c = drive_path(point, PathKind::simple_shear, g, p0, 1e-3, 0.05);
  ASSERT_TRUE(c.ok) << c.error;
  for (std::size_t k = 0; k < g.size(); ++k) EXPECT_NEAR(c.volumetric_strain[k], 0.05, 1e-12);
  EXPECT_GT(c.channels[1][0], p0);  // the compaction's pressure stays
}

TEST(MaterialPaths, TriaxialHoldsTheConfinementAndEndsAtTheCriticalState) {
  // Drained at constant lateral stress s3: the critical state q = M p, p = s3 + q/3 gives
  // q = 3 M s3 / (3 - M) (Cauchy and Kirchhoff alike at constant volume).
  const auto p = calibrated({"initial_yield_pressure=6e5"});
  const HenckyCamClay point(p);
  std::vector<double> e;
  for (int k = 1; k <= 60; ++k) e.push_back(0.01 * k);
  const PathResponse r = drive_path(point, PathKind::triaxial, e, 6e5);
  ASSERT_TRUE(r.ok) << r.error;
  const double q_cs = 3 * p->M * 6e5 / (3 - p->M);
  EXPECT_NEAR(r.channels[0].back(), q_cs, 0.01 * q_cs);
  EXPECT_GT(r.volumetric_strain.back(), 0.01);  // normally consolidated: it contracts
  EXPECT_NEAR(r.volumetric_strain.back(), r.volumetric_strain[r.volumetric_strain.size() - 2], 1e-4);
  EXPECT_EQ(r.channels[1], r.volumetric_strain);  // the dilatancy is a channel too
}

/// Runs a macro deck (overrides) into a fresh folder; the curve's columns.
CsvTable run_fe(const std::string& deck_file, const std::vector<std::string>& overrides, const std::string& name) {
  const MacroDeck deck = load_macro_deck(deck_file, overrides);
  MacroRunOptions opt;
  opt.out = fs::temp_directory_path() / ("fe2dem_continuum_" + name);
  fs::remove_all(opt.out);
  run_macro(deck, opt, PETSC_COMM_WORLD);
  return CsvTable::read((opt.out / "curve.csv").string());
}

TEST(MaterialPaths, MoldIsTheFiniteElementModelsOneElement) {
  // The one-element FE mold (sides and bottom fixed, a unilateral top platen down to 0.2
  // and back) and the material point at the same strains.
  const CsvTable t = run_fe(kSource + "/inputs/thesis/camclay_one_element_calibrated.yaml", {}, "mold");
  const int ce = t.column("eps_vol"), cz = t.column("szz"), cx = t.column("sxx");
  std::vector<double> e, szz, sxx;
  for (const auto& row : t.rows()) {
    const double x = t.number(row, ce, -1, 1);
    if (row.line <= t.header_line() + 1) continue;  // t = 0
    e.push_back(x);
    szz.push_back(-t.number(row, cz, -1e300, 1e300));
    sxx.push_back(-t.number(row, cx, -1e300, 1e300));
  }
  // In the FE model's steps (2e-3): backward Euler's result depends on the step.
  const PathResponse r = drive_path(HenckyCamClay(calibrated()), PathKind::uniaxial_strain, e, 0, 2e-3 + 1e-12);
  ASSERT_TRUE(r.ok) << r.error;
  const double peak = *std::max_element(szz.begin(), szz.end());
  int compared = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (e[k] <= 0) continue;
    EXPECT_NEAR(r.channels[0][k], szz[k], 1e-6 * peak) << "eps " << e[k];
    EXPECT_NEAR(r.channels[1][k], sxx[k], 1e-6 * peak) << "eps " << e[k];
    ++compared;
  }
  EXPECT_GT(compared, 150);
}

/// A mold compaction, an isotropic load-unload and a drained triaxial made by the FE solver
/// with `set` in the calibrated material, written as CSVs with a seeded 2 % noise, and a
/// dataset on them.
std::string fe_dataset(const std::vector<std::string>& set, const std::string& name, unsigned seed,
                       const std::string& candidates) {
  const fs::path dir = fs::temp_directory_path() / ("fe2dem_continuum_data_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string list;
  for (const auto& s : set) list += (list.empty() ? "" : ", ") + s;
  const std::string material = "material={include: " + kMaterial + ", set: [" + list + "]}";
  NormalDeviates noise(seed);
  {
    const CsvTable t = run_fe(kSource + "/inputs/thesis/camclay_one_element_calibrated.yaml",
                              {material, "steps.dt=0.02", "steps.dt_max=0.02"}, name + "_mold");
    std::ofstream f(dir / "mold.csv");
    f << "strain,axial_Pa,lateral_Pa\n";
    for (const auto& row : t.rows())
      f << t.number(row, t.column("eps_vol"), -1, 1) << ","
        << -t.number(row, t.column("szz"), -1e300, 1e300) * (1 + 0.02 * noise()) << ","
        << -t.number(row, t.column("sxx"), -1e300, 1e300) * (1 + 0.02 * noise()) << "\n";
  }
  {
    // All three faces of a symmetric eighth pressed in by 4 % and back: F = (1 - d/L) I.
    std::ofstream deck(dir / "iso.yaml");
    deck << "title: isotropic load and unload\n"
            "mesh: {box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}}\n"
            "material: {include: " << kMaterial << "}\n"
            "boundary:\n"
            "  - {name: x0, where: {x: min}, displacement: {x: 0}}\n"
            "  - {name: y0, where: {y: min}, displacement: {y: 0}}\n"
            "  - {name: z0, where: {z: min}, displacement: {z: 0}}\n"
            "  - {name: x1, where: {x: max}, displacement: {x: {table: [[0, 0], [1, -0.004], [2, 0]]}}}\n"
            "  - {name: y1, where: {y: max}, displacement: {y: {table: [[0, 0], [1, -0.004], [2, 0]]}}}\n"
            "  - {name: z1, where: {z: max}, displacement: {z: {table: [[0, 0], [1, -0.004], [2, 0]]}}}\n"
            "steps: {end_time: 1.9, dt: 0.02, dt_max: 0.02}\n";
    deck.close();
    const CsvTable t = run_fe((dir / "iso.yaml").string(), {material}, name + "_iso");
    std::ofstream f(dir / "iso.csv");
    f << "strain,p_Pa\n";
    for (const auto& row : t.rows())
      f << t.number(row, t.column("eps_vol"), -1, 1) << "," << t.number(row, t.column("p"), -1e300, 1e300) * (1 + 0.02 * noise())
        << "\n";
  }
  {
    // The thesis's one-element triaxial: the sides' nominal traction and the top's descent
    // start together (the driver consolidates first, then shears at a Cauchy confinement).
    std::string tx_set = list.empty() ? "initial_yield_pressure=6e5" : list + ", initial_yield_pressure=6e5";
    const CsvTable t = run_fe(kSource + "/inputs/thesis/camclay_one_element_triaxial.yaml",
                              {"material={include: " + kMaterial + ", set: [" + tx_set + "]}", "steps.dt=0.02",
                               "steps.dt_max=0.02"},
                              name + "_triaxial");
    std::ofstream f(dir / "triaxial.csv");
    f << "strain,q_Pa\n";
    for (const auto& row : t.rows())
      f << -10 * t.number(row, t.column("top_uz"), -1, 1) << "," << t.number(row, t.column("q"), -1e300, 1e300) * (1 + 0.02 * noise())
        << "\n";
  }
  std::ofstream ds(dir / "dataset.yaml");
  ds << "name: " << name << "\nmaterial: " << kMaterial
     << "\npaths:\n"
        "  - {name: mold, kind: uniaxial_strain, curve: {file: mold.csv, strain: strain, channels: {axial: axial_Pa, "
        "lateral: lateral_Pa}}}\n"
        "  - {name: iso, kind: isotropic, curve: {file: iso.csv, strain: strain, channels: {p: p_Pa}}}\n"
        "  - {name: triaxial, kind: triaxial, confinement: 6e5, curve: {file: triaxial.csv, strain: strain, "
        "channels: {q: q_Pa}}}\n"
        "diagnosis: {max_evaluations: 400, points_per_branch: 10, candidates: ["
     << candidates << "]}\n";
  return (dir / "dataset.yaml").string();
}

/// The diagnosis of fe_dataset(set, name, seed); its material's M in *M.
nlohmann::json diagnose_fe_data(const std::vector<std::string>& set, const std::string& name, unsigned seed,
                                double* M = nullptr,
                                const std::string& candidates = "nonassociated_flow, wet_side_shape") {
  const std::string file = fe_dataset(set, name, seed, candidates);
  const ContinuumDataset d = read_continuum_dataset(file);
  if (M) *M = d.material.M;
  const fs::path out = fs::path(file).parent_path() / "out";
  fs::create_directories(out);
  return diagnose_continuum(d, out, nullptr);
}

/// A fitted parameter of a candidate in a summary: {value, standard error}.
std::pair<double, double> fitted(const nlohmann::json& s, const std::string& candidate, const std::string& param) {
  for (const auto& c : s["candidates"])
    if (c["name"] == candidate) {
      const auto& p = c["parameters"][param];
      return {p["value"].get<double>(), p["std_error"].is_number() ? p["std_error"].get<double>() : NAN};
    }
  ADD_FAILURE() << "no candidate " << candidate;
  return {NAN, NAN};
}

TEST(ContinuumDiagnosis, NamesNonAssociatedFlowHiddenInTheFiniteElementModelsData) {
  double M = 0;
  const nlohmann::json s = diagnose_fe_data({"flow_M=1.5"}, "flow", 7, &M);
  ASSERT_EQ(s["cause"], "nonassociated_flow") << s.dump(1);
  const auto [ratio, se] = fitted(s, "nonassociated_flow", "flow_ratio");
  EXPECT_NEAR(ratio, 1.5 / M, 2 * se) << "flow ratio " << ratio << " +- " << se;
  EXPECT_GT(s["heldout_gain"].get<double>(), 0.3);
}

TEST(ContinuumDiagnosis, NamesAWetSideShapeHiddenInTheFiniteElementModelsData) {
  const nlohmann::json s = diagnose_fe_data({"beta=0.5"}, "beta", 9);
  ASSERT_EQ(s["cause"], "wet_side_shape") << s.dump(1);
  // The FE triaxial loads its sides with the top and holds a nominal traction, where the
  // model consolidates first at a Cauchy confinement: that difference of form moves beta
  // by more than its standard error (measured 0.588 +- 0.033), so the check is on 20 %.
  const auto [beta, se] = fitted(s, "wet_side_shape", "beta");
  EXPECT_NEAR(beta, 0.5, 0.1) << "beta " << beta << " +- " << se;
}

TEST(ContinuumDiagnosis, NamesAnElasticityTiedToTheYieldPressureHiddenInTheFiniteElementModelsData) {
  // The calibrated material with p_t = 2 p_c in place of its 3.4e7 Pa: the mold unloads
  // from about 1e7 Pa, the isotropic test from about 2e5 Pa, so no one p_t fits both.
  const nlohmann::json s =
      diagnose_fe_data({"'elasticity={model: porous, kappa: 0.5164885239, e0: 1.092906857, tensile_limit_ratio: 2, "
                        "shear_modulus: 64850842.69}'"},
                       "tied", 11, nullptr, "tied_elasticity, wet_side_shape");
  ASSERT_EQ(s["cause"], "tied_elasticity") << s.dump(1);
  const auto [chi, se] = fitted(s, "tied_elasticity", "tensile_limit_ratio");
  EXPECT_NEAR(chi, 2, 2 * se) << "chi " << chi << " +- " << se;
  EXPECT_LT(se, 0.3 * chi);
  EXPECT_GT(s["heldout_gain"].get<double>(), 0.3);
}

TEST(ContinuumDiagnosis, TheCalibratedMaterialsOwnDataShowNoDiscrepancy) {
  EXPECT_EQ(diagnose_fe_data({"beta=1.0"}, "control", 8)["cause"], "no significant discrepancy");
}

TEST(ContinuumDiagnosis, ReplicatesAreAveragedAndTheirScatterIsInTheResidualsMeasure) {
  // Two files, the second 1.2 times the first: the mean on the first's strains, and with a
  // negligible stress floor the scatter sd(ln v) = ln(1.2)/sqrt(2) at every record. The unloading ends
  // at the first tensile record (the third file's platen pulls on after it).
  const fs::path dir = fs::temp_directory_path() / "fe2dem_continuum_replicates";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "a.csv") << "e,s\n0,1e3\n0.1,1e5\n0.2,3e5\n0.15,1e5\n0.1,-2e4\n0.05,-1e4\n0.02,-5e3\n";
  std::ofstream(dir / "b.csv") << "e,s\n0,1.2e3\n0.1,1.2e5\n0.2,3.6e5\n0.15,1.2e5\n0.1,-2.4e4\n0.05,-1.2e4\n0.02,-6e3\n";
  std::ofstream(dir / "d.yaml") << "name: replicates\nmaterial: " << kMaterial
                                << "\npaths:\n  - {name: walls, kind: isotropic, curve: {file: [a.csv, b.csv], strain: e, "
                                   "channels: {p: s}}}\ndiagnosis: {points_per_branch: 8, stress_floor: 1e-12}\n";
  const ContinuumDataset d = read_continuum_dataset((dir / "d.yaml").string());
  const ContinuumPath& p = d.paths[0];
  ASSERT_EQ(p.strain.size(), 8u + 4u);
  for (std::size_t k = 0; k < p.strain.size(); ++k) {
    if (p.measured[0][k] > 0) EXPECT_NEAR(p.scatter[0][k], std::log(1.2) / std::sqrt(2.0), 1e-6) << "record " << k;
  }
  EXPECT_NEAR(p.measured[0][7], 1.1 * 3e5, 1e-6);  // the loading's end, the two averaged
  EXPECT_NEAR(p.strain.back(), 0.1, 1e-12);          // unloading stops at the first tensile record
  EXPECT_EQ(p.dropped_in_tension, 2 * 2);            // 0.05 and 0.02 in each file
}

TEST(ContinuumDiagnosis, LoadUnloadCyclesAreSplitIntoTheirBranches) {
  // Strain 0 -> 0.03 -> 0.01 -> 0.04 -> 0.02 with a jitter of 1e-4 (below 2 % of the range:
  // no branch): four branches, 8 records on a loading one and 4 on an unloading one, each
  // from where the last ended; a replicate with another number of branches is refused.
  const fs::path dir = fs::temp_directory_path() / "fe2dem_continuum_cycles";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "a.csv");
    f << "e,s\n";
    double e = 0;
    const auto go = [&](double to) {
      for (int i = 1; i <= 20; ++i) {
        const double x = e + (to - e) * i / 20 + (i % 2 ? 1e-4 : 0);
        f << x << "," << 1e7 * x + 1e5 << "\n";
      }
      e = to;
    };
    f << "0,1e5\n";
    for (double to : {0.03, 0.01, 0.04, 0.02}) go(to);
  }
  std::ofstream(dir / "b.csv") << "e,s\n0,1e5\n0.03,4e5\n0.01,2e5\n";
  const auto dataset = [&](const std::string& files) {
    std::ofstream(dir / "d.yaml") << "name: cycles\nmaterial: " << kMaterial
                                  << "\npaths:\n  - {name: cell, kind: isotropic, confinement: 1e5, curve: {file: "
                                  << files << ", strain: e, channels: {p: s}}}\ndiagnosis: {points_per_branch: 8}\n";
    return read_continuum_dataset((dir / "d.yaml").string());
  };
  const ContinuumDataset d = dataset("a.csv");
  const ContinuumPath& p = d.paths[0];
  EXPECT_EQ(p.confinement, 1e5);
  ASSERT_EQ(p.strain.size(), 8u + 4u + 8u + 4u);
  const std::vector<double> ends = {0.03, 0.01, 0.04, 0.02};
  for (std::size_t b = 0, k = 0; b < 4; ++b) {
    const std::size_t n = b % 2 ? 4 : 8;
    for (std::size_t i = 0; i < n; ++i, ++k) EXPECT_EQ(p.unloading[k], b % 2 == 1) << "record " << k;
    EXPECT_NEAR(p.strain[k - 1], ends[b], 2e-4) << "branch " << b;
    EXPECT_NEAR(p.measured[0][k - 1], 1e7 * p.strain[k - 1] + 1e5, 1e7 * 2e-4) << "branch " << b;
  }
  try {
    dataset("[a.csv, b.csv]");
    ADD_FAILURE() << "replicates with 4 and 2 branches accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("b.csv: path 'cell' has 2 branches"), std::string::npos) << e.what();
  }
}

TEST(ContinuumDiagnosis, BadInputNamesTheFileAndKey) {
  const fs::path dir = fs::temp_directory_path() / "fe2dem_continuum_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "c.csv") << "e,s\n0,0\n0.1,1e5\n0.2,3e5\n";
  const auto write = [&](const std::string& body) {
    std::ofstream(dir / "d.yaml") << "name: bad\nmaterial: " << kMaterial << "\npaths:\n" << body;
    return (dir / "d.yaml").string();
  };
  const auto message = [&](const std::string& body) {
    try {
      read_continuum_dataset(write(body));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("  - {name: a, kind: triaxial, confinement: 6e5, curve: {file: c.csv, strain: e, channels: {axial: s}}}\n")
                .find("measures q"),
            std::string::npos);
  EXPECT_NE(message("  - {name: a, kind: shear, curve: {file: c.csv, strain: e, channels: {p: s}}}\n").find("kind"),
            std::string::npos);
  EXPECT_NE(message("  - {name: a, kind: isotropic, curve: {file: none.csv, strain: e, channels: {p: s}}}\n")
                .find("none.csv does not exist"),
            std::string::npos);
  EXPECT_NE(message("  - {name: a, kind: isotropic, curve: {file: c.csv, strain: eps, channels: {p: s}}}\n").find("eps"),
            std::string::npos);
  EXPECT_NE(message("  - {name: a, kind: isotropic, curve: {file: c.csv, strain: e, channels: {p: s}}}\n"
                    "diagnosis: {candidates: [crushing]}\n")
                .find("crushing"),
            std::string::npos);
}

}  // namespace
}  // namespace fe2dem
