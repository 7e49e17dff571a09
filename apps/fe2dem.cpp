// SPDX-License-Identifier: MIT
// fe2dem: coupled FEM-DEM multiscale solver for asphalt compaction. One binary, one
// subcommand per job (docs/design.md).
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "micro/base/error.h"
#include "micro/io/deck.h"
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
    "  version\n";

int run_dem_command(const std::vector<std::string>& args) {
  std::string input, out, restart;
  std::vector<std::string> overrides;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&](const char* flag) -> std::string {
      if (i + 1 >= args.size()) FE2DEM_FAIL("option " << flag << " needs a value\n" << kUsage);
      return args[++i];
    };
    if (a == "--out") {
      out = value("--out");
    } else if (a == "--restart") {
      restart = value("--restart");
    } else if (a == "--set") {
      overrides.push_back(value("--set"));
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      FE2DEM_FAIL("unknown option '" << a << "'\n" << kUsage);
    } else if (input.empty()) {
      input = a;
    } else {
      FE2DEM_FAIL("unexpected argument '" << a << "'\n" << kUsage);
    }
  }
  if (input.empty() || out.empty()) FE2DEM_FAIL("dem needs INPUT.yaml and --out DIR\n" << kUsage);
  // The whole deck is validated before anything is written.
  fe2dem::Deck deck = fe2dem::load_deck(input, overrides);
  fe2dem::RunOptions opt;
  opt.out = out;
  if (!restart.empty()) opt.restart = restart;
  opt.log = quiet ? nullptr : &std::cout;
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

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
      std::cout << kUsage;
      return args.empty() ? 2 : 0;
    }
    const std::string cmd = args[0];
    args.erase(args.begin());
    if (cmd == "dem") return run_dem_command(args);
    if (cmd == "version") {
      std::cout << "fe2dem " << FE2DEM_VERSION << "\n";
      return 0;
    }
    std::cerr << "fe2dem: unknown command '" << cmd << "'\n" << kUsage;
    return 2;
  } catch (const fe2dem::Error& e) {
    std::cerr << "fe2dem: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "fe2dem: internal error: " << e.what() << "\n";
    return 1;
  }
}
