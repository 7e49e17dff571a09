// SPDX-License-Identifier: MIT
#pragma once
// Sample preparation protocols that need more than a stage's controls (thesis section 4.2).
#include <cstdint>
#include <iosfwd>
#include <nlohmann/json.hpp>

#include "micro/io/deck.h"

namespace fe2dem {

struct PressureSearch {
  double volume_fraction = 0;                       ///< nu* to grow to
  nlohmann::json trials = nlohmann::json::array();  ///< [{volume_fraction, relaxed_pressure_Pa}]
};

/// Automated swelling 2 (thesis section 4.2.2): the volume fraction nu* such that the
/// sample, grown from `start` (the state at the stage start) at the stage's rate until nu*
/// and relaxed at fixed radii for the rest of the stage (`steps` in all), carries the
/// stage's `relaxed_pressure` on its boundary. `start` is not changed; running the stage
/// with growth until nu* reproduces the accepted trial exactly. Trials are logged to `log`.
PressureSearch search_relaxed_pressure(const System& start, const StageSpec& st, std::int64_t steps,
                                       std::ostream* log);

}  // namespace fe2dem
