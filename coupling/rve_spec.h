// SPDX-License-Identifier: MIT
#pragma once
// Where a DEM RVE comes from and how it is driven: the DEM deck of its prepared sample
// (contact laws, density, time step), the sample itself (a checkpoint; prepared by running
// the deck when absent) and the trial settings - the `rve` map of `fe2dem probe` and the
// `material: {model: dem_rve}` map of `fe2dem macro` (docs/fe2.md).
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/dem_rve.h"
#include "micro/io/input.h"

namespace fe2dem {

struct RveSpec {
  std::string deck;                       ///< DEM deck of the sample (path as resolved)
  std::vector<std::string> deck_overrides;  ///< "KEY=VALUE" applied to it
  std::optional<std::string> sample;      ///< prepared checkpoint (path as resolved)
  std::shared_ptr<DemRveSettings> settings = std::make_shared<DemRveSettings>();
};

/// Reads an `rve` map; paths are relative to `deck_dir`.
RveSpec read_rve_spec(InputMap& m, const std::filesystem::path& deck_dir);

/// The prepared sample as an initialised system: read from spec.sample, or made by
/// running spec.deck into `work_dir` (its final.h5 is the sample). Progress to `log`.
System prepare_rve_sample(const RveSpec& spec, const std::filesystem::path& work_dir,
                          std::ostream* log);

}  // namespace fe2dem
