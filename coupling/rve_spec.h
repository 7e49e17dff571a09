// SPDX-License-Identifier: MIT
#pragma once
// Where a DEM RVE comes from and how it is driven: the DEM deck of its prepared sample
// (contact laws, density, time step), the sample itself (a checkpoint; prepared by running
// the deck when absent) and the trial settings - the `rve` map of `fe2dem probe` and the
// `material: {model: dem_rve}` map of `fe2dem macro` (docs/fe2.md).
#include <mpi.h>

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/dem_rve.h"
#include "base/input.h"
#include "micro/io/deck.h"

namespace fe2dem {

struct RveSpec {
  std::string deck;                       ///< DEM deck of the sample (path as resolved)
  std::vector<std::string> deck_overrides;  ///< "KEY=VALUE" applied to it (the map's `set`)
  DeckSettings deck_settings;               ///< and then these (a variant's seed)
  std::optional<std::string> sample;      ///< prepared checkpoint (path as resolved)
  std::shared_ptr<DemRveSettings> settings = std::make_shared<DemRveSettings>();
  /// Number of samples: variant k > 0 is the deck re-seeded, sample.generate.seed + k
  /// (RVE-to-RVE scatter); needs the deck to prepare them (no `sample`).
  int variants = 1;
};

/// Reads an `rve` map; paths are relative to `deck_dir`. `adaptive_strain`: the adaptive
/// threshold when the map gives none (FE2: kDefaultAdaptiveStrain; a probe: 0).
RveSpec read_rve_spec(InputMap& m, const std::filesystem::path& deck_dir, double adaptive_strain = 0);

/// The prepared sample as an initialised system: read from spec.sample, or made by
/// running spec.deck in memory (its final state is the sample). Progress to `log`.
/// `as_read`, when given, gets the sample before it is initialised: the state to save for a
/// later run's `sample:`. (Initialising evaluates the contacts once, which moves their
/// tangential springs on by a time step; an initialised state saved and initialised again
/// is not the same sample, and the packing's response then departs from this run's.)
System prepare_rve_sample(const RveSpec& spec, std::ostream* log, System* as_read = nullptr);

/// The spec of variant k: spec itself for k = 0, the deck re-seeded (its seed + k) else.
RveSpec variant_spec(const RveSpec& spec, int k);

/// The prepared samples of every variant, on every rank of `comm`: variant k is prepared
/// (or read, for a given sample) by rank k mod size and broadcast packed as read, so that
/// the ranks need no shared file system; every rank initialises it. `as_read`, when given,
/// gets them before that (what a later run's `sample:` is to read).
std::vector<System> prepare_rve_samples(const RveSpec& spec, MPI_Comm comm, std::ostream* log,
                                        std::vector<System>* as_read = nullptr);

}  // namespace fe2dem
