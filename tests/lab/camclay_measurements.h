// SPDX-License-Identifier: MIT
#pragma once
// A Cam Clay material point run through the DEM laboratory's tests and recorded as the DEM
// records them (engineering strains from the stage's start, wall stresses compression
// positive, the Love-Weber stress tension positive, Cauchy stresses): the FE model as the
// "measurement" that a calibration must return the parameters of.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "base/csv_table.h"
#include "base/error.h"
#include "coupling/probe.h"
#include "lab/yield_surface.h"
#include "macro/material/cam_clay.h"
#include "micro/stage_record.h"

namespace fe2dem::test {

/// Table 7's hardening (engineering strain, Cauchy pressure), porous elasticity with
/// e0 = 0.8 and the given kappa, p_t and shear modulus G (0: nu = 0.3), M as given.
/// Drained shear needs the
/// elastic compliance kappa_hat p / (p + p_t) below the hardening's p_c / (dp_c/deps_pl)
/// (Cam Clay's lambda > kappa), which Table 7 gives only from a few 1e5 Pa on.
inline std::shared_ptr<CamClayParams> porous_cam_clay(double kappa, double M, double p_t = 2e3, double G = 0) {
  const std::vector<double> eng = {0.000, 0.007, 0.028, 0.061, 0.100, 0.143, 0.184, 0.220, 0.248, 0.265, 0.271};
  const std::vector<double> pcs = {5.084e3, 1.327e5, 3.202e5, 8.315e5, 2.161e6, 4.586e6,
                                   8.934e6, 1.411e7, 1.907e7, 2.278e7, 2.418e7};
  auto c = std::make_shared<CamClayParams>();
  c->nu = 0.3;
  c->M = M;
  c->porous = PorousElasticity{kappa, 0.8, p_t, G};
  c->hardening = HardeningTable::from_engineering_cauchy(eng, pcs, "table 7");
  c->validate("test");
  return c;
}

/// Hydrostatic compression from the unstressed state to a log compaction `peak` in 500
/// records, then unloading to 1 % of the peak pressure in 200: the walls' record
/// (stage_volumetric_strain, mean_wall_stress_Pa, volume_fraction at 1/(1 + e0)). At each
/// log compaction of `cycles` (below `peak`) the loading stops for an unloading to 10 % of
/// the pressure there and a reloading, 60 records each.
inline StageRecord camclay_hydrostatic(const std::shared_ptr<CamClayParams>& c, double peak,
                                       const std::vector<double>& cycles = {}) {
  HenckyCamClay m(c);
  StageRecord r({"stage_volumetric_strain", "mean_wall_stress_Pa", "volume_fraction"});
  const double nu0 = 1 / (1 + c->porous->e0);
  const auto record = [&](double ec) {
    const Mat3 F = std::exp(-ec / 3) * Mat3::Identity();
    const MaterialResponse res = m.trial(F, 1);
    m.commit();
    const double J = std::exp(-ec);
    r.add({1 - J, pressure(res.P * F.transpose()) / J, nu0 / J});
  };
  // From the log compaction `top` on the normal consolidation line, elastically down to the
  // fraction f of its pressure in `rows` records: -ln J = e_pl + kappa_hat ln((p + p_t)/p_t)
  // (the constants at the peak's p_c where the law is tied to it).
  const auto unload = [&](double top, double f, int rows) {
    const double e_pl = m.plastic_volumetric_strain(), p_top = c->hardening.p_c(e_pl);
    const CamClayParams::PorousConstants pc = c->porous_constants(e_pl);
    const double kh = pc.kappa_hat, pt = pc.tensile_limit;
    const double end = e_pl + kh * std::log((f * p_top + pt) / pt);
    for (int i = 1; i <= rows; ++i) record(top - (top - end) * i / rows);
    return end;
  };
  std::size_t next = 0;
  for (int i = 0; i <= 500; ++i) {
    const double ec = peak * i / 500;
    record(ec);
    if (next < cycles.size() && ec >= cycles[next]) {
      const double end = unload(ec, 0.1, 60);
      for (int k = 1; k <= 60; ++k) record(end + (ec - end) * k / 60);
      ++next;
    }
  }
  unload(peak, 0.01, 200);
  return r;
}

/// Cauchy stress of a material point at F (trial and commit).
inline Mat3 cauchy_step(HenckyCamClay& m, const Mat3& F, bool commit) {
  const MaterialResponse r = m.trial(F, 1);
  if (commit) m.commit();
  return r.P * F.transpose() / F.determinant();
}

/// The root of an increasing f near x (|f| <= tol): a bracket grown from x by steps of
/// 1e-4 x doubling, then bisection.
template <class F>
double root(double x, double tol, F f) {
  const double fx = f(x);
  if (std::abs(fx) <= tol) return x;
  double lo = x, hi = x, step = 1e-4 * x;
  for (int it = 0; it < 60; ++it, step *= 2) {
    const double y = fx < 0 ? x + step : x - step;
    if ((f(y) < 0) == (fx < 0)) {
      (fx < 0 ? lo : hi) = y;
      continue;
    }
    (fx < 0 ? hi : lo) = y;
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi), fm = f(mid);
      if (std::abs(fm) <= tol || hi - lo < 1e-15 * x) return mid;
      (fm < 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  FE2DEM_FAIL("Cam Clay test driver: no root near " << x);
}

/// Drained triaxial compression at a constant lateral Cauchy stress p0 after isotropic
/// consolidation to p0: axial log strain `axial` in `steps` records, the lateral stretch
/// found by the secant method at every step. The record of the DEM's triaxial stage.
inline StageRecord camclay_triaxial(const std::shared_ptr<CamClayParams>& c, double p0, double axial, int steps) {
  HenckyCamClay m(c);
  // Isotropic consolidation in 200 increments of the Cauchy pressure.
  double lam = 1;
  for (int k = 1; k <= 200; ++k) {
    const double target = p0 * k / 200;
    lam = root(lam, 1e-11 * p0, [&](double l) { return target - pressure(cauchy_step(m, l * Mat3::Identity(), false)); });
    cauchy_step(m, lam * Mat3::Identity(), true);
  }
  StageRecord r({"stage_axial_strain", "stage_volumetric_strain", "wall_stress_z_min_Pa", "wall_stress_z_max_Pa",
                 "wall_stress_x_min_Pa", "wall_stress_x_max_Pa", "wall_stress_y_min_Pa", "wall_stress_y_max_Pa",
                 "stress_xx_Pa", "stress_yy_Pa", "stress_zz_Pa"});
  const double lat0 = lam, ax0 = lam;
  double lat = lam, ax = lam;
  const auto add = [&](const Mat3& s) {
    const double J = lat * lat * ax, J0 = lat0 * lat0 * ax0;
    r.add({1 - ax / ax0, 1 - J / J0, -s(2, 2), -s(2, 2), -s(0, 0), -s(0, 0), -s(1, 1), -s(1, 1), s(0, 0), s(1, 1),
           s(2, 2)});
  };
  add(cauchy_step(m, Vec3(lat, lat, ax).asDiagonal(), false));
  for (int k = 1; k <= steps; ++k) {
    ax = ax0 * std::exp(-axial * k / steps);
    lat = root(lat, 1e-11 * p0, [&](double l) { return cauchy_step(m, Vec3(l, l, ax).asDiagonal(), false)(0, 0) + p0; });
    add(cauchy_step(m, Vec3(lat, lat, ax).asDiagonal(), true));
  }
  return r;
}

/// Stress probes of a porous Cam Clay point through `fe2dem probe` (its `material:` deck
/// written from c): consolidated to pc, unloaded to p0, then towards each target (p, q) in
/// `steps` steps; the probe segments' curves. Decks and outputs under `dir`.
inline std::vector<ProbeCurve> camclay_yield_probes(const CamClayParams& c, double pc, double p0,
                                                    const std::vector<std::pair<double, double>>& targets,
                                                    int steps, const std::filesystem::path& dir) {
  FE2DEM_CHECK(c.porous && c.porous->shear_modulus > 0, "camclay_yield_probes: porous elasticity with a G");
  std::ostringstream m;
  m.precision(17);
  m << "material:\n  model: cam_clay\n  elasticity: {model: porous, kappa: " << c.porous->kappa
    << ", e0: " << c.porous->e0 << ", tensile_limit: " << c.porous->tensile_limit
    << ", shear_modulus: " << c.porous->shear_modulus << "}\n  M: " << c.M << "\n  beta: " << c.beta
    << "\n  K: " << c.flow_stress_ratio << "\n  flow_M: " << c.flow_M
    << "\n  hardening:\n    measures: log_kirchhoff\n    points:\n";
  for (std::size_t k = 0; k < c.hardening.strains().size(); ++k)
    m << "      - [" << c.hardening.strains()[k] << ", " << c.hardening.stresses()[k] << "]\n";
  m << "consolidate: {pressure: " << pc << ", steps: 8}\npath:\n  - {kind: isotropic, pressure: " << p0
    << ", steps: 4}\n";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<ProbeCurve> curves;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::filesystem::path deck = dir / ("probe" + std::to_string(i) + ".yaml"), out = dir / ("out" + std::to_string(i));
    std::ofstream(deck) << m.str() << "  - {kind: stress, p: " << targets[i].first << ", q: " << targets[i].second
                        << ", steps: " << steps << "}\n";
    run_probe(load_probe_deck(deck.string()), out, nullptr);
    curves.push_back(probe_curve(CsvTable::read((out / "probe.csv").string()), 2));
  }
  return curves;
}

}  // namespace fe2dem::test
