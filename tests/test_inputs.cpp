// Every deck under inputs/ is a documented use and is run small, through the CLI, with
// the overrides on its "# test:" line (the way PETSc's /*TEST*/ blocks make each tutorial
// a regression test). The run must succeed and write its summary.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string test_options(const fs::path& deck) {
  std::ifstream f(deck);
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("# test:", 0) == 0) return line.substr(7);
  return "";
}

TEST(Inputs, EveryDeckRunsSmallFromTheCli) {
  const fs::path root = fs::path(FE2DEM_SOURCE_DIR) / "inputs";
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    std::ifstream head(e.path());
    std::string first;
    std::getline(head, first);
    EXPECT_EQ(first.rfind("# ", 0), 0u) << "each deck starts with a comment saying what it is";
    const std::string opts = test_options(e.path());
    EXPECT_FALSE(opts.empty()) << "deck has no '# test:' line";
    const fs::path out = fs::temp_directory_path() / ("fe2dem_inputs_" + e.path().stem().string());
    fs::remove_all(out);
    const std::string cmd = std::string(FE2DEM_BINARY) + " dem '" + e.path().string() + "' --out '" +
                            out.string() + "' --quiet " + opts + " > '" + out.string() + ".log' 2>&1";
    const int rc = std::system(cmd.c_str());
    EXPECT_EQ(rc, 0) << cmd;
    std::ifstream summary(out / "summary.json");
    ASSERT_TRUE(summary.good()) << cmd;
    const nlohmann::json s = nlohmann::json::parse(summary);
    EXPECT_GT(s["steps"].get<long>(), 0);
    fs::remove_all(out);
    fs::remove(out.string() + ".log");
    ++n;
  }
  EXPECT_GE(n, 2);
}

}  // namespace
