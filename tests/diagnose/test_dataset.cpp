// The dataset reader: a valid dataset is read in SI; every kind of bad input is an error
// naming the file, line or key and what was expected; consistency checks are findings
// (the thesis's Table 1 as shipped: the same four rows as the mold check).
#include "diagnose/dataset.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "base/error.h"
#include "diagnose/forward_model.h"
#include "lab/mold_check.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;

class DatasetFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fe2dem_dataset_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  // A dataset with one test whose curve is `csv`; `extra` adds test keys.
  std::string dataset(const std::string& csv, const std::string& extra = "", const std::string& curve_extra = "") {
    write("t.csv", csv);
    const std::string model = std::string(FE2DEM_SOURCE_DIR) + "/inputs/diagnose/compaction_model.yaml";
    return write("d.yaml", "name: d\ntests:\n  - name: t\n    curve: {file: t.csv, strain: {column: eps, unit: percent}, "
                           "stress: {column: s, unit: kPa}" + curve_extra + "}\n"
                           "    mold_diameter: 0.1125\n    l0: 0.065\n    initial_volume_fraction: 0.62\n"
                           "    press_speed: 0.87e-3\n" + extra + "diagnosis: {model: " + model + "}\n");
  }
  std::string error_of(const std::string& file) {
    try {
      read_dataset(file);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(DatasetFiles, ValidCurveIsReadInSiWithItsMetadata) {
  const Dataset d = read_dataset(dataset("eps,s,h_mm\n0,10,65\n5,200,61.75\n10,900,58.5\n12,1500,57.2\n",
                                         "    temperature_C: 35\n", ", height: {column: h_mm, unit: mm}"));
  ASSERT_EQ(d.tests.size(), 1u);
  const MeasuredTest& t = d.tests[0];
  ASSERT_EQ(t.points.size(), 4u);
  EXPECT_DOUBLE_EQ(t.points[1].strain, 0.05);
  EXPECT_DOUBLE_EQ(t.points[1].stress, 2e5);
  EXPECT_DOUBLE_EQ(t.points[2].height, 0.0585);
  EXPECT_NEAR(t.strain_rate, 0.87e-3 / 0.065, 1e-15);
  EXPECT_NEAR(t.temperature, 308.15, 1e-12);
  EXPECT_FALSE(t.has_unloading);
  for (const Finding& f : d.findings) EXPECT_EQ(f.severity, "ok") << f.check << ": " << f.message;
}

// A curve saved on Windows (byte-order mark, CRLF line ends) reads as the Unix file does,
// its last column included: no '\r' left in a value or in a message.
TEST_F(DatasetFiles, CurveWithCrlfAndByteOrderMarkReadsAsTheUnixFile) {
  const std::string unix_csv = "eps,s,branch\n0,10,loading\n5,200,loading\n10,900,loading\n8,400,unloading\n";
  std::string windows_csv = "\xEF\xBB\xBF";
  for (char c : unix_csv) windows_csv += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::string branch = ", branch: branch";
  const Dataset u = read_dataset(dataset(unix_csv, "", branch));
  const Dataset w = read_dataset(dataset(windows_csv, "", branch));
  ASSERT_EQ(w.tests[0].points.size(), u.tests[0].points.size());
  for (std::size_t k = 0; k < u.tests[0].points.size(); ++k) {
    EXPECT_EQ(w.tests[0].points[k].strain, u.tests[0].points[k].strain);
    EXPECT_EQ(w.tests[0].points[k].stress, u.tests[0].points[k].stress);
    EXPECT_EQ(w.tests[0].points[k].branch, u.tests[0].points[k].branch);
  }
  EXPECT_TRUE(w.tests[0].has_unloading);
  const std::string m = error_of(dataset("eps,s\r\n0,10\r\n5,x\r\n"));
  EXPECT_NE(m.find("'x'"), std::string::npos) << m;
  EXPECT_EQ(m.find('\r'), std::string::npos) << m;
}

TEST_F(DatasetFiles, BadInputNamesFileLineKeyAndWhatWasExpected) {
  // A missing column: the key and the CSV's header.
  std::string e = error_of(dataset("eps,stress\n0,1\n1,2\n2,3\n"));
  EXPECT_NE(e.find("'tests[0].curve.stress"), std::string::npos) << e;
  EXPECT_NE(e.find("header has: eps stress"), std::string::npos) << e;
  // Strain in percent given as a fraction unit: the hint.
  write("t2.csv", "eps,s\n0,1\n5,2\n10,3\n");
  std::string y = dataset("eps,s\n0,1\n5,2\n10,3\n");
  {
    std::ifstream f(y);
    std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    text.replace(text.find("unit: percent"), 13, "unit: \"1\"");
    write("d.yaml", text);
  }
  e = error_of(y);
  EXPECT_NE(e.find("t.csv:3"), std::string::npos) << e;
  EXPECT_NE(e.find("unit: percent"), std::string::npos) << e;
  // Loading strain going back: the line.
  e = error_of(dataset("eps,s\n0,1\n5,2\n4,3\n6,4\n"));
  EXPECT_NE(e.find("t.csv:4"), std::string::npos) << e;
  EXPECT_NE(e.find("must not decrease"), std::string::npos) << e;
  // Tensile stress.
  e = error_of(dataset("eps,s\n0,1\n5,-20\n6,100\n"));
  EXPECT_NE(e.find("compression positive"), std::string::npos) << e;
  // An unknown unit.
  e = error_of(dataset("eps,s\n0,1\n5,2\n6,3\n", "", ", time: {column: eps, unit: hours}"));
  EXPECT_NE(e.find("'tests[0].curve.time.unit'"), std::string::npos) << e;
  // A height in mm where m is expected.
  write("t.csv", "eps,s\n0,1\n5,2\n6,3\n");
  write("d.yaml", "name: d\ntests:\n  - {name: t, mold_diameter: 112.5, l0: 0.065, initial_volume_fraction: 0.6, "
                  "press_speed: 0.001}\n");
  e = error_of((dir_ / "d.yaml").string());
  EXPECT_NE(e.find("mold_diameter"), std::string::npos) << e;
  EXPECT_NE(e.find("in m (SI)"), std::string::npos) << e;
  // No press speed nor strain rate.
  write("d.yaml", "name: d\ntests:\n  - {name: t, mold_diameter: 0.1, l0: 0.065, initial_volume_fraction: 0.6}\n");
  e = error_of((dir_ / "d.yaml").string());
  EXPECT_NE(e.find("press_speed"), std::string::npos) << e;
  // A curve without a diagnosis block.
  write("d.yaml", "name: d\ntests:\n  - {name: t, mold_diameter: 0.1, l0: 0.065, initial_volume_fraction: 0.6, "
                  "press_speed: 0.001, curve: {file: t.csv, strain: {column: eps, unit: percent}, "
                  "stress: {column: s}}}\n");
  e = error_of((dir_ / "d.yaml").string());
  EXPECT_NE(e.find("diagnosis"), std::string::npos) << e;
}

TEST_F(DatasetFiles, ConsistencyChecksAreFindingsNotErrors) {
  // Strain from the height column disagrees (l0 in the curve was 60 mm), the stated strain
  // rate disagrees with press speed / l0, the final height disagrees with the last strain.
  const Dataset d = read_dataset(dataset("eps,s,h_mm\n0,10,60\n5,200,57\n10,900,54\n",
                                         "    strain_rate: 0.02\n    final: {height: 0.0560}\n",
                                         ", height: {column: h_mm, unit: mm}"));
  std::map<std::string, std::string> sev;
  for (const Finding& f : d.findings) sev[f.check] = f.severity;
  EXPECT_EQ(sev["strain_vs_height"], "warning");
  EXPECT_EQ(sev["strain_rate"], "warning");
  EXPECT_EQ(sev["final_strain"], "warning");
}

// A press whose speed varies along the stroke (haversine: strain = e (1 - cos(pi t / T)) / 2)
// is not a constant-speed press stated wrongly: its stated mean rate lies in its range of
// rates; a rate five times too high does not.
TEST_F(DatasetFiles, AVaryingPressSpeedIsCheckedAgainstItsRangeNotItsMedian) {
  const double e = 18, T = 10;  // percent, s
  std::ostringstream csv;
  csv << "eps,s,t\n";
  for (int k = 1; k <= 40; ++k) {
    const double t = T * k / 40;
    csv << e * (1 - std::cos(M_PI * t / T)) / 2 << "," << 10 + 50 * k << "," << t << "\n";
  }
  const auto check = [&](double rate) {
    const Dataset d = read_dataset(dataset(csv.str(), "    strain_rate: " + std::to_string(rate) + "\n",
                                           ", time: {column: t, unit: s}"));
    for (const Finding& f : d.findings)
      if (f.check == "time_vs_rate") return f;
    return Finding{};
  };
  const Finding mean = check(0.01 * e / T);
  EXPECT_EQ(mean.severity, "ok") << mean.message;
  EXPECT_NE(mean.message.find("varies"), std::string::npos) << mean.message;
  EXPECT_EQ(check(5 * 0.01 * e / T).severity, "warning");  // 5 x the mean, 3.2 x the peak rate
}

// A model deck's stages after the first (here a hold at ten times the stamp pressure) are
// part of the stamp-pressure preparation only: a sample swelled to the stated nu0 runs the
// first stage and stays at nu0; the stamp-pressure sample ends under the hold's pressure.
TEST_F(DatasetFiles, LaterModelStagesPrepareOnlyTheStampPressureSample) {
  std::ifstream in(std::string(FE2DEM_SOURCE_DIR) + "/inputs/diagnose/compaction_model.yaml");
  std::string deck((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t run = deck.find("\nrun:");
  ASSERT_NE(run, std::string::npos);
  deck.insert(run + 1, "  - name: hold at ten times p_ref\n    duration: 2\n    walls:\n"
                   "      all: {servo: {stress: 0.6, rate: 0.05}}\n");
  write("model.yaml", deck);
  write("t.csv", "eps,s\n0,10\n5,200\n10,900\n");
  const auto prepared = [&](const std::string& initial_state) {
    const Dataset d = read_dataset(write(
        "d.yaml", "name: d\ntests:\n  - name: t\n    curve: {file: t.csv, strain: {column: eps, unit: percent}, "
                  "stress: {column: s, unit: kPa}}\n    mold_diameter: 0.1125\n    l0: 0.065\n"
                  "    initial_volume_fraction: 0.45\n    press_speed: 0.87e-3\n"
                  "diagnosis: {model: model.yaml, initial_state: " + initial_state + ", threads: 1}\n"));
    return ForwardModel(d, nullptr).initial_state(0);
  };
  const InitialState at_nu0 = prepared("volume_fraction");
  EXPECT_EQ(at_nu0.method, "volume_fraction");
  EXPECT_NEAR(at_nu0.fraction, 0.45, 0.005);
  const InitialState stamp = prepared("stamp_pressure");
  EXPECT_EQ(stamp.method, "stamp_pressure");
  EXPECT_NEAR(stamp.pressure, 6e4, 0.2 * 6e4);  // the hold's 6e4 Pa, not the swelling's 6e3
}

// The model follows the test's press: the time column from the point of zero strain, or
// constant speed when that is all the data say; a little beyond the last point.
TEST(LoadingSchedule, FollowsTheTimeColumnOrTheStatedSpeed) {
  MeasuredTest t;
  t.strain_rate = 0.01;
  for (int k = 1; k <= 4; ++k) t.points.push_back({0.01 * k, 1e3 * k, NAN, 10.0 + 2.0 * k, NAN, 0, k});
  t.points.push_back({0.038, 1e3, NAN, 20.0, NAN, 1, 6});
  t.has_unloading = true;
  LoadingSchedule s = ForwardModel::schedule(t);
  // Without a time column: constant speed 0.01 / s, 4 s up to 0.04, 0.2 s down to 0.038.
  ASSERT_EQ(s.time.size(), 4u);
  EXPECT_DOUBLE_EQ(s.loading_end, 4.0);
  EXPECT_NEAR(s.time[2], 4.2, 1e-12);
  EXPECT_NEAR(s.strain[3], 0.038 - (0.02 * 0.002 + 1e-3), 1e-12);
  EXPECT_EQ(s.branch[2], 1);
  // With it: 0.005 / s (2 s per point), zero strain at t = 10 s; the unloading at its own pace.
  t.has_time = true;
  s = ForwardModel::schedule(t);
  ASSERT_EQ(s.time.size(), 7u);
  EXPECT_NEAR(s.time[1], 2.0, 1e-12);
  EXPECT_NEAR(s.loading_end, 8.0, 1e-12);
  EXPECT_NEAR(s.time[5], 10.0, 1e-12);
  EXPECT_NEAR(s.time[6] - s.time[5], (0.02 * 0.002 + 1e-3) / (0.002 / 2.0), 1e-9);
}

TEST(ThesisTable1, DatasetFindsTheRowsTheMoldCheckFinds) {
  const Dataset d = read_dataset(std::string(FE2DEM_SOURCE_DIR) + "/inputs/datasets/thesis_table1.yaml");
  const MoldCheck table = check_mold_table(std::string(FE2DEM_SOURCE_DIR) + "/data/thesis/table1_lab_compaction.csv");
  ASSERT_EQ(d.tests.size(), table.rows.size());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto it = std::find_if(d.findings.begin(), d.findings.end(), [&](const Finding& f) {
      return f.test == d.tests[i].name && f.check == "mass_conservation";
    });
    ASSERT_NE(it, d.findings.end());
    EXPECT_EQ(it->severity == "ok", table.rows[i].consistent) << d.tests[i].name;
  }
  EXPECT_FALSE(d.has_curves());
}

}  // namespace
}  // namespace fe2dem
