// SPDX-License-Identifier: MIT
#pragma once
// `fe2dem macro`: load stepping of the solid with automatic cut-back (a step whose Newton
// solve fails is rolled back, nothing committed, and retried with half the time step) and
// growth after easy steps; outputs in DIR (staged, moved in only when the run succeeds):
//   curve.csv     one row per accepted step: time, Newton iterations, prescribed values and
//                 reactions of every boundary, volume-averaged Cauchy stress, p, q, volume
//                 and volumetric strains (and the volume fraction when an initial one is given)
//   newton.csv    residual norm of every Newton iteration of every attempted step
//   fields.h5 + fields.xmf   fields for ParaView at the output times
//   checkpoint_STEP.h5 (every steps.checkpoint_every steps) and final.h5: the committed
//                 state, the step controls and the curve so far; `restart` continues from
//                 one identically (same deck, same number of ranks)
//   summary.json  the deck as read, mesh and solver facts, step statistics, final state
#include <filesystem>
#include <iosfwd>
#include <mpi.h>
#include <nlohmann/json.hpp>
#include <string>

#include "macro/fe/deck.h"

namespace fe2dem {

struct MacroRunOptions {
  std::filesystem::path out;
  std::string petsc_options;  ///< appended after the deck's
  std::filesystem::path restart;  ///< a checkpoint of this deck to continue from (empty: none)
  std::ostream* log = nullptr;
  int threads = 1;  ///< per rank, over its Gauss points
};

/// Runs the deck; returns the summary (also written to DIR/summary.json). Throws
/// fe2dem::Error when a step cannot converge above dt_min.
nlohmann::json run_macro(const MacroDeck& deck, const MacroRunOptions& opt, MPI_Comm comm);

}  // namespace fe2dem
