// SPDX-License-Identifier: MIT
#pragma once
// Helpers of the coupling tests: a small prepared RVE sample (inputs/rve/sample.yaml at
// the size of its "# test:" line), made once per test process.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "coupling/rve_spec.h"

namespace fe2dem::test {

/// The RVE spec of the small sample, its trial settings as given.
inline RveSpec small_rve_spec(const std::vector<std::string>& extra = {}) {
  RveSpec s;
  s.deck = std::string(FE2DEM_SOURCE_DIR) + "/inputs/rve/sample.yaml";
  s.deck_overrides = {"sample.generate.count=100", "boundary.periodic.box=[0.032,0.032,0.032]"};
  for (const auto& e : extra) s.deck_overrides.push_back(e);
  return s;
}

/// The prepared small sample (100 particles, p ~ 1e5 Pa); `extra` deck overrides make a
/// variant (prepared once per distinct list).
inline const System& small_sample(const std::vector<std::string>& extra = {}) {
  static std::vector<std::pair<std::vector<std::string>, std::unique_ptr<System>>> cache;
  for (const auto& [k, s] : cache)
    if (k == extra) return *s;
  std::string tag = "fe2dem_rve_sample";
  for (const auto& e : extra) tag += "_" + std::to_string(std::hash<std::string>{}(e) % 100000);
  const auto dir = std::filesystem::temp_directory_path() / tag;
  std::filesystem::remove_all(dir);
  cache.emplace_back(extra, std::make_unique<System>(prepare_rve_sample(small_rve_spec(extra), dir, nullptr)));
  return *cache.back().second;
}

}  // namespace fe2dem::test
