// Every input under inputs/ is a documented use and is run small, through the CLI: the
// subcommand named on its "# run: fe2dem COMMAND ..." line, with the options on its
// "# test:" line (required for `dem` decks: the overrides that make them small; the way
// PETSc's /*TEST*/ blocks make each tutorial a regression test). The run must succeed and
// write its summary, and every "# expect: PATH = VALUE +- TOL" line of the input (TOL
// absolute, or relative with a % sign; PATH as for sweeps' `collect`, e.g.
// "stages[compaction].compaction.stress_bottom_max_Pa") must hold for that summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "lab/sweep.h"

namespace {

namespace fs = std::filesystem;

// The text after "# KEY:" on the first such line of the file ("" if none).
std::string header_line(const fs::path& deck, const std::string& key) {
  std::ifstream f(deck);
  std::string line;
  const std::string tag = "# " + key + ":";
  while (std::getline(f, line))
    if (line.rfind(tag, 0) == 0) return line.substr(tag.size());
  return "";
}

// Every "# expect:" line of a file.
std::vector<std::string> expect_lines(const fs::path& deck) {
  std::ifstream f(deck);
  std::vector<std::string> out;
  for (std::string line; std::getline(f, line);)
    if (line.rfind("# expect:", 0) == 0) out.push_back(line.substr(9));
  return out;
}

// Checks one "PATH = VALUE +- TOL[%]" against a summary; returns the number of checks (1).
int check_expectation(const std::string& spec, const nlohmann::json& summary) {
  static const std::regex re(R"(^\s*(\S+)\s*=\s*(\S+)\s*\+-\s*([0-9.eE+-]+)(%?)\s*$)");
  std::smatch m;
  if (!std::regex_match(spec, m, re)) {
    ADD_FAILURE() << "malformed '# expect:" << spec << "' (expected PATH = VALUE +- TOL[%])";
    return 0;
  }
  const nlohmann::json v = fe2dem::summary_value(summary, m[1]);
  if (m[2] == "true" || m[2] == "false") {
    EXPECT_EQ(v, nlohmann::json(m[2] == "true")) << m[1];
    return 1;
  }
  if (!v.is_number()) {
    ADD_FAILURE() << m[1] << " is not a number in the summary: " << v.dump();
    return 0;
  }
  const double expected = std::stod(m[2]);
  const double tol = std::stod(m[3]) * (m[4] == "%" ? std::abs(expected) / 100 : 1.0);
  EXPECT_NEAR(v.get<double>(), expected, tol) << m[1];
  return 1;
}

// Every .yaml under inputs/, relative to it: one test each, so that ctest runs them side by
// side (listed when the binary is built; a new input rebuilds it: tests/CMakeLists.txt).
std::vector<std::string> every_input() {
  const fs::path root = fs::path(FE2DEM_SOURCE_DIR) / "inputs";
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.path().extension() == ".yaml") out.push_back(fs::relative(e.path(), root).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

// An input's path less its extension, in letters, digits and underscores: its test's name
// and its output folder's.
std::string flat_name(const std::string& input) {
  std::string name = fs::path(input).replace_extension().generic_string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

class EveryInput : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryInput, RunsSmallFromTheCli) {
  const fs::path deck = fs::path(FE2DEM_SOURCE_DIR) / "inputs" / GetParam();
  if (!fs::exists(deck)) GTEST_SKIP() << deck << " was removed after the test list was made";
  std::ifstream head(deck);
  std::string first;
  std::getline(head, first);
  EXPECT_EQ(first.rfind("# ", 0), 0u) << "each deck starts with a comment saying what it is";
  std::istringstream run(header_line(deck, "run"));
  std::string program, command;
  run >> program >> command;
  ASSERT_EQ(program, "fe2dem") << "input has no '# run: fe2dem COMMAND ...' line";
  const std::string opts = header_line(deck, "test");
  if (command == "dem") EXPECT_FALSE(opts.empty()) << "deck has no '# test:' line";
  const fs::path out = fs::temp_directory_path() / ("fe2dem_inputs_" + flat_name(GetParam()));
  fs::remove_all(out);
  const std::string cmd = std::string(FE2DEM_BINARY) + " " + command + " '" + deck.string() + "' --out '" + out.string() +
                          "' " + (command == "dem" || command == "sweep" || command == "macro" ? "--quiet " : "") + opts +
                          " > '" + out.string() + ".log' 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  std::ifstream summary(out / "summary.json");
  ASSERT_TRUE(summary.good()) << cmd;
  const nlohmann::json s = nlohmann::json::parse(summary);
  if (command == "dem") EXPECT_GT(s["steps"].get<long>(), 0);
  int checks = 0;
  for (const std::string& spec : expect_lines(deck)) checks += check_expectation(spec, s);
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
  std::cout << GetParam() << ": " << checks << " expected values checked\n";
}

INSTANTIATE_TEST_SUITE_P(Inputs, EveryInput, ::testing::ValuesIn(every_input()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return flat_name(info.param); });

TEST(Inputs, ThereAreInputsToRun) { EXPECT_GE(every_input().size(), 2u); }

// An option that takes a value, followed by another option instead (`--out --quiet`), is
// refused with the usage; nothing is written (not even a folder named --quiet).
TEST(Inputs, AnOptionWithoutItsValueIsRefused) {
  const fs::path dir = fs::temp_directory_path() / "fe2dem_cli_option_value";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string deck = std::string(FE2DEM_SOURCE_DIR) + "/inputs/examples/drum_hertz.yaml";
  for (const std::string& args : std::vector<std::string>{"macro '" + deck + "' --out --quiet",
                                                          "macro '" + deck + "' --quiet --out",
                                                          "mold-check table.csv --out --quiet", "sweep s.yaml --out --jobs 2"}) {
    const std::string cmd = "cd '" + dir.string() + "' && " + FE2DEM_BINARY + " " + args + " > log.txt 2>&1";
    EXPECT_NE(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream log(dir / "log.txt");
    std::stringstream text;
    text << log.rdbuf();
    EXPECT_NE(text.str().find("needs a value"), std::string::npos) << args << ": " << text.str();
    fs::remove(dir / "log.txt");
    EXPECT_TRUE(fs::is_empty(dir)) << args;
  }
  fs::remove_all(dir);
}

// `fe2dem COMMAND --help` (or -h) prints that command's usage and exits 0, for every command.
TEST(Inputs, EveryCommandHasItsHelp) {
  const fs::path log = fs::temp_directory_path() / "fe2dem_cli_help.txt";
  for (const std::string cmd : {"dem", "macro", "probe", "sweep", "calibrate", "compare", "units-check", "mix",
                                "diagnose", "synthesize", "mold-check"}) {
    for (const char* flag : {"--help", "-h"}) {
      const std::string run = std::string(FE2DEM_BINARY) + " " + cmd + " " + flag + " > '" + log.string() + "' 2>&1";
      EXPECT_EQ(std::system(run.c_str()), 0) << run;
      std::ifstream in(log);
      std::stringstream text;
      text << in.rdbuf();
      EXPECT_EQ(text.str().rfind("usage: fe2dem " + cmd + " ", 0), 0u) << cmd << ": " << text.str();
      // Only its own paragraph: the first line, then lines indented as its description.
      std::istringstream lines(text.str());
      std::string line;
      std::getline(lines, line);
      while (std::getline(lines, line)) EXPECT_EQ(line.rfind("      ", 0), 0u) << cmd << ": " << line;
    }
  }
  fs::remove(log);
}

}  // namespace
