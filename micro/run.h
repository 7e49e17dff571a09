// SPDX-License-Identifier: MIT
#pragma once
// The `fe2dem dem` job: runs a deck's stages, records time series, snapshots and
// checkpoints, prints progress and returns the summary.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "micro/io/deck.h"
#include "micro/stage_record.h"

namespace fe2dem {

/// The analysis a stage names (`analysis:` in the deck): reads the stage's record, writes its
/// tables to the files `file(what)` names ("compaction" -> DIR/compaction.csv) and returns
/// the named results for summary.json. The thesis's tests are lab/protocols.h.
using StageAnalysis = std::function<nlohmann::json(
    const StageSpec& stage, const StageRecord& record,
    const std::function<std::filesystem::path(const std::string& what)>& file)>;
using StageAnalyses = std::map<std::string, StageAnalysis>;

struct RunOptions {
  std::filesystem::path out;              ///< output folder
  /// false: the run stays in memory (a sample prepared for another job): nothing is
  /// written, `out` is not used, and the deck's stages may name no analysis.
  bool write_outputs = true;
  std::optional<std::string> restart;     ///< checkpoint to continue from
  std::ostream* log = nullptr;            ///< progress output (null: silent)
  /// The analyses the deck's stages may name; a deck naming one that is not here is
  /// refused before the run starts.
  StageAnalyses analyses;
};

/// Runs the deck; on success every output is in opt.out and the summary is returned. The
/// deck's system holds the final state.
nlohmann::json run_dem(Deck& deck, const RunOptions& opt);

}  // namespace fe2dem
