// SPDX-License-Identifier: MIT
#pragma once
// The `fe2dem dem` input deck: species, boundary, sample, stages and run controls, read
// and validated into a configured System (docs/dem.md lists every key).
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "micro/cell/periodic_cell.h"
#include "micro/cell/walls.h"
#include "micro/crushing.h"
#include "base/units.h"
#include "micro/system.h"

namespace fe2dem {

struct StageSpec {
  std::string name;
  double duration = 0;  ///< s
  Growth growth;
  /// Automated swelling 2: find the volume fraction to grow to such that the sample,
  /// relaxed for the rest of the stage, carries this boundary pressure (Pa) ...
  std::optional<double> relaxed_pressure;
  double pressure_tolerance = 0.02;  ///< ... within this relative tolerance,
  double search_from = 0.4;          ///< bracketing upward from this volume fraction ...
  double search_step = 0.02;         ///< ... in steps of this
  std::array<WallMotion, WallBox::n_walls> walls{};
  CellControl cell;
  /// The contact laws in force: the deck's, with this stage's friction changes.
  ContactLaw particle_law, wall_law;
  double gamma_b = 0, gamma_br = 0;  ///< background damping in force (deck's unless the stage sets it)
  /// Post-processing of the stage's records: "", "compaction", "hydrostatic", "triaxial".
  std::string analysis;
  int hardening_points = 11;  ///< hydrostatic: rows of the Table-7-form hardening table
  CrushingParams crushing;    ///< particle crushing during the stage (off unless given)
};

struct RunSpec {
  double dt = 0;                      ///< s
  std::int64_t record_every = 100;    ///< steps between time-series rows
  std::int64_t snapshot_every = 0;    ///< steps between particle snapshots (0: first and last only)
  std::int64_t checkpoint_every = 0;  ///< steps between checkpoints (0: final only)
  double max_dt_fraction = 0.2;       ///< dt must not exceed this fraction of the contact duration
  bool contact_scatter = false;       ///< write the (delta, fn) scatter of the final state
  double progress_interval_s = 5;     ///< wall-clock seconds between progress lines
  double solid_energy_ratio = 1e-2;   ///< "solid" (thesis 4.2): E_kin/E_el below this ...
  double solid_coordination = 3;      ///< ... and Z without rattlers above this
};

struct Deck {
  std::string file;
  Units units;
  System system;                   ///< configured, not yet initialised
  std::vector<StageSpec> stages;
  RunSpec run;
  std::uint64_t seed = 0;
  std::optional<std::string> sample_from;  ///< checkpoint the sample was read from
  nlohmann::json as_read;          ///< the deck as understood, defaults filled in
};

/// Values a program sets on a deck (the diagnosis's model boxes, RVE variants' seeds),
/// typed; read and validated where the deck reads them, as if it said them.
struct DeckSettings {
  std::optional<Vec3> wall_box;                ///< boundary.walls.box, m
  std::optional<long long> sample_count;       ///< sample.generate.count
  std::optional<std::uint64_t> sample_seed;    ///< sample.generate.seed
};

/// Reads and validates a deck, after overrides "KEY.PATH=VALUE" (e.g.
/// "sample.generate.count=125", "stages[2].duration=0.5") and then `settings`; throws
/// fe2dem::Error naming file, line, key and value.
Deck load_deck(const std::string& file, const std::vector<std::string>& overrides = {},
               const DeckSettings& settings = {});

}  // namespace fe2dem
