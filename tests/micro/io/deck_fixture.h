// Writing small decks to a scratch folder and running them through the same path as
// `fe2dem dem`.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lab/protocols.h"
#include "micro/io/deck.h"
#include "micro/run.h"

namespace fe2dem::test {

/// A 64-particle swelling + compaction deck in thesis units (Table 6 ratios).
inline std::string small_deck(const std::string& time_unit = "1.0") {
  return "units: {system: thesis, time_unit: " + time_unit + R"(}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 20, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 20, mu: 0.2, gamma: 0.01}
    rolling: {k: 2, mu: 0.01, gamma: 0.001}
    torsion: {k: 2, mu: 0.01, gamma: 0.001}
  wall: {same_as: particle}
background_damping: {translation: 0.01, rotation: 0.01}
boundary:
  walls: {box: [0.04, 0.04, 0.04]}
sample:
  generate: {count: 64, radius: {uniform: [0.002, 0.004]}, speed: 0.1, seed: 3}
stages:
  - name: swelling
    duration: 1.0
    growth: {rate: 0.5, until_volume_fraction: 0.45}
  - name: compaction
    duration: 0.4
    walls:
      top: {sinusoid: {amplitude: 0.004, period: 0.4}}
run: {dt: 1.0e-4, record_every: 100, snapshot_every: 5000}
)";
}

class DeckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("fe2dem_test_" + std::string(info->test_suite_name()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  nlohmann::json run(const std::string& deck_file, const std::string& out,
                     const std::string& restart = "",
                     const std::vector<std::string>& overrides = {}) {
    Deck d = load_deck(deck_file, overrides);
    RunOptions o;
    o.analyses = thesis_analyses();
    o.out = dir_ / out;
    if (!restart.empty()) o.restart = restart;
    return run_dem(d, o);
  }
  static std::string slurp(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
  }
  std::filesystem::path dir_;
};

}  // namespace fe2dem::test
