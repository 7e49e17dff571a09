// SPDX-License-Identifier: MIT
#pragma once
// `fe2dem synthesize GENERATOR.yaml --out DIR`: "measured" compaction data made by the
// diagnosis's own forward model with a hidden mechanism (or none) and noise, for tests
// and demonstrations of `fe2dem diagnose` (docs/diagnose.md). DIR/dataset.yaml and one
// CSV per test are all a diagnosis sees; the generator's settings (the truth) go to
// DIR/truth.json only.
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fe2dem {

nlohmann::json synthesize_dataset(const std::string& generator_file, const std::filesystem::path& out,
                                  const std::vector<std::string>& overrides, std::ostream* log);

}  // namespace fe2dem
