// SPDX-License-Identifier: MIT
// fe2dem: coupled FEM-DEM multiscale solver for asphalt compaction. One binary, one
// subcommand per job (docs/design.md).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "base/error.h"
#include "coupling/dem_rve_material.h"
#include "micro/io/deck.h"
#include "base/output.h"
#include "lab/protocols.h"
#include "lab/units_check.h"
#include "micro/run.h"

namespace {

const char* kUsage =
    "usage: fe2dem <command> [options]\n"
    "\n"
    "commands:\n"
    "  dem INPUT.yaml --out DIR [--restart CHECKPOINT.h5] [--set KEY.PATH=VALUE]... [--quiet]\n"
    "      DEM run (preparation, compaction, periodic-cell paths). Writes DIR/summary.json,\n"
    "      DIR/timeseries.csv, DIR/particles.h5 + particles.xmf (ParaView), DIR/final.h5.\n"
    "      --set overrides one deck value, e.g. --set sample.generate.count=125\n"
    "      or --set 'stages[2].duration=0.5' (VALUE is YAML).\n"
    "  macro INPUT.yaml --out DIR [--restart CHECKPOINT.h5] [--set KEY.PATH=VALUE]...\n"
    "        [--petsc OPTIONS] [--threads N] [--quiet]\n"
    "      Finite-strain FE solid (Cam Clay, elastic, or FE2 with a DEM RVE at every Gauss\n"
    "      point: material model dem_rve; PETSc SNES, runs under mpirun; --threads: per\n"
    "      rank over its Gauss points, default the node's cores over its ranks).\n"
    "      Writes DIR/curve.csv, DIR/newton.csv, DIR/fields.h5 + fields.xmf (ParaView),\n"
    "      DIR/final.h5 (checkpoint), DIR/summary.json. --petsc passes PETSc options, e.g.\n"
    "      --petsc '-snes_monitor'.\n"
    "  probe INPUT.yaml --out DIR [--set KEY.PATH=VALUE]... [--quiet]\n"
    "      One DEM RVE (`rve:`) or material (`material:`) along a path, optionally after an\n"
    "      isotropic consolidation, in segments (isotropic, oedometric, triaxial at constant\n"
    "      lateral stress, simple shear, F table): DIR/probe.csv (stress, p, q, tangent; an\n"
    "      RVE's fabric, coordination, contact regimes), DIR/tangents.h5,\n"
    "      DIR/tangent_check.csv, DIR/summary.json.\n"
    "  sweep SWEEP.yaml --out DIR [--jobs N] [--set KEY.PATH=VALUE]... [--quiet]\n"
    "      Parameter sweep: every grid point of the sweep file is a `dem` run (`macro`\n"
    "      with `command: macro` in the sweep file; N at a time,\n"
    "      default all cores) in DIR/cases/NAME; the collected summary values go to\n"
    "      DIR/sweep.csv. --set applies to every case.\n"
    "  calibrate CALIBRATION.yaml --out DIR [--jobs N] [--set KEY.PATH=VALUE]... [--quiet]\n"
    "      Cam Clay from one DEM material (thesis chapter 6): a hydrostatic test and\n"
    "      triaxial tests at several confinements, each over several seeds (`dem` runs, N\n"
    "      at a time, in DIR/cases/NAME) -> porous elasticity, hardening table, critical\n"
    "      state line with their scatter over the seeds. Writes DIR/camclay.yaml (a macro\n"
    "      deck's `material: {include: DIR/camclay.yaml}`), DIR/hardening.csv,\n"
    "      DIR/critical_state.csv, DIR/summary.json. --set changes the calibration file's\n"
    "      values, e.g. --set 'set=[\"sample.generate.count=216\"]' for every run.\n"
    "  compare STUDY.yaml --out DIR [--jobs N] [--set KEY.PATH=VALUE]... [--quiet]\n"
    "      One load path in several models (`dem`, `macro` and `probe` runs: the DEM, Cam\n"
    "      Clay variants, FE2), each curve against the reference model's: stress at given\n"
    "      strains, RMS over the loading branch, residual strain, stress/pressure. Writes\n"
    "      DIR/comparison.csv, DIR/curves.csv, DIR/summary.json, DIR/cases/NAME.\n"
    "  units-check TABLE.csv [--out REPORT.json]\n"
    "      Recomputes every dimensional value of a parameter table (columns property,\n"
    "      symbol,dimensionless,dimensional,si_unit, e.g. the thesis's Table 6) from its\n"
    "      non-dimensional value and the table's own units; reports and explains mismatches.\n"
    "  mix RECIPE.yaml... [--table4 TABLE.csv] [--out DIR]\n"
    "      Mix design (thesis section 2.5): solid density, stone count and radius, mastic\n"
    "      shell and plasticity range phi, stamp pressure p_ref, strain rate; with --table4\n"
    "      checks a printed table of rho_solid and phi and explains mismatches.\n"
    "  diagnose DATASET.yaml --out DIR [--set KEY.PATH=VALUE]... [--quiet]\n"
    "      Measured compaction curves against the DEM model started at each test's nu0 and\n"
    "      driven by its press history: consistency of the data, baseline calibration (k1,\n"
    "      mu, stress scale; k2*/k1 where the data unload), residual structure, candidate\n"
    "      mechanisms (wall friction, rate-dependent mastic, temperature shift, crushing)\n"
    "      compared by BIC and held-out error, with the model's own noise over further\n"
    "      packings; the cause, its parameters and the gain, or no significant discrepancy.\n"
    "      Writes DIR/report.md (+ figures), DIR/summary.json, DIR/curves.csv.\n"
    "      A dataset with `paths` (mold, triaxial, isotropic curves) and a Cam Clay material\n"
    "      file diagnoses the continuum model instead: Cam Clay refitted, its misfit against\n"
    "      the replicates' scatter, extensions (wet-side shape, non-associated flow,\n"
    "      overconsolidation, linear elasticity), each path predicted from the others.\n"
    "  synthesize GENERATOR.yaml --out DIR [--set KEY.PATH=VALUE]... [--quiet]\n"
    "      \"Measured\" data from the model with a hidden mechanism and noise:\n"
    "      DIR/dataset.yaml + one CSV per test (the truth in DIR/truth.json).\n"
    "  mold-check TABLE.csv [--out REPORT.json]\n"
    "      Mass conservation nu0 l0 = nu_f l_f of compactions in a rigid mold (the form of\n"
    "      the thesis's Table 1), row by row within the printed digits.\n"
    "  version\n";

int run_dem_command(const std::vector<std::string>& args) {
  const fe2dem::cli::JobArgs j = fe2dem::cli::parse_job_args(args, "dem", kUsage, {"--restart"});
  const std::string& input = j.input;
  const std::string& out = j.out;
  const bool quiet = j.quiet;
  // The whole deck is validated before anything is written.
  fe2dem::Deck deck = fe2dem::load_deck(input, j.overrides);
  fe2dem::RunOptions opt;
  opt.out = out;
  if (j.options.count("--restart")) opt.restart = j.options.at("--restart").back();
  opt.log = quiet ? nullptr : &std::cout;
  opt.analyses = fe2dem::thesis_analyses();
  if (!quiet)
    std::cout << "[dem] " << input << ": " << deck.system.particles.size() << " particles, "
              << deck.stages.size() << " stage(s), dt = " << deck.system.dt << " s -> " << out
              << std::endl;
  const nlohmann::json summary = fe2dem::run_dem(deck, opt);
  if (!quiet)
    std::cout << "[dem] done: " << summary["steps"] << " steps in " << summary["elapsed_s"]
              << " s (" << summary["particle_steps_per_s"] << " particle-steps/s); final volume fraction "
              << summary["volume_fraction_final"] << "; outputs in " << out << std::endl;
  return 0;
}

int run_units_check_command(const std::vector<std::string>& args) {
  const auto [table, out] = fe2dem::cli::parse_table_args(args, "units-check", kUsage);
  const fe2dem::UnitsCheck c = fe2dem::check_units_table(table);
  std::printf("%s: t_u = %.8g s, x_u = %.8g m, m_u = %.8g kg\n", table.c_str(), c.time_unit,
              c.length_unit, c.mass_unit);
  std::printf("%-28s %-16s %-14s %-14s %14s %11s  %s\n", "property", "symbol", "dimensionless",
              "printed", "recomputed", "rel. diff", "");
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : c.rows) {
    std::printf("%-28s %-16s %-14s %-14s %14.6g %11.2e  %s\n", r.property.c_str(), r.symbol.c_str(),
                r.dimensionless_text.c_str(), r.dimensional_text.c_str(), r.converted.front(),
                r.worst_relative_error, r.consistent ? "ok" : "INCONSISTENT");
    rows.push_back({{"property", r.property}, {"symbol", r.symbol}, {"si_unit", r.si_unit},
                    {"printed", r.printed}, {"recomputed", r.converted},
                    {"relative_error", r.worst_relative_error}, {"consistent", r.consistent},
                    {"explanation", r.explanation}});
  }
  std::printf("%d of %zu rows inconsistent\n", c.n_inconsistent, c.rows.size());
  for (const auto& r : c.rows)
    if (!r.consistent) std::printf("  %s (%s): %s\n", r.property.c_str(), r.symbol.c_str(), r.explanation.c_str());
  if (!out.empty())
    fe2dem::write_json(out, {{"table", table}, {"time_unit_s", c.time_unit},
                             {"n_inconsistent", c.n_inconsistent}, {"rows", rows}});
  return 0;
}

}  // namespace

// The usage's paragraph of one command (its line and the indented lines under it), or "".
std::string command_usage(const std::string& cmd) {
  const std::string text = kUsage, head = "\n  " + cmd + " ";
  std::size_t at = text.find(head);
  if (at == std::string::npos) at = text.find("\n  " + cmd + "\n");
  if (at == std::string::npos) return "";
  std::size_t end = at + 1;
  do end = text.find('\n', end) + 1;
  while (end < text.size() && text.compare(end, 6, "      ") == 0);
  return "usage: fe2dem " + text.substr(at + 3, end - at - 3);
}

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    // Materials of libraries above macro/ (FE2) join the registry before any deck is read.
    fe2dem::register_dem_rve_material();
    if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
      std::cout << kUsage;
      return args.empty() ? 2 : 0;
    }
    const std::string cmd = args[0];
    args.erase(args.begin());
    if (!args.empty() && (args[0] == "-h" || args[0] == "--help")) {
      const std::string u = command_usage(cmd);
      if (!u.empty()) {
        std::cout << u;
        return 0;
      }
    }
    if (cmd == "dem") return run_dem_command(args);
    if (cmd == "units-check") return run_units_check_command(args);
    if (cmd == "mix") return fe2dem::cli::mix(args);
    if (cmd == "sweep") return fe2dem::cli::sweep(args);
    if (cmd == "calibrate") return fe2dem::cli::calibrate(args);
    if (cmd == "compare") return fe2dem::cli::compare(args);
    if (cmd == "macro") return fe2dem::cli::macro(args, kUsage);
    if (cmd == "probe") return fe2dem::cli::probe(args, kUsage);
    if (cmd == "mold-check") return fe2dem::cli::mold_check(args);
    if (cmd == "diagnose") return fe2dem::cli::diagnose(args, kUsage);
    if (cmd == "synthesize") return fe2dem::cli::synthesize(args, kUsage);
    if (cmd == "version") {
      std::cout << "fe2dem " << FE2DEM_VERSION << "\n";
      return 0;
    }
    std::cerr << "fe2dem: unknown command '" << cmd << "'\n" << kUsage;
    return 2;
  } catch (const fe2dem::Error& e) {
    // The source location of a failed check is for developers (FE2DEM_VERBOSE=1).
    std::string what = e.what();
    const auto at = what.rfind(" [check failed: ");
    const char* verbose = std::getenv("FE2DEM_VERBOSE");
    if (at != std::string::npos && what.back() == ']' && !(verbose && std::string(verbose) == "1")) what.erase(at);
    std::cerr << "fe2dem: error: " << what << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "fe2dem: internal error: " << e.what() << "\n";
    return 1;
  }
}
