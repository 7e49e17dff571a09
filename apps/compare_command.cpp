// SPDX-License-Identifier: MIT
// `fe2dem compare STUDY.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]`: one load
// path in several models (dem or macro runs as child processes, apps/cases.h), their
// curves compared with a reference model's (lab/compare.h): DIR/comparison.csv,
// DIR/curves.csv, DIR/summary.json and, for load-unload cycles, DIR/comparison_branches.csv.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "apps/cases.h"
#include "apps/commands.h"
#include "base/clock.h"
#include "base/error.h"
#include "base/format.h"
#include "base/output.h"
#include "lab/compare.h"

namespace fe2dem::cli {

namespace {

const char* kCompareUsage = "usage: fe2dem compare STUDY.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]";

std::string cell(const nlohmann::json& v, double scale = 1) {
  return v.is_number() ? format_number(v.get<double>() * scale, 6) : "";
}

}  // namespace

int compare(const std::vector<std::string>& args) {
  const JobArgs j = parse_job_args(args, "compare", kCompareUsage, {"--jobs"});
  const ComparisonSpec spec = read_comparison(j.input, j.overrides);
  const auto jo = j.options.find("--jobs");
  const int jobs = job_count(jo == j.options.end() ? nullptr : &jo->second, spec.jobs, "compare");
  std::vector<SweepCase> runs;
  for (const ComparisonModel& m : spec.models) runs.push_back(m.run);
  validate_cases(runs, "macro", "compare " + j.input);
  OutputDir dir(j.out);
  if (!j.quiet)
    std::printf("[compare] %s: %s, %zu models, %d at a time -> %s\n", j.input.c_str(), spec.title.c_str(),
                runs.size(), jobs, j.out.c_str());
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<CaseRun> done = run_cases(runs, "macro", dir, jobs, j.quiet ? "" : "compare");
  require_success(runs, done, dir, "compare " + j.input);
  std::vector<std::string> names;
  std::vector<Curve> curves;
  nlohmann::json models = nlohmann::json::array();
  for (std::size_t k = 0; k < spec.models.size(); ++k) {
    const ComparisonModel& m = spec.models[k];
    names.push_back(m.name);
    curves.push_back(read_curve(dir.path("cases/" + runs[k].name + "/" + m.curve.file), m.curve));
    models.push_back({{"name", m.name}, {"command", m.run.command}, {"deck", m.run.deck},
                      {"overrides", m.run.overrides}, {"folder", "cases/" + runs[k].name},
                      {"curve", {{"file", m.curve.file}, {"strain", m.curve.strain}, {"stress", m.curve.stress},
                                 {"scale", m.curve.scale}, {"strain_scale", m.curve.strain_scale},
                                 {"pressure", m.curve.pressure}, {"rebase", m.curve.rebase},
                                 {"where", m.curve.where_column.empty()
                                               ? nlohmann::json()
                                               : nlohmann::json{{"column", m.curve.where_column},
                                                                {m.curve.where_from ? "from" : "value",
                                                                 m.curve.where_value}}}}},
                      {"elapsed_s", done[k].seconds}});
  }
  nlohmann::json table;
  if (spec.cycles_reversal <= 0) {
    table = compare_curves(names, curves, spec.reference, spec.strains);
  } else {
    // Cycles: the loading metrics on the first branch (the virgin loading), then the branches.
    const nlohmann::json cyc = compare_cycles(names, curves, spec.reference, spec.cycles_reversal);
    std::vector<Curve> first = curves;
    for (std::size_t k = 0; k < first.size(); ++k) {
      const std::size_t end = cyc[k]["turning_rows"][1].get<std::size_t>() + 1;
      first[k].strain.resize(end);
      first[k].stress.resize(end);
      if (!first[k].pressure.empty()) first[k].pressure.resize(end);
    }
    table = compare_curves(names, first, spec.reference, spec.strains);
    for (std::size_t k = 0; k < table.size(); ++k) table[k]["branches"] = cyc[k]["branches"];
    // One row per branch of every model (the loops' columns on the reloadings that close one).
    std::ofstream csv(dir.path("comparison_branches.csv"));
    csv << "model,branch,direction,stress_from_MPa,stress_to_MPa,strain_from,strain_to,strain_change,"
           "secant_modulus_MPa,loop_work_kJ_per_m3,ratchet_strain,strain_change_vs_reference,"
           "rms_shape_over_reference_change\n";
    for (const auto& r : table)
      for (const auto& b : r["branches"])
        csv << r["name"].get<std::string>() << "," << b["branch"].get<int>() << ","
            << b["direction"].get<std::string>() << "," << cell(b["stress_from_Pa"], 1e-6) << ","
            << cell(b["stress_to_Pa"], 1e-6) << "," << cell(b["strain_from"]) << "," << cell(b["strain_to"]) << ","
            << cell(b["strain_change"]) << "," << cell(b["secant_modulus_Pa"], 1e-6) << ","
            << cell(b["loop_work_J_per_m3"], 1e-3) << "," << cell(b["ratchet_strain"]) << ","
            << cell(b["strain_change_vs_reference"]) << "," << cell(b["rms_shape_over_reference_change"]) << "\n";
  }
  const bool ratios = std::any_of(curves.begin(), curves.end(), [](const Curve& c) { return !c.pressure.empty(); });
  {
    // The curves as compared (what the figure draws).
    std::ofstream csv(dir.path("curves.csv"));
    csv << "model,strain,stress_Pa,pressure_Pa\n";
    for (std::size_t k = 0; k < curves.size(); ++k)
      for (std::size_t i = 0; i < curves[k].strain.size(); ++i)
        csv << names[k] << "," << format_number(curves[k].strain[i], 10) << ","
            << format_number(curves[k].stress[i], 10) << ","
            << (curves[k].pressure.empty() ? "" : format_number(curves[k].pressure[i], 10)) << "\n";
  }
  {
    std::ofstream csv(dir.path("comparison.csv"));
    csv << "model";
    for (double e : spec.strains) csv << ",stress_at_" << e << "_MPa";
    csv << ",stress_peak_MPa,residual_strain,rms_over_reference_peak,rms_log_ratio";
    csv << (ratios ? ",stress_over_pressure_at_strain_max\n" : "\n");
    for (const auto& r : table) {
      csv << r["name"].get<std::string>();
      for (const auto& v : r["stress_at_strains_Pa"]) csv << "," << cell(v, 1e-6);
      csv << "," << cell(r["stress_peak_Pa"], 1e-6) << "," << cell(r["residual_strain"]) << ","
          << cell(r["rms_over_reference_peak"]) << "," << cell(r["rms_log_ratio"]);
      if (ratios) csv << "," << cell(r.value("stress_over_pressure_at_strain_max", nlohmann::json()));
      csv << "\n";
    }
  }
  write_json(dir.path("summary.json"),
             {{"fe2dem_version", FE2DEM_VERSION}, {"study_file", j.input}, {"title", spec.title}, {"x_label", spec.x_label},
              {"reference", spec.models[spec.reference].name}, {"strains", spec.strains},
              {"cycles_reversal", spec.cycles_reversal > 0 ? nlohmann::json(spec.cycles_reversal) : nlohmann::json()},
              {"models", models},
              {"table", table}, {"jobs", jobs}, {"elapsed_s", seconds_since(t0)}});
  dir.commit();
  if (!j.quiet) {
    std::printf("[compare] %s; reference %s\n%-34s", spec.title.c_str(), spec.models[spec.reference].name.c_str(),
                "model");
    for (double e : spec.strains) std::printf(" %9s", ("e=" + cell(e)).c_str());
    std::printf(" %9s %9s %9s %9s%s\n", "peak", "residual", "rms/peak", "rms log", ratios ? "  stress/p" : "");
    for (const auto& r : table) {
      std::printf("%-34s", r["name"].get<std::string>().c_str());
      for (const auto& v : r["stress_at_strains_Pa"]) std::printf(" %9s", cell(v, 1e-6).c_str());
      std::printf(" %9s %9s %9s %9s", cell(r["stress_peak_Pa"], 1e-6).c_str(), cell(r["residual_strain"]).c_str(),
                  cell(r["rms_over_reference_peak"]).c_str(), cell(r["rms_log_ratio"]).c_str());
      if (ratios) std::printf(" %9s", cell(r.value("stress_over_pressure_at_strain_max", nlohmann::json())).c_str());
      std::printf("\n");
    }
    if (spec.cycles_reversal > 0) {
      std::printf("[compare] branches (strain change; loop work kJ/m3, ratchet strain on the reloadings):\n");
      for (const auto& r : table) {
        std::printf("%-34s", r["name"].get<std::string>().c_str());
        for (const auto& b : r["branches"]) {
          std::printf(" %s", cell(b["strain_change"]).c_str());
          if (b["ratchet_strain"].is_number())
            std::printf(" (%s, %s)", cell(b["loop_work_J_per_m3"], 1e-3).c_str(), cell(b["ratchet_strain"]).c_str());
        }
        std::printf("\n");
      }
    }
    std::printf("[compare] stresses in MPa; table %s/comparison.csv%s, curves.csv, summary.json (%.0f s)\n",
                j.out.c_str(), spec.cycles_reversal > 0 ? ", comparison_branches.csv" : "", seconds_since(t0));
  }
  return 0;
}

}  // namespace fe2dem::cli
