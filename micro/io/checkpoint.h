// SPDX-License-Identifier: MIT
#pragma once
// Checkpoint/restart of a DEM system through HDF5. A checkpoint holds everything the
// integrator carries from one step to the next - particles with their forces, the
// boundary, the Verlet lists with every contact history and the rebuild references - so
// a restarted run continues bit for bit. The same file serves as a prepared sample.
#include <cstdint>
#include <string>
#include <vector>

#include "micro/system.h"

namespace fe2dem {

/// Where in the deck's stage list a checkpoint was taken, and the run-level records a
/// continued run needs to report the same numbers.
struct RunPosition {
  std::int64_t stage = 0;             ///< index of the stage in progress
  std::int64_t stage_first_step = 0;  ///< global step at which that stage began
  double reference_volume = 0;        ///< volume at the run start (volumetric strain), m^3
  double stress_bottom_max = 0;       ///< largest bottom-wall stress so far, Pa
  double stress_top_max = 0;          ///< largest top-wall stress so far, Pa
  double stage_volume = 0;            ///< volume at the start of the stage, m^3
  double stage_height = 0;            ///< sample height at the start of the stage, m
  double stage_growth_target = 0;     ///< volume fraction found by a swelling-2 search (NaN: none)
  std::size_t stage_columns = 0;      ///< values per recorded row
  std::vector<double> stage_rows;     ///< the stage's time-series rows so far (for its analysis)
  std::string deck;                   ///< the deck as read (JSON), for the restart's check; "" if none
  /// The run's record so far, so that a restarted run's outputs read as the uninterrupted
  /// run's: every row of timeseries.csv (stage_columns values each), the summary entries of
  /// the finished stages (JSON array; "" in older checkpoints) and the step the run began at.
  std::vector<double> series_rows;
  std::string stages;
  std::int64_t run_first_step = 0;
};

/// Writes atomically (temporary file, then rename).
void save_checkpoint(const std::string& path, const System& s, const RunPosition& pos);
/// Restores the full state into a system configured from the same deck.
RunPosition load_checkpoint(const std::string& path, System& s);
/// Only the run position stored in a checkpoint.
RunPosition read_run_position(const std::string& path);
/// Reads a prepared sample (a checkpoint of another run) as the starting state of a new
/// run: particles, boundary geometry and contact histories; time and step restart at 0.
void load_sample(const std::string& path, bool periodic, System& s);
/// The same from a system in memory (the final state of a preparation run): what
/// load_sample gives for that state's checkpoint, without the file.
void adopt_sample(const System& prepared, System& s);

/// The state of a periodic system (as a checkpoint holds it) appended to `out` as doubles,
/// for material points that travel through MPI and macro checkpoints.
void pack_system(const System& s, std::vector<double>& out);
/// Restores a state packed by pack_system into a system configured alike; returns the end
/// of what it read.
const double* unpack_system(const double* in, const double* end, System& s);

}  // namespace fe2dem
