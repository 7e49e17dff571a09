// SPDX-License-Identifier: MIT
#pragma once
// The `dem_rve` material of a macro deck (FE2, docs/fe2.md): every Gauss point owns a
// periodic DEM RVE cloned from a prepared sample (or one of its re-seeded variants).
#include "coupling/rve_spec.h"
#include "macro/material/registry.h"

namespace fe2dem {

class DemRveMaterial final : public MaterialModel {
 public:
  explicit DemRveMaterial(RveSpec spec) : spec_(std::move(spec)) {}
  std::string name() const override { return "dem_rve"; }
  /// The samples of every variant, prepared per rank in scratch folders and broadcast.
  Prototypes make_prototypes(MPI_Comm comm, std::ostream* log) const override;
  /// Samples prepared for the run are kept as read (rve_sample.h5, rve_sample_1.h5, ...),
  /// usable as `sample:` of later runs: a run of the kept sample repeats this one.
  void write_outputs(const Prototypes& p, const std::filesystem::path& dir) const override;
  /// "rve": particles, variants, tangent and the trials that did not settle (all ranks).
  nlohmann::json summary(const Prototypes& p, MPI_Comm comm) const override;
  nlohmann::json counters(MPI_Comm comm) const override;
  void resume_counters(const nlohmann::json& c, MPI_Comm comm) const override;
  /// Adaptive evaluation (docs/fe2.md).
  bool linearises() const override { return true; }
  const RveSpec& spec() const { return spec_; }

 private:
  RveSpec spec_;
  mutable std::vector<System> as_read_;  ///< make_prototypes' samples before initialising, to keep
};

/// Adds `dem_rve` to the registry.
void register_dem_rve_material(MaterialRegistry& registry = MaterialRegistry::instance());

}  // namespace fe2dem
