// SPDX-License-Identifier: MIT
#pragma once
// What a roller study reads after each pass of the drum (docs/roller.md): the layer's
// density in the rolled zone, its profile over depth at mid-length with the stresses left
// in it, the surface (rut and bow wave), the drum's sinkage, contact, rolling resistance
// and work over the pass, and how much of that work the layer stored and dissipated.
//
// The rolled zone is the part of the surface's extent that the drum's axis passes over
// (the path clipped to the surface); the rut and the depth profile are means over its
// middle half, clear of the turns. Rows are kept on rank 0 and go into
// checkpoints, so a restarted run writes the same files.
#include <mpi.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "base/output.h"
#include "macro/fe/deck.h"
#include "macro/fe/drum.h"
#include "macro/fe/solid.h"

namespace fe2dem {

class H5Group;

class PassRecorder {
 public:
  /// For a deck whose drum follows a path of passes; files in `dir` (rank 0).
  PassRecorder(const MacroDeck& deck, const Solid& solid, const std::filesystem::path& dir, MPI_Comm comm);

  /// The end of the first pass not yet recorded (+inf after the last), for the step control
  /// to land on. (Not "the first end after t": a step that ends within the step control's
  /// tolerance short of an end records the pass, and must not land on that end again.)
  double next_end() const;
  /// An accepted step of length dt: the drum's measures at its end accumulate into the pass.
  void step(const DrumContact::Measures& m, double dt);
  /// At t, the end of pass `pass` (1-based): the layer and the surface now (collective).
  void pass_end(const Solid& solid, double t);
  int passes_done() const { return done_; }

  /// The passes so far (rank 0; empty elsewhere).
  nlohmann::json summary() const;
  /// Rows and accumulators into a checkpoint (rank 0's `g`), and back.
  void save(H5Group* g) const;
  void load(const H5Group* g);
  void close();

  static constexpr std::size_t kPassColumns = 16, kSurfaceColumns = 6, kDepthColumns = 9;

 private:
  struct Accumulator {
    double max_sinkage = 0, contact_length = 0, peak_pressure = 0, fx = 0, work = 0, on_layer_time = 0;
    double x = NAN, height = NAN, f[2] = {0, 0};  ///< the drum at the previous step
  };
  void write_rows(CsvWriter* w, const std::vector<double>& rows, std::size_t cols) const;
  static constexpr std::size_t kCell = 8;  ///< values per cell gathered at a pass's end

  MPI_Comm comm_;
  int rank_ = 0, dim_ = 2;
  std::optional<double> nu0_;
  std::vector<double> ends_;
  double zone_lo_ = 0, zone_hi_ = 0, top_ = 0;
  int done_ = 0;
  Accumulator acc_;
  double springs_before_ = 0;  ///< the contact springs' energy at the last pass's end
  std::vector<double> pass_rows_, surface_rows_, depth_rows_;  // rank 0
  std::unique_ptr<CsvWriter> passes_, surface_, depth_;
};

}  // namespace fe2dem
