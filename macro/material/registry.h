// SPDX-License-Identifier: MIT
#pragma once
// Materials by name: the `material:` map of a macro deck names its model, and the registry
// turns the map into a MaterialModel. macro/ registers `elastic` and `cam_clay`; a library
// above it adds its own (coupling/ registers `dem_rve`), so the FE core never sees what a
// material is made of.
#include <mpi.h>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/input.h"
#include "macro/material/material_point.h"

namespace fe2dem {

using Prototypes = std::vector<std::unique_ptr<MaterialPoint>>;

/// A material as a deck describes it: read and validated with the deck, it makes the
/// prototypes that the Gauss points clone when the run starts.
class MaterialModel {
 public:
  virtual ~MaterialModel() = default;
  /// The registry name ("cam_clay", ...), as the run's log and summary report it.
  virtual std::string name() const = 0;
  /// The prototypes: one, or several variants that the Gauss points draw from. Collective
  /// on `comm` (a DEM RVE prepares its samples on the ranks); progress to `log`.
  virtual Prototypes make_prototypes(MPI_Comm comm, std::ostream* log) const = 0;
  /// Files kept with the run's outputs, written by rank 0 into `dir` (prepared samples).
  virtual void write_outputs(const Prototypes&, const std::filesystem::path& /*dir*/) const {}
  /// Entries the material adds to the run's summary.json (an object), or null; collective
  /// on `comm`.
  virtual nlohmann::json summary(const Prototypes&, MPI_Comm) const { return nullptr; }
  /// The run-wide counters behind that summary (an object), or null: a checkpoint keeps
  /// them and a restart resumes them, so that a restarted run's summary counts the whole
  /// run. Both collective on `comm`.
  virtual nlohmann::json counters(MPI_Comm) const { return nullptr; }
  virtual void resume_counters(const nlohmann::json&, MPI_Comm) const {}
  /// Whether its points may answer a trial by linearisation (MaterialResponse::linearised):
  /// the fields then show each cell's linearised fraction.
  virtual bool linearises() const { return false; }
};

/// Reads the rest of a `material:` map (the `model` key already read); paths relative to
/// `deck_dir`. Throws fe2dem::Error naming the file, key and value.
using MaterialFactory =
    std::function<std::shared_ptr<const MaterialModel>(InputMap& m, const std::filesystem::path& deck_dir)>;

class MaterialRegistry {
 public:
  /// The registry of the process, with macro/'s own materials in it.
  static MaterialRegistry& instance();
  /// Adds (or replaces) `name`.
  void add(const std::string& name, MaterialFactory factory);
  /// Names in alphabetical order.
  std::vector<std::string> names() const;
  /// The model a `material:` map names (key `model`, default cam_clay); an unknown name is
  /// an error that lists the registered ones. The map is finished.
  std::shared_ptr<const MaterialModel> read(InputMap& m, const std::filesystem::path& deck_dir) const;

 private:
  MaterialRegistry();
  std::vector<std::pair<std::string, MaterialFactory>> entries_;
};

/// A deck's `material:` map: a model's map (MaterialRegistry::read), or `{include: FILE,
/// set: [KEY=VALUE, ...]}`, the `material` map of another file (e.g. `fe2dem calibrate`'s
/// camclay.yaml; paths in it relative to that file) with `set` changing its keys as a
/// deck's --set does (KEY inside the material map). Paths relative to `deck_dir`; the map
/// is finished. Throws fe2dem::Error naming the file, key and value.
std::shared_ptr<const MaterialModel> read_material(InputMap& mat, const std::filesystem::path& deck_dir);

}  // namespace fe2dem
