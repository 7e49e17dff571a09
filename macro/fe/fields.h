// SPDX-License-Identifier: MIT
#pragma once
// Field output of the macro solver: one HDF5 file with the mesh and one group per output
// time (displacement on nodes; Cauchy stress, p, q, volumetric strains and, when an initial
// one is given, the volume fraction on cells) and an XDMF index that ParaView opens. The
// ranks' parts are gathered on rank 0, which writes; node numbers are the global dof
// numbers of the distributed mesh divided by the dimension.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "macro/fe/solid.h"

namespace fe2dem {

class H5File;

class FieldWriter {
 public:
  FieldWriter(const Solid& s, const std::filesystem::path& h5, const std::filesystem::path& xdmf,
              std::optional<double> initial_volume_fraction, MPI_Comm comm,
              bool linearised_fraction = false);
  ~FieldWriter();
  void write(const Solid& s, double time);
  /// A restarted run's field file reads as the uninterrupted run's: rank 0 copies in the
  /// frames of `previous` (the field file beside the checkpoint) at times up to `last_time`.
  /// Returns the number copied; a file that cannot be read (a run killed while it wrote)
  /// copies none and says so in `why`.
  int carry_over(const std::filesystem::path& previous, double last_time, std::string& why);

 private:
  void write_xdmf() const;
  std::filesystem::path h5_, xdmf_;
  std::optional<double> nu0_;
  bool linearised_;  ///< write each cell's fraction of points answered by linearisation (FE2)
  MPI_Comm comm_;
  int rank_ = 0, dim_ = 3, nodes_per_cell_ = 8;
  long nodes_ = 0, cells_ = 0;
  std::vector<double> times_;
  std::unique_ptr<H5File> file_;
};

}  // namespace fe2dem
