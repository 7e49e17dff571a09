// SPDX-License-Identifier: MIT
#pragma once
// The `fe2dem dem` job: runs a deck's stages, records time series, snapshots and
// checkpoints, prints progress and returns the summary.
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "micro/io/deck.h"

namespace fe2dem {

struct RunOptions {
  std::filesystem::path out;              ///< output folder
  std::optional<std::string> restart;     ///< checkpoint to continue from
  std::ostream* log = nullptr;            ///< progress output (null: silent)
};

/// Runs the deck; on success every output is in opt.out and the summary is returned.
nlohmann::json run_dem(Deck& deck, const RunOptions& opt);

}  // namespace fe2dem
