// SPDX-License-Identifier: MIT
#pragma once
// Helpers of the coupling tests: a small prepared RVE sample (inputs/rve/sample.yaml at
// 100 particles), made once per test process; the FE2 roller's unstressed sample.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "coupling/rve_spec.h"
#include "micro/io/deck.h"
#include "micro/run.h"

namespace fe2dem::test {

/// The RVE spec of the small sample, default trial settings.
inline RveSpec small_rve_spec() {
  RveSpec s;
  s.deck = std::string(FE2DEM_SOURCE_DIR) + "/inputs/rve/sample.yaml";
  s.deck_overrides = {"sample.generate.count=100", "boundary.periodic.box=[0.032,0.032,0.032]"};
  return s;
}

/// The folder of the small sample of this test process (ctest runs tests in parallel
/// processes, each with a temporary folder of its own: tests/private_tmpdir.cpp).
inline std::filesystem::path small_sample_dir() {
  return std::filesystem::temp_directory_path() / "fe2dem_rve_sample";
}

/// The prepared small sample (100 particles, p ~ 1e5 Pa), made once per process; its
/// checkpoint is small_sample_dir() / "final.h5".
inline const System& small_sample() {
  static const std::unique_ptr<System> s = [] {
    // The sample deck's run with its outputs (the tests' decks read its final.h5).
    std::filesystem::remove_all(small_sample_dir());
    RveSpec spec = small_rve_spec();
    Deck prep = load_deck(spec.deck, spec.deck_overrides);
    RunOptions opt;
    opt.out = small_sample_dir();
    run_dem(prep, opt);
    spec.sample = (small_sample_dir() / "final.h5").string();
    return std::make_unique<System>(prepare_rve_sample(spec, nullptr));
  }();
  return *s;
}

/// inputs/rve/sample_roller.yaml (the FE2 roller's sample, unstressed) at 100 particles,
/// with `overrides` after the size's, run to `dir` (its final.h5 the sample); its summary.
inline nlohmann::json run_roller_sample(const std::filesystem::path& dir,
                                        std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(),
                   {"sample.generate.count=100", "boundary.periodic.box=[0.05,0.05,0.05]"});
  Deck deck = load_deck(std::string(FE2DEM_SOURCE_DIR) + "/inputs/rve/sample_roller.yaml",
                        overrides);
  RunOptions opt;
  opt.out = dir;
  return run_dem(deck, opt);
}

}  // namespace fe2dem::test
