// SPDX-License-Identifier: MIT
#pragma once
// The forward model of a diagnosis: each measured test becomes a DEM uniaxial compaction
// in a box of the mold's cross-section area and the test's slenderness l0/D, scaled down
// to `settings.box` (a reduced DEM size; docs/diagnose.md). The sample is prepared once
// per test and kept in memory: swelled to the test's stated initial volume fraction when
// that carries no more than twice the stamp pressure (the deck's first stage, walls fixed),
// else by the model deck's preparation (swelling to the stamp pressure, then its later
// stages: a hold at the stamp pressure), and the report says which (`initial_state`). Every
// evaluation copies it and drives the top wall through the test's own press history -
// its time column when it has one, constant speed otherwise - with the loading taking
// `loading_time` model time units, and the contact laws a CompactionSetup gives. The time
// step is the deck's as a fraction of the shortest contact duration, for the prepared
// (swelled, heavier) samples: one step for every candidate, halved only where a candidate's
// laws or crushed fragments need it. The DEM runs of one evaluation go on several
// threads; they share nothing, so the numbers do not depend on the thread count.
#include <filesystem>
#include <functional>
#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "diagnose/dataset.h"
#include "micro/contact/contact_law.h"
#include "micro/crushing.h"
#include "base/units.h"
#include "micro/system.h"

namespace fe2dem {

/// What a candidate model changes in one test's DEM compaction.
struct CompactionSetup {
  ContactLaw particle_law, wall_law;
  CrushingParams crushing;  ///< off unless a mechanism sets it
};

/// The model's platen stresses at the measured points of one test, Pa, before the
/// stress scale (compression positive).
struct ModelCurve {
  std::vector<double> top, bottom;
  std::vector<double> measured(const MeasuredTest& t) const { return t.measured_at == Platen::Top ? top : bottom; }
  std::vector<double> other(const MeasuredTest& t) const { return t.measured_at == Platen::Top ? bottom : top; }
};

/// A test's press history, s from zero strain: knots of (time, strain, branch), the
/// strain piecewise linear between them, ending a little beyond the last measured point.
struct LoadingSchedule {
  std::vector<double> time, strain;
  std::vector<int> branch;  ///< of the segment that ends at this knot
  double loading_end = 0;   ///< time of the peak (end of loading), s
};

/// How a test's model sample starts.
struct InitialState {
  std::string method;               ///< "volume_fraction" (swelled to nu0) or "stamp_pressure"
  double stated = 0;                ///< the test's nu0
  double fraction = 0, pressure = 0;  ///< the model sample's nu and mean wall pressure (Pa)
  double swelled_fraction = NAN, swelled_pressure = NAN;  ///< the sample swelled to nu0 (NaN: not tried)
  double stamp_pressure = 0;        ///< the deck's preparation target, Pa (0: none)
  /// The pressure a sample at nu0 may carry and still count as the test's loose start:
  /// twice the stamp pressure (1 kPa when the deck has none).
  double allowed() const { return stamp_pressure > 0 ? 2 * stamp_pressure : 1e3; }
};

class ForwardModel {
 public:
  /// Prepares one sample per test with a curve (in memory); progress to `log`.
  ForwardModel(const Dataset& d, std::ostream* log);

  const Dataset& dataset() const { return d_; }
  /// The model deck's laws during a test: its particle and wall laws as written.
  const ContactLaw& deck_particle_law() const { return particle_law_; }
  const ContactLaw& deck_wall_law() const { return wall_law_; }
  const Units& units() const { return units_; }
  /// Model loading duration (s, SI) and the test's own (largest strain / strain rate, s):
  /// their ratio maps physical times (a relaxation time) onto the model's clock.
  double model_loading_time() const { return loading_time_; }
  double physical_loading_time(int test) const;
  /// The press history of a test (its time column, or constant speed).
  static LoadingSchedule schedule(const MeasuredTest& t);
  const InitialState& initial_state(int test) const { return initial_[test]; }
  /// Per test with a curve: whether its model sample starts at the stated nu0.
  std::vector<Finding> initial_state_findings() const;
  int particles(int test) const { return static_cast<int>(prepared_[test].particles.size()); }
  /// The packing seed of the prepared samples (the settings' or the model deck's).
  std::uint64_t packing_seed() const { return packing_seed_; }
  /// Mean particle radius of the prepared samples, m.
  double mean_radius() const { return mean_radius_; }

  /// Runs every test with curves; setup(i) gives test i's laws.
  std::vector<ModelCurve> run(const std::function<CompactionSetup(int)>& setup) const;
  /// One test.
  ModelCurve run_test(int test, const CompactionSetup& setup) const;

 private:
  const Dataset& d_;
  Units units_;
  ContactLaw particle_law_, wall_law_;
  double loading_time_ = 0, mean_radius_ = 0;
  double max_dt_fraction_ = 0.2;                    ///< the deck's limit on dt over the shortest contact duration
  double dt_ = 0, deck_dt_ = 0;                     ///< the compactions' time step and the deck's, s
  std::uint64_t packing_seed_ = 0;
  std::vector<System> prepared_;
  std::vector<InitialState> initial_;
  int threads_ = 1;
};

}  // namespace fe2dem
