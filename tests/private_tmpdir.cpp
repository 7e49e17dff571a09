// SPDX-License-Identifier: MIT
// Every test process gets a temporary folder of its own: TMPDIR, which
// std::filesystem::temp_directory_path() and the children a test starts follow. ctest runs
// the tests as parallel processes, and two tests that named the same scratch path
// (MacroSolid.PatchTest3DElastic and PatchTest3DCamClayPlastic both wrote
// fe2dem_macro_patch3/deck.yaml) read each other's half-written decks. The folder is
// removed when every test of the process passed, and kept for inspection otherwise.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

class PrivateTmpdir : public ::testing::Environment {
 public:
  void SetUp() override {
    const std::string pattern = (std::filesystem::temp_directory_path() / "fe2dem_test.XXXXXX").string();
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    ASSERT_NE(mkdtemp(buf.data()), nullptr) << "cannot create a temporary folder like " << pattern;
    dir_ = buf.data();
    ASSERT_EQ(setenv("TMPDIR", dir_.c_str(), 1), 0);
  }
  void TearDown() override {
    if (dir_.empty()) return;
    if (::testing::UnitTest::GetInstance()->Passed()) {
      std::error_code ec;
      std::filesystem::remove_all(dir_, ec);
    } else {
      std::fprintf(stderr, "the test's temporary files are kept in %s\n", dir_.c_str());
    }
  }

 private:
  std::string dir_;
};

const ::testing::Environment* const kTmpdir = ::testing::AddGlobalTestEnvironment(new PrivateTmpdir);

}  // namespace
