// Determinism, bit-for-bit restart, and unit scaling (thesis section 5.2, Fig. 25).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "base/error.h"
#include "base/hdf5_file.h"
#include "base/output.h"
#include "tests/micro/io/deck_fixture.h"

namespace fe2dem {
namespace {

using test::DeckTest;

std::vector<std::vector<double>> read_csv(const std::filesystem::path& p,
                                          std::vector<std::string>* header = nullptr) {
  std::ifstream f(p);
  std::string line;
  std::getline(f, line);
  if (header) *header = split_csv_line(line);
  std::vector<std::vector<double>> rows;
  while (std::getline(f, line)) {
    std::vector<double> r;
    for (const std::string& c : split_csv_line(line)) r.push_back(std::stod(c));
    rows.push_back(r);
  }
  return rows;
}

std::vector<double> final_dataset(const std::filesystem::path& p, const std::string& name) {
  H5File f(p.string(), H5File::Mode::Read);
  H5Group root = f.root();
  return root.open_group("state").open_group("particles").read_doubles(name, name == "radius" ? 1 : 3);
}

TEST_F(DeckTest, SameInputGivesIdenticalOutput) {
  const std::string deck = write("d.yaml", test::small_deck());
  run(deck, "a");
  run(deck, "b");
  EXPECT_EQ(slurp(dir_ / "a" / "timeseries.csv"), slurp(dir_ / "b" / "timeseries.csv"));
  EXPECT_EQ(final_dataset(dir_ / "a" / "final.h5", "position"),
            final_dataset(dir_ / "b" / "final.h5", "position"));
}

TEST_F(DeckTest, RestartContinuesBitForBit) {
  std::string text = test::small_deck();
  text.replace(text.find("snapshot_every: 5000"), 20, "snapshot_every: 5000, checkpoint_every: 6000");
  // The compaction analysis reads the whole stage's records: those before the
  // checkpoint travel in it.
  text.replace(text.find("top: {sinusoid: {amplitude: 0.004, period: 0.4}}"), 48,
               "top: {sinusoid: {amplitude: 0.004, period: 0.4}}\n    analysis: compaction");
  const std::string deck = write("d.yaml", text);
  run(deck, "full");
  // Step 6000 is inside the swelling stage (10000 steps), 12000 inside the compaction.
  for (const char* ck : {"checkpoint_0000006000.h5", "checkpoint_0000012000.h5"}) {
    SCOPED_TRACE(ck);
    const auto out = std::string("restart_") + ck;
    run(deck, out, (dir_ / "full" / ck).string());
    for (const char* name : {"position", "velocity", "angular_velocity", "force"})
      EXPECT_EQ(final_dataset(dir_ / "full" / "final.h5", name),
                final_dataset(dir_ / out / "final.h5", name))
          << name;
    // The restarted run's record reads as the uninterrupted one's: the whole time series
    // (the rows before the checkpoint travel in it), digit for digit, and the summary's
    // stages and step count.
    EXPECT_EQ(slurp(dir_ / "full" / "timeseries.csv"), slurp(dir_ / out / "timeseries.csv"));
    EXPECT_EQ(slurp(dir_ / "full" / "compaction.csv"), slurp(dir_ / out / "compaction.csv"));
    const auto summary = [&](const std::string& d) {
      std::ifstream in(dir_ / d / "summary.json");
      return nlohmann::json::parse(in);
    };
    const nlohmann::json sa = summary("full"), sb = summary(out);
    EXPECT_EQ(sa["stages"], sb["stages"]);
    EXPECT_EQ(sa["steps"], sb["steps"]);
    EXPECT_EQ(sa["stages"].size(), 2u);
  }
  // A deck that cannot have written the checkpoint is refused, naming what differs.
  EXPECT_THROW(run(deck, "wrong", (dir_ / "full" / "checkpoint_0000006000.h5").string(),
                   {"sample.generate.count=27"}),
               Error);
  try {
    run(deck, "other_dt", (dir_ / "full" / "checkpoint_0000006000.h5").string(), {"run.dt=5.0e-5"});
    ADD_FAILURE() << "a restart with another dt was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("run.dt (checkpoint: 0.0001, now: 5e-05)"), std::string::npos) << e.what();
  }
}

// The same deck in the thesis's units with t_u = 1 and with t_u = sqrt(1e-5) s: times
// scale with t_u, stresses with 1/t_u^2, lengths, ratios and counts are unchanged.
TEST_F(DeckTest, UnitScalingGivesIdenticalScaledResults) {
  const double tu = std::sqrt(1e-5);
  std::ostringstream tus;
  tus.precision(17);
  tus << tu;
  run(write("a.yaml", test::small_deck("1.0")), "a");
  run(write("b.yaml", test::small_deck(tus.str())), "b");
  std::vector<std::string> header;
  const auto a = read_csv(dir_ / "a" / "timeseries.csv", &header);
  const auto b = read_csv(dir_ / "b" / "timeseries.csv");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 50u);
  double worst = 0;
  int stress_columns = 0;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& h = header[c];
    double scale = 1.0;  // lengths, volumes, counts, ratios
    if (h == "time_s") scale = tu;
    if (h.size() > 3 && h.substr(h.size() - 3) == "_Pa") {
      scale = 1.0 / (tu * tu);
      ++stress_columns;
    }
    if (h.size() > 2 && h.substr(h.size() - 2) == "_J") scale = 1.0 / (tu * tu);
    double col_max = 0;
    for (const auto& r : a) col_max = std::max(col_max, std::abs(r[c]) * scale);
    for (std::size_t k = 0; k < a.size(); ++k) {
      const double expected = a[k][c] * scale;
      const double err = std::abs(b[k][c] - expected) / std::max(col_max, 1e-300);
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-8) << h << " row " << k << ": " << b[k][c] << " vs " << expected;
    }
  }
  EXPECT_GT(stress_columns, 10);
  // The run did something: a contact network formed (coordination number, column 6).
  double z_max = 0;
  for (const auto& r : a) z_max = std::max(z_max, r[6]);
  EXPECT_GT(z_max, 2.0);
  std::cout << "worst relative difference after scaling: " << worst << "\n";
}

}  // namespace
}  // namespace fe2dem
