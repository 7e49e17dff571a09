// Input validation: every error names file, line, key, value and expectation; a failed
// run leaves earlier outputs untouched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <regex>
#include <sstream>

#include "base/csv_table.h"
#include "base/error.h"
#include "base/output.h"
#include "tests/micro/io/deck_fixture.h"

namespace fe2dem {
namespace {

using test::DeckTest;

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

class DeckErrors : public DeckTest {
 protected:
  // Loads a deck expected to fail; returns the message.
  std::string error_of(const std::string& text) {
    const std::string file = write("bad.yaml", text);
    try {
      load_deck(file);
    } catch (const Error& e) {
      return e.what();
    }
    ADD_FAILURE() << "deck was accepted";
    return "";
  }
};

TEST_F(DeckErrors, UnknownKeyNamesFileLineAndValidKeys) {
  const std::string m = error_of(replace(test::small_deck(), "phi: 0.1,", "phi: 0.1, k3: 5,"));
  EXPECT_NE(m.find("bad.yaml:5:"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key 'species.particle.normal.k3'"), std::string::npos) << m;
  EXPECT_NE(m.find("k2_max"), std::string::npos) << m;  // lists the valid ones
}

TEST_F(DeckErrors, MissingRequiredKey) {
  const std::string m = error_of(replace(test::small_deck(), "run: {dt: 1.0e-4, ", "run: {"));
  EXPECT_NE(m.find("missing required key 'run.dt'"), std::string::npos) << m;
  EXPECT_NE(m.find("bad.yaml:"), std::string::npos) << m;
}

TEST_F(DeckErrors, WrongType) {
  const std::string m = error_of(replace(test::small_deck(), "k1: 20,", "k1: twenty,"));
  EXPECT_NE(m.find("bad.yaml:5:"), std::string::npos) << m;
  EXPECT_NE(m.find("'species.particle.normal.k1': value 'twenty'"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a number"), std::string::npos) << m;
}

TEST_F(DeckErrors, K1AboveK2Star) {
  const std::string m = error_of(replace(test::small_deck(), "k1: 20,", "k1: 200,"));
  EXPECT_NE(m.find("value '200'"), std::string::npos) << m;
  EXPECT_NE(m.find("k1 <= k2_max"), std::string::npos) << m;
}

TEST_F(DeckErrors, PhiOutsideUnitInterval) {
  const std::string m = error_of(replace(test::small_deck(), "phi: 0.1", "phi: 1.5"));
  EXPECT_NE(m.find("'species.particle.normal.phi': value '1.5'"), std::string::npos) << m;
  EXPECT_NE(m.find("(0, 1)"), std::string::npos) << m;
}

TEST_F(DeckErrors, NegativeStiffness) {
  const std::string m = error_of(replace(test::small_deck(), "kc: 20", "kc: -20"));
  EXPECT_NE(m.find("'species.particle.normal.kc': value '-20'"), std::string::npos) << m;
  EXPECT_NE(m.find(">= 0"), std::string::npos) << m;
}

TEST_F(DeckErrors, TimeStepAboveAFractionOfTheContactDuration) {
  const std::string m = error_of(replace(test::small_deck(), "dt: 1.0e-4", "dt: 1.0e-3"));
  EXPECT_NE(m.find("'run.dt': value '1.0e-3'"), std::string::npos) << m;
  EXPECT_NE(m.find("shortest contact duration"), std::string::npos) << m;
}

// Stage controls of the thesis protocols: a stage may change friction, not the normal
// law; a growth has one target; analyses need walls.
TEST_F(DeckErrors, StageCannotChangeTheNormalLaw) {
  const std::string m = error_of(replace(test::small_deck(), "  - name: compaction\n",
                                         "  - name: compaction\n    species: {particle: {normal: {k1: 10}}}\n"));
  EXPECT_NE(m.find("stages[1].species.particle.normal"), std::string::npos) << m;
  EXPECT_NE(m.find("only sliding, rolling and torsion"), std::string::npos) << m;
}

TEST_F(DeckErrors, GrowthHasOneTarget) {
  const std::string m = error_of(replace(test::small_deck(), "until_volume_fraction: 0.45",
                                         "until_volume_fraction: 0.45, relaxed_pressure: 0.06"));
  EXPECT_NE(m.find("either until_volume_fraction or relaxed_pressure"), std::string::npos) << m;
}

TEST_F(DeckErrors, UnknownAnalysis) {
  const std::string m = error_of(replace(test::small_deck(), "  - name: compaction\n",
                                         "  - name: compaction\n    analysis: shear\n"));
  EXPECT_NE(m.find("'stages[1].analysis': value 'shear'"), std::string::npos) << m;
  EXPECT_NE(m.find("triaxial"), std::string::npos) << m;
}

// A packing read from CSV: columns by name (extra ones ignored); a bad cell is an error
// naming the file, the line and the column.
TEST_F(DeckErrors, ParticlesFromCsv) {
  write("packing.csv", "id,radius_m,x_m,y_m,z_m\n1,0.003,0.01,0.01,0.01\n2,0.003,0.02,0.01,0.01\n");
  std::string deck = replace(test::small_deck(), "generate: {count: 64, radius: {uniform: [0.002, 0.004]}, speed: 0.1, seed: 3}",
                             "particles: packing.csv");
  EXPECT_EQ(load_deck(write("ok.yaml", deck)).system.particles.size(), 2u);
  write("packing.csv", "id,radius_m,x_m,y_m,z_m\n1,0.003,0.01,0.01,0.01\n2,-1,0.02,0.01,0.01\n");
  const std::string m = error_of(deck);
  EXPECT_NE(m.find("packing.csv:3: radius_m = '-1'"), std::string::npos) << m;
}

// Files from Windows: CRLF line ends and a UTF-8 byte-order mark, in the YAML deck and in
// the CSV packing it reads, give the same particles as the Unix files.
TEST_F(DeckErrors, CrlfAndByteOrderMarkAreRead) {
  const auto windows = [](std::string t) {
    std::string out = "\xEF\xBB\xBF";
    for (char c : t) out += c == '\n' ? std::string("\r\n") : std::string(1, c);
    return out;
  };
  const std::string csv = "id,radius_m,x_m,y_m,z_m\n1,0.003,0.01,0.01,0.01\n2,0.003,0.02,0.01,0.01\n";
  const std::string deck = replace(test::small_deck(), "generate: {count: 64, radius: {uniform: [0.002, 0.004]}, speed: 0.1, seed: 3}",
                                   "particles: packing.csv");
  write("packing.csv", csv);
  const Deck unix_deck = load_deck(write("unix.yaml", deck));
  write("packing.csv", windows(csv));
  const Deck d = load_deck(write("windows.yaml", windows(deck)));
  ASSERT_EQ(d.system.particles.size(), 2u);
  EXPECT_EQ(d.system.particles.radius, unix_deck.system.particles.radius);
  EXPECT_EQ(d.system.particles.x, unix_deck.system.particles.x);
  EXPECT_EQ(d.run.dt, unix_deck.run.dt);
}

// Initial velocities from the deck: a CSV packing's velocity and angular-velocity columns
// (SI) start a head-on collision whose restitution is Luding's closed form
// e = sqrt(k1 / k2(delta_max)), delta_max = v sqrt(m_ij / k1) (no adhesion, no damping); a generated
// sample's `velocity` (deck units) moves every particle with it; a partial triple of
// columns is refused naming the file, the line and the columns.
TEST_F(DeckErrors, InitialVelocitiesFromTheDeck) {
  const std::string generate = "generate: {count: 64, radius: {uniform: [0.002, 0.004]}, speed: 0.1, seed: 3}";
  std::string deck = replace(replace(test::small_deck(), generate, "particles: packing.csv"),
                             "kc: 20, phi: 0.1, gamma: 0.001}", "kc: 0, phi: 0.1, gamma: 0}");
  deck = replace(deck, "background_damping: {translation: 0.01, rotation: 0.01}\n", "");
  const double v = 0.05;  // each particle's speed, m/s
  write("packing.csv", "x_m,y_m,z_m,radius_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s\n"
                       "0.014,0.02,0.02,0.003,0.05,0,0,0,0,0\n0.026,0.02,0.02,0.003,-0.05,0,0,0,0,3.5\n");
  Deck d = load_deck(write("collide.yaml", deck));
  System& s = d.system;
  ASSERT_EQ(s.particles.size(), 2u);
  EXPECT_EQ(s.particles.v[0], Vec3(v, 0, 0));
  EXPECT_EQ(s.particles.omega[1], Vec3(0, 0, 3.5));
  const LudingNormalParams& law = s.particle_law.normal;
  const double mij = 0.5 * s.particles.mass[0];
  const double dmax = 2 * v * std::sqrt(mij / law.k1);
  const double dstar = law.delta_star(0.003, 0.003);
  ASSERT_LT(dmax, dstar);
  s.dt = std::numbers::pi * std::sqrt(mij / law.k1) / 2000;
  s.initialize();
  bool touched = false;
  for (int step = 0; step < 100000; ++step) {
    s.advance();
    bool touching = false;
    for (const auto& p : s.pairs()) touching = touching || p.touching;
    if (touched && !touching) break;
    touched = touched || touching;
  }
  const double k2 = law.k1 + (law.k2_max - law.k1) * dmax / dstar;
  const double e = -(s.particles.v[0][0] - s.particles.v[1][0]) / (2 * v);
  EXPECT_NEAR(e / std::sqrt(law.k1 / k2), 1.0, 2e-3);
  EXPECT_LT(e, 0.9) << "a collision in the plastic range, not a near-elastic one";

  // A generated sample given a common velocity, in the deck's units.
  const Deck g = load_deck(write("drift.yaml", replace(test::small_deck(), "speed: 0.1", "speed: 0, velocity: [0, 0, -0.2]")));
  for (const Vec3& vi : g.system.particles.v) EXPECT_EQ(vi, Vec3(0, 0, -0.2 * g.units.to_si(dims::velocity)));

  write("packing.csv", "x_m,y_m,z_m,radius_m,vx_m_s,vz_m_s\n0.014,0.02,0.02,0.003,0.05,0\n");
  const std::string m = error_of(deck);
  EXPECT_NE(m.find("packing.csv:1: the columns vx_m_s,vy_m_s,vz_m_s come together"), std::string::npos) << m;
}

// A CSV packing of 30000 particles on top of each other (a position column written in
// km, say) is refused at its key before any list is built: about 4.5e8 pairs within
// reach, 30000 a particle. The same particles spread on a lattice are read.
TEST_F(DeckErrors, PackingOnTopOfItselfIsRefusedBeforeTheLists) {
  std::ostringstream heap, lattice;
  heap << "x_m,y_m,z_m,radius_m\n";
  lattice << "x_m,y_m,z_m,radius_m\n";
  for (int i = 0; i < 30000; ++i) {
    heap << 0.02 + 1e-9 * (i % 7) << ",0.02,0.02,0.001\n";
    lattice << 0.001 + 0.0021 * (i % 30) << "," << 0.001 + 0.0021 * (i / 30 % 30) << "," << 0.001 + 0.0021 * (i / 900)
            << ",0.001\n";
  }
  const std::string generate = "generate: {count: 64, radius: {uniform: [0.002, 0.004]}, speed: 0.1, seed: 3}";
  const std::string deck = replace(replace(test::small_deck(), generate, "particles: packing.csv"),
                                   "box: [0.04, 0.04, 0.04]", "box: [0.08, 0.08, 0.08]");
  write("packing.csv", heap.str());
  const std::string m = error_of(deck);
  EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("packing.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("'sample.particles'"), std::string::npos) << m;
  EXPECT_NE(m.find("pairs within reach"), std::string::npos) << m;
  write("packing.csv", lattice.str());
  EXPECT_EQ(load_deck(write("lattice.yaml", deck)).system.particles.size(), 30000u);
}

// A key given twice (a block appended at the end of a deck) is refused with both lines,
// not silently shadowed by the first.
TEST_F(DeckErrors, DuplicateKeysAreRefusedWithBothLines) {
  const std::string deck = test::small_deck();
  const int lines = int(std::count(deck.begin(), deck.end(), '\n'));
  const std::string m = error_of(deck + "title: appended\n" + "title: again\n");
  EXPECT_NE(m.find("bad.yaml:" + std::to_string(lines + 2) + ": key 'title' is given twice"), std::string::npos) << m;
  EXPECT_NE(m.find("first at line " + std::to_string(lines + 1)), std::string::npos) << m;
  // And inside a nested map.
  const std::string n = error_of(replace(deck, "  - name: compaction\n", "  - name: compaction\n    name: again\n"));
  EXPECT_NE(n.find("key 'name' is given twice"), std::string::npos) << n;
}

// A box in the wrong units (30 m, or 1e200 m, for 64 particles of a few mm) is refused at
// once, naming the sample and what it fills, instead of sizing a lattice or a neighbour grid
// on it (before: a segfault at ~3 GB, bad_alloc, or an endless lattice search).
TEST_F(DeckErrors, ASampleThatFillsAlmostNothingIsAUnitSlip) {
  for (const std::string box : {"[30, 30, 30]", "[1.0e200, 1.0e200, 1.0e200]"}) {
    const std::string m = error_of(replace(test::small_deck(), "walls: {box: [0.04, 0.04, 0.04]}", "walls: {box: " + box + "}"));
    EXPECT_NE(m.find("sample.generate.count"), std::string::npos) << m;
    EXPECT_NE(m.find("other units"), std::string::npos) << m;
  }
  // A packing read from CSV is taken as given; its neighbour grid is capped (2^24 bins), so
  // two particles 29 m apart in a 30 m box build their lists without the 1.25e11 bins of a
  // reach-sized grid.
  write("far.csv", "x_m,y_m,z_m,radius_m\n0.5,0.5,0.5,0.003\n29.5,29.5,29.5,0.003\n");
  Deck d = load_deck(write("far.yaml", replace(replace(test::small_deck(), "walls: {box: [0.04, 0.04, 0.04]}",
                                                       "walls: {box: [30, 30, 30]}"),
                                               "generate: {count: 64, radius: {uniform: [0.002, 0.004]}, speed: 0.1, seed: 3}",
                                               "particles: far.csv")));
  d.system.initialize();
  EXPECT_EQ(d.system.particles.size(), 2u);
}

// A stage of more than 1e9 steps (a duration of 1e15, or a dt of 1e-20) is refused naming
// the stage and its step count (before: one step and exit 0, or a misleading message).
TEST_F(DeckErrors, AStageOfMoreThanABillionStepsIsRefused) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"duration: 0.4", "duration: 1.0e15"},
                                 {"dt: 1.0e-4", "dt: 1.0e-20"}}) {
    const std::string m = error_of(replace(test::small_deck(), from, to));
    EXPECT_NE(m.find("'run.dt'"), std::string::npos) << m;
    EXPECT_NE(m.find("at most 1e9 steps a stage"), std::string::npos) << m;
  }
}

// Text that is not UTF-8 (a stage name saved in Latin-1) is refused when the deck is read,
// naming the key and showing the bytes, not after the run started (the summary is JSON).
TEST_F(DeckErrors, TextThatIsNotUtf8IsRefused) {
  const std::string m = error_of(replace(test::small_deck(), "  - name: compaction\n", "  - name: compaction_\xE9t\xE9\n"));
  EXPECT_NE(m.find("'stages[1].name'"), std::string::npos) << m;
  EXPECT_NE(m.find("compaction_\\xE9t\\xE9"), std::string::npos) << m;
  EXPECT_NE(m.find("UTF-8"), std::string::npos) << m;
  // Bytes that never start a sequence (0xF5-0xFF), a cut-short one, an overlong one.
  for (const std::string bad : {"\xF8\x88\x80\x80", "\xE2\x82", "\xC0\xAF"})
    EXPECT_NE(error_of(replace(test::small_deck(), "  - name: compaction\n", "  - name: c" + bad + "\n")).find("UTF-8"),
              std::string::npos);
  // UTF-8 itself is fine.
  EXPECT_NO_THROW(load_deck(write("utf8.yaml", replace(test::small_deck(), "  - name: compaction\n",
                                                       "  - name: compaction_\xC3\xA9t\xC3\xA9\n"))));
}

TEST_F(DeckErrors, MalformedYaml) {
  const std::string m = error_of("species: [unclosed\n");
  EXPECT_NE(m.find("bad.yaml:"), std::string::npos) << m;
  EXPECT_NE(m.find("malformed YAML"), std::string::npos) << m;
}

TEST_F(DeckTest, FailedRunLeavesEarlierOutputsUntouched) {
  const std::string good = write("good.yaml", test::small_deck());
  run(good, "out");
  const std::string before = slurp(dir_ / "out" / "summary.json");
  const std::string csv_before = slurp(dir_ / "out" / "timeseries.csv");
  // Valid input, but particles fly through the walls within the first steps.
  const std::string bad = write("bad.yaml", replace(test::small_deck(), "speed: 0.1", "speed: 10000"));
  EXPECT_THROW(run(bad, "out"), Error);
  EXPECT_EQ(slurp(dir_ / "out" / "summary.json"), before);
  EXPECT_EQ(slurp(dir_ / "out" / "timeseries.csv"), csv_before);
}

TEST_F(DeckTest, RunWritesDocumentedOutputs) {
  const nlohmann::json s = run(write("d.yaml", test::small_deck()), "out");
  for (const char* f : {"summary.json", "timeseries.csv", "particles.h5", "particles.xmf", "final.h5"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / f)) << f;
  for (const char* k : {"fe2dem_version", "input", "seed", "elapsed_s", "volume_fraction_final",
                        "stress_bottom_max_Pa", "particle_steps_per_s", "stages"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["stages"].size(), 2u);
  EXPECT_EQ(s["input"]["sample"]["generate"]["count"], 64);
  EXPECT_GT(s["stress_bottom_max_Pa"].get<double>(), 0.0);
  // No staging folder is left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir_ / "out"))
    EXPECT_EQ(e.path().filename().string().rfind(".partial", 0), std::string::npos);
}

}  // namespace
}  // namespace fe2dem

namespace fe2dem {
namespace {
using test::DeckTest;

// In a static packing the volume-averaged (Love-Weber) stress equals the boundary
// tractions: with frictionless walls the mean of the six wall normal stresses is the
// pressure - two independent sums. (With wall friction the tangential wall forces add
// sum f_t . x_c / 3V to the pressure, and the two differ.)
TEST_F(DeckTest, RelaxedPackingWallStressEqualsLoveWeberPressure) {
  const nlohmann::json s = run(write("d.yaml", test::small_deck()), "out", "",
                               {"stages[0].duration=2.5", "species.wall.sliding={mu: 0}"});
  const auto& swelled = s["stages"][0];
  ASSERT_LT(swelled["energy_ratio"].get<double>(), 1e-3);
  const double p = swelled["pressure_Pa"], walls = swelled["mean_wall_stress_Pa"];
  EXPECT_GT(p, 0.0);
  EXPECT_NEAR(walls / p, 1.0, 0.01);
}

}  // namespace
}  // namespace fe2dem

namespace fe2dem {
namespace {
using test::DeckTest;

// A prepared sample (final.h5 of one run) starts another: same particles and contacts. Its
// path, relative, is taken from the deck's folder (as a packing's CSV is); a missing one
// names the key and the path looked at.
TEST_F(DeckTest, PreparedSampleStartsANewRun) {
  const nlohmann::json prep = run(write("prep.yaml", test::small_deck()), "prep");
  std::string deck = test::small_deck();
  const auto b0 = deck.find("boundary:"), b1 = deck.find("stages:");
  deck.replace(b0, b1 - b0,
               "boundary:\n  walls: {}\nsample:\n  from: prep/final.h5\n");  // from the deck's folder
  const nlohmann::json next = run(write("next.yaml", deck), "next");
  std::vector<std::string> header;
  const auto rows = [&](const std::filesystem::path& csv) {
    std::ifstream f(csv);
    std::vector<std::vector<std::string>> out;
    std::string line;
    std::getline(f, line);
    header = split_csv_line(line);
    while (std::getline(f, line)) out.push_back(split_csv_line(line));
    return out;
  };
  const auto a = rows(dir_ / "prep" / "timeseries.csv"), b = rows(dir_ / "next" / "timeseries.csv");
  const auto col = [&](const std::string& name) {
    return static_cast<int>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  // Row 0 of the new run is at time 0 with the previous run's final state: the same
  // coordination and volume fraction, digit for digit; the forces are evaluated afresh
  // with this deck's laws (a test may use other friction than the preparation), so the
  // pressure agrees to the one-step change of the velocity terms.
  EXPECT_EQ(b.front()[0], "0");
  for (const char* c : {"coordination_number", "volume_fraction"})
    EXPECT_EQ(b.front()[col(c)], a.back()[col(c)]) << c;
  const int p = col("pressure_Pa");
  EXPECT_NEAR(std::stod(b.front()[p]) / std::stod(a.back()[p]), 1.0, 1e-4);
  try {
    load_deck(write("missing.yaml", replace(deck, "from: prep/final.h5", "from: nowhere/final.h5")));
    ADD_FAILURE() << "a missing sample file was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'sample.from'"), std::string::npos) << m;
    EXPECT_NE(m.find((dir_ / "nowhere/final.h5").string()), std::string::npos) << m;
  }
  EXPECT_EQ(next["n_particles"].get<int>(), 64);
  // A boundary that does not match the sample is refused.
  std::string wrong = deck;
  wrong.replace(wrong.find("walls: {}"), 9, "periodic: {}");
  EXPECT_THROW(load_deck(write("wrong.yaml", wrong)), Error);
}

}  // namespace
}  // namespace fe2dem

namespace fe2dem {
namespace {
using test::DeckTest;

// An override one past the end of a list appends an entry (a stage here); further is
// refused with the list's length. A periodic run records each stage's engineering shear
// strains from its cell: at the end of a simple-shear stage its gamma, and in the next
// stage the strains since that stage's start. A stage can follow a deformation history
// from a CSV file instead of a target.
TEST_F(DeckTest, PeriodicStagesFollowATargetOrAHistoryAndRecordTheirShear) {
  const std::string deck = write("p.yaml", R"(units: {system: thesis, time_unit: 1.0}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 20, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 20, mu: 0.2, gamma: 0.01}
background_damping: {translation: 0.01, rotation: 0.01}
boundary:
  periodic: {box: [0.04, 0.04, 0.04]}
sample:
  generate: {count: 27, radius: {uniform: [0.002, 0.004]}, speed: 0.01, seed: 3}
stages:
  - name: rest
    duration: 0.01
  - name: shear
    duration: 0.02
    cell: {F: [[1, 0, 0.1], [0, 1, 0], [0, 0, 1]]}
run: {dt: 1.0e-4, record_every: 10}
)");
  EXPECT_THROW(load_deck(deck, {"stages[3]={name: late, duration: 0.01}"}), Error);
  try {
    load_deck(deck, {"stages[3]={name: late, duration: 0.01}"});
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("it has 2"), std::string::npos) << e.what();
  }
  const nlohmann::json s =
      run(deck, "out", "", {"stages[2]={name: stretch, duration: 0.01, cell: {F: [[1, 0, 0], [0, 1, 0.05], [0, 0, 1]]}}"});
  ASSERT_EQ(s["stages"].size(), 3u);
  const CsvTable t = CsvTable::read((dir_ / "out" / "timeseries.csv").string());
  const int st = t.column("stage"), xz = t.column("stage_shear_strain_xz"), yz = t.column("stage_shear_strain_yz");
  double xz_end_of_shear = NAN, yz_end = NAN, xz_end = NAN;
  for (const auto& r : t.rows()) {
    const int stage = std::stoi(t.cell(r, st));
    if (stage == 1) xz_end_of_shear = std::stod(t.cell(r, xz));
    if (stage == 2) xz_end = std::stod(t.cell(r, xz)), yz_end = std::stod(t.cell(r, yz));
  }
  EXPECT_NEAR(xz_end_of_shear, 0.1, 1e-12);
  EXPECT_NEAR(yz_end, 0.05, 1e-12);
  EXPECT_NEAR(xz_end, 0.0, 1e-12);
  // Each stage opens with a row of the state it starts from: the time, volume fraction and
  // stress of the stage before's last row, its own strains zero.
  const int tt = t.column("time_s"), nu = t.column("volume_fraction"), sxz = t.column("stress_xz_Pa");
  int openings = 0;
  for (std::size_t i = 1; i < t.rows().size(); ++i) {
    const auto &a = t.rows()[i - 1], &b = t.rows()[i];
    if (t.cell(a, st) == t.cell(b, st)) continue;
    ++openings;
    for (int c : {tt, nu, sxz}) EXPECT_EQ(t.cell(b, c), t.cell(a, c)) << "row " << i << ", column " << c;
    EXPECT_NEAR(std::stod(t.cell(b, xz)), 0.0, 1e-15) << "row " << i;
    EXPECT_NEAR(std::stod(t.cell(b, yz)), 0.0, 1e-15) << "row " << i;
  }
  EXPECT_EQ(openings, 2);

  // A deformation history from a file (F relative to its first row, which here is a
  // pre-stretch), followed piecewise linearly over the stage: a shear out and back, then a
  // compaction; the shear strain at the middle row and at the end, the height at the end.
  write("path.csv", "# a history\ntime,F11,F12,F13,F21,F22,F23,F31,F32,F33\n"
                    "0,1,0,0,0,1,0,0,0,1.1\n1,1,0,0.11,0,1,0,0,0,1.1\n2,1,0,0,0,1,0,0,0,1.045\n");
  const nlohmann::json h =
      run(deck, "table", "", {"stages[1].cell={F_table: path.csv}", "stages[1].duration=0.02"});
  const CsvTable th = CsvTable::read((dir_ / "table" / "timeseries.csv").string());
  const int tc = th.column("time_s"), hz = th.column("H22_m");
  double t0 = NAN, t1 = NAN, h0 = NAN, gamma_mid = NAN, gamma_end = NAN, h_end = NAN;
  for (const auto& r : th.rows()) {
    if (std::stoi(th.cell(r, st)) == 0) t0 = std::stod(th.cell(r, tc)), h0 = std::stod(th.cell(r, hz));
    if (std::stoi(th.cell(r, st)) != 1) continue;
    const double t = std::stod(th.cell(r, tc));
    if (std::isnan(t1)) t1 = t;
    if (std::abs(t - t0 - 0.01) < 1e-9) gamma_mid = std::stod(th.cell(r, xz));
    gamma_end = std::stod(th.cell(r, xz)), h_end = std::stod(th.cell(r, hz));
  }
  EXPECT_NEAR(gamma_mid, 0.1, 1e-9);  // F13 = 0.11 / 1.1 relative to the first row
  EXPECT_NEAR(gamma_end, 0.0, 1e-12);
  EXPECT_NEAR(h_end / h0, 0.95, 1e-12);
  EXPECT_EQ(h["stages"].size(), 2u);
}

}  // namespace
}  // namespace fe2dem
