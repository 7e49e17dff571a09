// SPDX-License-Identifier: MIT
#pragma once
// Parameter sweeps as one input: a deck (or several) and a grid of deck values, each
// combination one case run by `fe2dem dem` with --set overrides; named summary values are
// collected into one table. The runner (apps/) executes the cases as separate processes,
// several at a time; every case is a sequential run, so the results do not depend on how
// many run at once.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fe2dem {

struct SweepCase {
  std::string name;                    ///< folder name under DIR/cases
  std::string deck;                    ///< path of the deck
  std::vector<std::string> overrides;  ///< KEY=VALUE for --set
  nlohmann::json parameters;           ///< label -> value (the grid point)
  std::string command;                 ///< the subcommand, when not the runner's (dem, macro, probe)
  std::string after;                   ///< a case that must succeed before this one starts ("": none)
  /// Overrides added when the case starts, after `after` has finished (not when the decks are
  /// checked beforehand: they may name what `after` writes); "{cases}" stands for the folder
  /// of the runs' outputs.
  std::vector<std::string> late_overrides;
};

struct SweepSpec {
  std::string file;
  std::string command = "dem";  ///< the fe2dem subcommand each case runs: dem or macro
  std::vector<SweepCase> cases;
  std::vector<std::pair<std::string, std::string>> collect;  ///< column -> summary path
  nlohmann::json plot;  ///< passed on to the plot script ({file, x, y, ...}), or null
  int jobs = 0;         ///< 0: the number of cores
};

/// Reads a sweep file (docs/lab.md). A grid key "a.b,c.d" sets several deck values to
/// the same grid value (e.g. a stage's duration and its wall period). `extra` overrides are added to every case after
/// the file's own (e.g. the sizes a test uses). Throws fe2dem::Error naming file, line, key.
SweepSpec read_sweep(const std::string& file, const std::vector<std::string>& extra = {});

/// A run's folder name from free text: characters other than letters, digits and . - _ =
/// become '_'.
std::string folder_safe(std::string s);

class InputMap;
/// The deck named by key `deck` of `m`, relative to `base` (the folder of the file that
/// names it); throws fe2dem::Error naming the file, key and value when it does not exist.
std::string deck_path(InputMap& m, const std::filesystem::path& base);

/// A value of a run summary by path: "final.volume_fraction", "stages[-1].solid.solid",
/// "stages[compaction].compaction.stress_bottom_max_Pa" (a stage by index or by name).
/// Null when the path does not exist.
nlohmann::json summary_value(const nlohmann::json& summary, const std::string& path);

}  // namespace fe2dem
