// SPDX-License-Identifier: MIT
// `fe2dem calibrate CALIBRATION.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]`:
// the thesis's chapter-6 workflow as one command. The DEM virtual tests of one material
// (one or several hydrostatic tests, triaxial tests at several confinements and,
// optionally, stress probes of its RVE for the yield surface, each over several seeds) run
// as child processes (apps/cases.h); their analyses make a Cam Clay material
// (lab/calibration.h) that a macro deck includes: DIR/camclay.yaml (and one more per
// further hydrostatic test).
#include <cstdio>
#include <fstream>
#include <sstream>

#include "apps/cases.h"
#include "apps/commands.h"
#include "base/clock.h"
#include "base/csv_table.h"
#include "base/error.h"
#include "base/format.h"
#include "base/output.h"
#include "lab/calibration.h"

namespace fe2dem::cli {

namespace {

const char* kCalibrateUsage = "usage: fe2dem calibrate CALIBRATION.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]";

/// The analysis `name` of the stage that ran it, from a run's summary.json.
nlohmann::json stage_analysis(const std::filesystem::path& summary, const std::string& name, const std::string& run) {
  std::ifstream f(summary);
  FE2DEM_CHECK(f, "calibrate: run " << run << " wrote no " << summary.string());
  const nlohmann::json s = nlohmann::json::parse(f, nullptr, false);
  FE2DEM_CHECK(!s.is_discarded(), "calibrate: " << summary.string() << " is not JSON");
  for (const auto& st : s.value("stages", nlohmann::json::array()))
    if (st.contains(name)) {
      nlohmann::json a = st[name];
      a["n_particles"] = s.value("n_particles", 0);
      return a;
    }
  FE2DEM_FAIL("calibrate: run " << run << " has no stage with `analysis: " << name
                                << "` (its deck must name that analysis)");
}

std::string number_text(double x, int digits = 6) { return format_number(x, digits); }

}  // namespace

int calibrate(const std::vector<std::string>& args) {
  const JobArgs j = parse_job_args(args, "calibrate", kCalibrateUsage, {"--jobs"});
  const CalibrationSpec spec = read_calibration(j.input, j.overrides);
  const auto jo = j.options.find("--jobs");
  const int jobs = job_count(jo == j.options.end() ? nullptr : &jo->second, spec.jobs, "calibrate");
  // The first probe of each seed first (the others may read its sample), the short probes last.
  std::vector<SweepCase> all;
  if (!spec.yield_probes.empty()) all = spec.yield_probes.front();
  all.insert(all.end(), spec.hydrostatic.begin(), spec.hydrostatic.end());
  for (const auto& [name, cases] : spec.further_hydrostatic) all.insert(all.end(), cases.begin(), cases.end());
  for (const auto& row : spec.triaxial) all.insert(all.end(), row.begin(), row.end());
  for (std::size_t i = 1; i < spec.yield_probes.size(); ++i)
    all.insert(all.end(), spec.yield_probes[i].begin(), spec.yield_probes[i].end());
  validate_cases(all, "dem", "calibrate " + j.input);
  OutputDir dir(j.out);
  if (!j.quiet)
    std::printf("[calibrate] %s: %zu seeds x (%zu hydrostatic + %zu triaxial + %zu yield probes) = %zu DEM runs, %d at "
                "a time -> %s\n",
                j.input.c_str(), spec.seeds.size(), 1 + spec.further_hydrostatic.size(), spec.confinements.size(),
                spec.yield_targets.size(), all.size(), jobs, j.out.c_str());
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<CaseRun> runs = run_cases(all, "dem", dir, jobs, j.quiet ? "" : "calibrate");
  require_success(all, runs, dir, "calibrate " + j.input);

  CalibrationRuns cr;
  const auto analysis = [&](const SweepCase& c, const char* name) {
    return stage_analysis(dir.path("cases/" + c.name + "/summary.json"), name, c.name);
  };
  for (const SweepCase& c : spec.hydrostatic) cr.hydrostatic.push_back(analysis(c, "hydrostatic"));
  for (const auto& [name, cases] : spec.further_hydrostatic) {
    cr.further_hydrostatic.emplace_back(name, std::vector<nlohmann::json>{});
    for (const SweepCase& c : cases) cr.further_hydrostatic.back().second.push_back(analysis(c, "hydrostatic"));
  }
  for (const auto& row : spec.triaxial) {
    cr.triaxial.emplace_back();
    double s3 = 0;
    for (const SweepCase& c : row) {
      cr.triaxial.back().push_back(analysis(c, "triaxial"));
      s3 += cr.triaxial.back().back().value("sigma_3_critical_state_Pa", 0.0);
    }
    cr.pressures.push_back(s3 / double(row.size()));  // the confinement the servo held (Pa)
  }
  cr.yield_targets = spec.yield_targets;
  cr.yield_preconsolidation = spec.yield_preconsolidation;
  for (const auto& row : spec.yield_probes) {
    cr.yield_probes.emplace_back();
    for (const SweepCase& c : row)
      cr.yield_probes.back().push_back(
          probe_curve(CsvTable::read(dir.path("cases/" + c.name + "/probe.csv").string()), spec.yield_segment));
  }
  nlohmann::json cal = calibrate_cam_clay(cr, spec.options);

  // Provenance: the runs, their seeds, sizes and overrides.
  nlohmann::json prov = nlohmann::json::array();
  for (std::size_t k = 0; k < all.size(); ++k) {
    prov.push_back({{"name", all[k].name}, {"deck", all[k].deck}, {"overrides", all[k].overrides},
                    {"parameters", all[k].parameters}, {"elapsed_s", runs[k].seconds}});
    if (!all[k].after.empty()) prov.back()["sample_of"] = all[k].after;
  }
  const int n_particles = cr.hydrostatic.front().value("n_particles", 0);

  // The material files: the material map, its provenance in comments; one per hydrostatic test.
  const auto write_material = [&](const std::string& file, const nlohmann::json& h,
                                  const std::vector<SweepCase>& hcases) {
    std::ostringstream y;
    y << "# Cam Clay calibrated by `fe2dem calibrate " << j.input << "` (fe2dem " << FE2DEM_VERSION << ")\n"
      << "# from " << all.size() << " DEM runs: the hydrostatic test " << hcases.front().deck << " and the\n"
      << "# triaxial test " << spec.triaxial.front().front().deck << " at " << spec.confinements.size()
      << " confinements";
    if (!spec.yield_probes.empty())
      y << ", and " << spec.yield_targets.size() << " stress probes " << spec.yield_probes.front().front().deck;
    y << ", seeds";
    for (const std::string& s : spec.seeds) y << " " << s;
    y << "; " << analysis(hcases.front(), "hydrostatic").value("n_particles", 0) << " particles (hydrostatic run 1).\n"
      << "# kappa = " << number_text(h["porous_elasticity"]["kappa"]["mean"]) << " +- "
      << number_text(h["porous_elasticity"]["kappa"]["sd"]) << ", p_t = "
      << number_text(h["porous_elasticity"]["tensile_limit_Pa"]["mean"]) << " +- "
      << number_text(h["porous_elasticity"]["tensile_limit_Pa"]["sd"]) << " Pa";
    if (h.contains("tied_elasticity")) {
      const nlohmann::json& t = h["tied_elasticity"];
      y << " (Abaqus's law; the material's, tied to the yield pressure: kappa = " << number_text(t["kappa"]["mean"])
        << " +- " << number_text(t["kappa"]["sd"]) << " at p_c = " << number_text(t["reference_pressure_Pa"])
        << " Pa, p_t/p_c = " << number_text(t["tensile_limit_ratio"]["mean"]) << " +- "
        << number_text(t["tensile_limit_ratio"]["sd"]) << ", m = " << number_text(t["modulus_exponent"]["mean"])
        << " +- " << number_text(t["modulus_exponent"]["sd"]) << ")";
    }
    y << ", M = "
      << number_text(cal["critical_state"]["M"]["mean"]) << " +- " << number_text(cal["critical_state"]["M"]["sd"])
      << " (mean +- sd over the seeds)";
    const nlohmann::json ys = cal.value("yield_surface", nlohmann::json::object());
    for (const char* k : {"beta", "K", "flow_M"}) {
      y << "; " << k << " = ";
      if (ys.contains(k)) {
        y << number_text(ys[k]["mean"]) << " +- " << number_text(ys[k]["sd"]) << " (stress probes";
        const int at_bound = ys.value(std::string(k) + "_seeds_at_bound", 0);
        if (at_bound > 0) y << "; at its bound in " << at_bound << " of " << ys["seeds_fitted"].get<int>() << " seeds";
        y << ")";
      } else
        y << (std::string(k) == "flow_M" ? "0, associated" : "1") << " (not identified)";
    }
    y << ".\n"
      << "# Details: summary.json beside this file. Use: material: {include: " << file << "}\n";
    const nlohmann::json& m = h["material"];
    const nlohmann::json& el = m["elasticity"];
    const auto num = [](const nlohmann::json& v) { return number_text(v.get<double>(), 10); };
    y << "material:\n  model: cam_clay\n"
      << "  elasticity: {model: porous, kappa: " << num(el["kappa"]) << ", e0: " << num(el["e0"]);
    if (el.contains("tensile_limit_ratio"))
      y << ", tensile_limit_ratio: " << num(el["tensile_limit_ratio"]) << ", modulus_exponent: "
        << num(el["modulus_exponent"]) << ", reference_pressure: " << num(el["reference_pressure"]);
    else
      y << ", tensile_limit: " << num(el["tensile_limit"]);
    y << ", shear_modulus: " << num(el["shear_modulus"]) << "}\n"
      << "  M: " << num(m["M"]) << "\n  flow_M: " << num(m["flow_M"]) << "\n  beta: " << num(m["beta"])
      << "\n  K: " << num(m["K"]) << "\n"
      << "  tensile_strength: " << num(m["tensile_strength"]) << "\n"
      << "  hardening:\n    measures: log_kirchhoff\n    points:  # eps_vol_pl, p_c (Pa): the seeds' mean\n";
    for (const auto& r : m["hardening"]["points"]) y << "      - [" << num(r[0]) << ", " << num(r[1]) << "]\n";
    write_text_atomically(dir.path(file), y.str());
  };
  const auto write_hardening = [&](const std::string& file, const nlohmann::json& h) {
    std::vector<std::string> cols = {"eps_vol_pl", "p_c_Pa_mean", "p_c_Pa_sd"};
    for (const std::string& s : spec.seeds) cols.push_back("p_c_Pa_seed" + s);
    CsvWriter out(dir.path(file), cols);
    for (std::size_t k = 0; k < h["eps_vol_pl"].size(); ++k) {
      std::vector<double> row = {h["eps_vol_pl"][k], h["p_c_Pa_mean"][k], h["p_c_Pa_sd"][k]};
      for (const auto& v : h["p_c_Pa_per_seed"][k]) row.push_back(v);
      out.row(row);
    }
  };
  write_material("camclay.yaml", cal, spec.hydrostatic);
  write_hardening("hardening.csv", cal["hardening"]);
  for (std::size_t k = 0; k < spec.further_hydrostatic.size(); ++k) {
    const auto& [name, cases] = spec.further_hydrostatic[k];
    write_material("camclay_" + name + ".yaml", cal["further_hydrostatic"][k], cases);
    write_hardening("hardening_" + name + ".csv", cal["further_hydrostatic"][k]["hardening"]);
  }
  {
    CsvWriter out(dir.path("critical_state.csv"),
                  {"confinement_Pa", "seed", "p_love_weber_Pa", "q_love_weber_Pa", "M_walls", "M_love_weber"});
    for (std::size_t i = 0; i < cr.triaxial.size(); ++i)
      for (std::size_t s = 0; s < cr.triaxial[i].size(); ++s) {
        const nlohmann::json& t = cr.triaxial[i][s];
        out.row({cr.pressures[i], double(s + 1), t["p_critical_state_love_weber_Pa"], t["q_critical_state_love_weber_Pa"],
                 t["M_critical_state"], t["M_critical_state_love_weber"]});
      }
  }
  if (cal.contains("yield_surface")) {
    CsvWriter out(dir.path("yield_points.csv"), {"probe", "seed", "target_p_Pa", "target_q_Pa", "found", "p_Pa", "q_Pa",
                                                 "compliance_ratio", "flow_p_Pa", "flow_q_Pa", "flow_angle_deg"});
    const nlohmann::json& probes = cal["yield_surface"]["probes"];
    for (std::size_t i = 0; i < probes.size(); ++i)
      for (std::size_t s = 0; s < probes[i]["seeds"].size(); ++s) {
        const nlohmann::json& y = probes[i]["seeds"][s];
        out.row({double(i + 1), double(s + 1), probes[i]["target_p_Pa"], probes[i]["target_q_Pa"],
                 y["found"].get<bool>() ? 1.0 : 0.0, y["p_Pa"], y["q_Pa"], y["compliance_ratio"], y["flow_p_Pa"],
                 y["flow_q_Pa"], y["flow_angle_deg"]});
      }
  }
  cal["fe2dem_version"] = FE2DEM_VERSION;
  cal["calibration_file"] = j.input;
  cal["runs"] = prov;
  cal["n_particles"] = n_particles;
  cal["jobs"] = jobs;
  cal["elapsed_s"] = seconds_since(t0);
  write_json(dir.path("summary.json"), cal);
  dir.commit();
  if (!j.quiet) {
    const auto pm = [&](const nlohmann::json& s) {
      return number_text(s["mean"]) + " +- " + number_text(s["sd"]);
    };
    std::printf("[calibrate] kappa = %s (e0 %s), p_t = %s Pa, M = %s (cohesion %s Pa), in %.0f s\n",
                pm(cal["porous_elasticity"]["kappa"]).c_str(), pm(cal["porous_elasticity"]["e0"]).c_str(),
                pm(cal["porous_elasticity"]["tensile_limit_Pa"]).c_str(), pm(cal["critical_state"]["M"]).c_str(),
                pm(cal["critical_state"]["cohesion_Pa"]).c_str(), cal["elapsed_s"].get<double>());
    if (cal.contains("yield_surface")) {
      const nlohmann::json& ys = cal["yield_surface"];
      std::printf("[calibrate] yield surface from %zu probes: beta = %s, K = %s, p_c = %s Pa; flow_M = %s\n",
                  spec.yield_targets.size(), ys.contains("beta") ? pm(ys["beta"]).c_str() : "not identified",
                  ys.contains("K") ? pm(ys["K"]).c_str() : "not identified",
                  ys.contains("p_c_Pa") ? pm(ys["p_c_Pa"]).c_str() : "-",
                  ys.contains("flow_M") ? pm(ys["flow_M"]).c_str() : "not identified");
    }
    std::string more;
    for (const auto& [name, cases] : spec.further_hydrostatic) more += ", camclay_" + name + ".yaml";
    std::printf("[calibrate] material %s/camclay.yaml%s; tables hardening*.csv, critical_state.csv%s; summary.json\n",
                j.out.c_str(), more.c_str(), cal.contains("yield_surface") ? ", yield_points.csv" : "");
  }
  return 0;
}

}  // namespace fe2dem::cli
