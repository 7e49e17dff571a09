// SPDX-License-Identifier: MIT
// The error-cost study of the quasi-static hold (docs/fe2.md, "The hold"; bench/fe2/run).
//
// For one prepared sample: three trials from three committed states - loading (an
// oedometric 1e-3 from the sample), unloading (2e-4 back from the loaded state) and an
// elastic reload (1e-4 forward from the unloaded state) - each run with a reference hold
// (the deck's dynamics for `reference_steps` steps, and FIRE to an unbalanced force of
// 1e-7 within the same cap: their difference bounds the reference's own error) and then
// with every rule of the grid: criterion x tolerance x relaxation, and inertial numbers
// of the deformation part. Writes one CSV row per trial: the stress error
// |sigma - sigma_ref| / |sigma_ref|, the DEM steps and the seconds.
//
// Usage: fe2dem_hold_study SAMPLE.h5 DECK.yaml OUT.csv [--reference-steps N] [--cases a,b]
//          [KEY=VALUE ...]
//        (cases: loading, unloading, elastic; KEY=VALUE: overrides of the deck, as the RVE
//        map's `set`)
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "coupling/dem_rve.h"
#include "coupling/rve_spec.h"

using namespace fe2dem;

namespace {

/// The study's baseline, fixed here rather than taken from the RVE's defaults (which it
/// chose): the deck's dynamics (no relaxation), I = 1e-3, the stress window at 1e-4 every
/// 200 steps, FIRE (where a rule asks for it) up to 2 dt unless the rule says.
DemRveSettings base_settings() {
  DemRveSettings st;
  st.tangent = DemRveSettings::Tangent::Affine;  // the tangent is not what is measured
  st.inertial_number = 1e-3;
  st.hold = QuasiStaticRule{};
  st.hold.stress_floor = st.pressure_floor;
  st.hold.fire.dt_max_factor = 2;
  return st;
}

std::vector<DemRveSettings> grid() {
  std::vector<DemRveSettings> rules;
  using C = QuasiStaticRule::Criterion;
  using R = QuasiStaticRule::Relaxation;
  const struct {
    C c;
    std::vector<double> tol;
  } criteria[] = {{C::StressWindow, {1e-3, 3e-4, 1e-4}},
                  {C::UnbalancedForce, {1e-2, 1e-3, 3e-4, 1e-4, 3e-5}},
                  {C::EnergyRatio, {1e-5, 1e-6, 1e-7, 1e-8}}};
  for (const auto& c : criteria)
    for (double tol : c.tol)
      for (double fire_dt : {0.0, 2.0, 4.0}) {  // 0: no relaxation
        DemRveSettings rule = base_settings();
        rule.hold.criterion = c.c;
        rule.hold.tolerance = tol;
        rule.hold.relaxation = fire_dt > 0 ? R::Fire : R::None;
        if (fire_dt > 0) rule.hold.fire.dt_max_factor = fire_dt;
        rule.hold.window = c.c == C::StressWindow ? 200 : 50;
        rule.hold.max_steps = 20000;
        rules.push_back(rule);
      }
  // Relaxation curves: holds of a fixed length (a tolerance never met), plain and FIRE
  // with time steps up to 1, 2, 4 and 8 times the deck's.
  for (std::int64_t cap : {5000, 20000, 50000}) {
    DemRveSettings rule = base_settings();
    rule.hold.tolerance = 1e-12;
    rule.hold.max_steps = cap;
    rules.push_back(rule);
    for (double dtmax : {1.0, 2.0, 4.0, 8.0}) {
      rule.hold.relaxation = R::Fire;
      rule.hold.fire.dt_max_factor = dtmax;
      rules.push_back(rule);
    }
  }
  // The deformation part: faster deformation, FIRE with the stress window at 3e-4, 5e-4 and 1e-3.
  for (double I : {3e-3, 1e-2, 3e-2})
    for (double dtmax : {2.0, 4.0})
      for (double tol : {3e-4, 5e-4, 1e-3}) {
        DemRveSettings rule = base_settings();
        rule.inertial_number = I;
        rule.hold.tolerance = tol;
        rule.hold.relaxation = R::Fire;
        rule.hold.fire.dt_max_factor = dtmax;
        rule.hold.max_steps = 20000;
        rules.push_back(rule);
      }
  return rules;
}

/// The RVE at `packed` (a packed DemRve state of the sample) with `settings`.
DemRve rve_at(const System& sample, const std::vector<double>& packed, const DemRveSettings& settings) {
  DemRve rve(sample, std::make_shared<const DemRveSettings>(settings));
  rve.unpack(packed.data(), packed.data() + packed.size());
  return rve;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: fe2dem_hold_study SAMPLE.h5 DECK.yaml OUT.csv [--reference-steps N] [--cases a,b] "
                 "[KEY=VALUE ...]\n";
    return 2;
  }
  try {
    RveSpec spec;
    spec.sample = argv[1];
    spec.deck = argv[2];
    const std::string out = argv[3];
    long ref_steps = 200000;
    std::string wanted = "loading,unloading,elastic";
    for (int a = 4; a < argc; ++a) {
      const std::string arg = argv[a];
      if (arg == "--reference-steps" && a + 1 < argc)
        ref_steps = std::stol(argv[++a]);
      else if (arg == "--cases" && a + 1 < argc)
        wanted = argv[++a];
      else
        spec.deck_overrides.push_back(arg);
    }
    const System sample = prepare_rve_sample(spec, &std::cout);

    // Reference rules.
    DemRveSettings plain = base_settings();
    plain.hold.criterion = QuasiStaticRule::Criterion::StressWindow;
    plain.hold.tolerance = 1e-12;  // never met: the whole cap
    plain.hold.max_steps = ref_steps;
    plain.hold.window = 1000;
    DemRveSettings fire = plain;
    fire.hold.criterion = QuasiStaticRule::Criterion::UnbalancedForce;
    fire.hold.tolerance = 1e-7;
    fire.hold.relaxation = QuasiStaticRule::Relaxation::Fire;
    fire.hold.window = 50;

    // The committed states along the path, each reached with the plain reference hold.
    const Mat3 F_load = Mat3(Eigen::Vector3d(1, 1, 1 - 1e-3).asDiagonal());
    const Mat3 F_unload = Mat3(Eigen::Vector3d(1, 1, 1 - 8e-4).asDiagonal());
    const Mat3 F_reload = Mat3(Eigen::Vector3d(1, 1, 1 - 9e-4).asDiagonal());
    struct Case {
      std::string name;
      std::vector<double> from;
      Mat3 F;
    };
    std::vector<Case> cases;
    {
      DemRve rve(sample, std::make_shared<const DemRveSettings>(plain));
      std::vector<double> s0;
      rve.pack(s0);
      cases.push_back({"loading", s0, F_load});
      rve.trial(F_load, 1);
      rve.commit();
      std::vector<double> s1;
      rve.pack(s1);
      cases.push_back({"unloading", s1, F_unload});
      rve.trial(F_unload, 1);
      rve.commit();
      std::vector<double> s2;
      rve.pack(s2);
      cases.push_back({"elastic", s2, F_reload});
    }

    std::ofstream csv(out);
    csv << "case,criterion,relaxation,tolerance,max_steps,inertial_number,dt_max,substeps,hold_steps,converged,measure,"
           "stress_error,p_Pa,seconds\n";
    const auto row = [&](const std::string& c, const DemRveSettings& st, const RveTrialRecord& rec, double err,
                         double p, double sec) {
      csv << c << ',' << criterion_name(st.hold.criterion) << ',' << relaxation_name(st.hold.relaxation) << ','
          << st.hold.tolerance << ',' << st.hold.max_steps << ',' << st.inertial_number << ',' << st.hold.fire.dt_max_factor << ','
          << rec.substeps << ',' << rec.hold_steps << ',' << rec.hold_converged << ',' << rec.hold_change << ','
          << err << ',' << p << ',' << sec << '\n';
      csv.flush();
    };
    for (const Case& c : cases) {
      if (("," + wanted + ",").find("," + c.name + ",") == std::string::npos) continue;
      const auto timed_trial = [&](const DemRveSettings& st, Mat3& sigma, RveTrialRecord& rec) {
        DemRve rve = rve_at(sample, c.from, st);
        const auto t0 = std::chrono::steady_clock::now();
        rve.trial(c.F, 1);
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        sigma = rve.trial_system().stress();
        rec = rve.last_record();
        return sec;
      };
      Mat3 ref, ref_fire;
      RveTrialRecord rec;
      double sec = timed_trial(plain, ref, rec);
      const double p_ref = -ref.trace() / 3;
      row(c.name + ":reference", plain, rec, 0, p_ref, sec);
      sec = timed_trial(fire, ref_fire, rec);
      row(c.name + ":reference_fire", fire, rec, (ref_fire - ref).norm() / ref.norm(), -ref_fire.trace() / 3, sec);
      std::cout << "[hold] " << c.name << ": p_ref = " << p_ref << " Pa, references differ by "
                << (ref_fire - ref).norm() / ref.norm() << std::endl;
      for (const DemRveSettings& st : grid()) {
        Mat3 sigma;
        sec = timed_trial(st, sigma, rec);
        row(c.name, st, rec, (sigma - ref).norm() / ref.norm(), -sigma.trace() / 3, sec);
      }
    }
    std::cout << "[hold] wrote " << out << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
