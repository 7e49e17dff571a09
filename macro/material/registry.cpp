// SPDX-License-Identifier: MIT
#include "macro/material/registry.h"

#include <algorithm>

#include "macro/material/cam_clay_material.h"

namespace fe2dem {

MaterialRegistry::MaterialRegistry() {
  for (const bool plastic : {false, true})
    add(plastic ? "cam_clay" : "elastic", [plastic](InputMap& m, const std::filesystem::path& dir) {
      return std::make_shared<const CamClayMaterial>(read_cam_clay_params(m, dir, plastic));
    });
}

MaterialRegistry& MaterialRegistry::instance() {
  static MaterialRegistry r;
  return r;
}

void MaterialRegistry::add(const std::string& name, MaterialFactory factory) {
  for (auto& [n, f] : entries_)
    if (n == name) {
      f = std::move(factory);
      return;
    }
  entries_.emplace_back(name, std::move(factory));
}

std::vector<std::string> MaterialRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& e : entries_) n.push_back(e.first);
  std::sort(n.begin(), n.end());
  return n;
}

std::shared_ptr<const MaterialModel> MaterialRegistry::read(InputMap& m, const std::filesystem::path& deck_dir) const {
  const std::string model = m.choice("model", names(), "cam_clay");
  for (const auto& [n, f] : entries_)
    if (n == model) {
      std::shared_ptr<const MaterialModel> mm = f(m, deck_dir);
      m.finish();
      return mm;
    }
  return nullptr;  // not reached: choice() accepts registered names only
}

std::shared_ptr<const MaterialModel> read_material(InputMap& mat, const std::filesystem::path& deck_dir) {
  if (!mat.has("include")) return MaterialRegistry::instance().read(mat, deck_dir);
  const std::filesystem::path inc = deck_dir / mat.string("include");
  if (!std::filesystem::exists(inc)) mat.fail("include", "a material file (" + inc.string() + " does not exist)");
  std::vector<std::string> changes;
  if (mat.has("set"))
    for (const std::string& c : mat.strings("set")) changes.push_back("material." + c);
  mat.finish();
  InputMap other = InputMap::load(inc.string(), changes);
  InputMap m = other.map("material");
  auto model = MaterialRegistry::instance().read(m, inc.parent_path());
  other.finish();
  return model;
}

}  // namespace fe2dem
