// SPDX-License-Identifier: MIT
#pragma once
// Particle snapshots of a DEM run for ParaView (HDF5 + XDMF).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace fe2dem {

class System;

/// Particle snapshots in one HDF5 file with an XDMF index that ParaView opens: one
/// temporal collection of particle point sets (radius, velocity, ...) and of contact
/// line sets (normal force, overlap).
class SnapshotWriter {
 public:
  SnapshotWriter(const std::filesystem::path& h5, const std::filesystem::path& xdmf);
  ~SnapshotWriter();
  void write(const System& s);
  /// A restarted run's snapshot file reads as the uninterrupted run's: the frames of
  /// `previous` (the snapshot file beside the checkpoint) up to `last_step` are copied in
  /// first. Returns the number copied; a file that cannot be read (a run killed while it
  /// wrote) copies none and says so in `why`.
  int carry_over(const std::filesystem::path& previous, std::int64_t last_step, std::string& why);

 private:
  void write_xdmf() const;
  struct Entry {
    std::string group;
    double time;
    std::size_t n_particles, n_contacts;
  };
  std::filesystem::path h5_, xdmf_;
  std::vector<Entry> entries_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fe2dem
