// SPDX-License-Identifier: MIT
#pragma once
// The forward model of a diagnosis: each measured test becomes a DEM uniaxial compaction
// in a box of the mold's cross-section area and the test's slenderness l0/D, scaled down
// to `settings.box` (a reduced DEM size; docs/diagnose.md). The sample is prepared once
// per test by the model deck's preparation stage (swelling to the stamp pressure) and kept
// in memory; every evaluation copies it and compacts it with the top wall at constant
// speed to the test's largest strain over `loading_time` model time units (then unloads
// it over the test's unloading range when the test has one), with the contact laws a
// CompactionSetup gives. The DEM runs of one evaluation go on several threads; they share
// nothing, so the numbers do not depend on the thread count.
#include <filesystem>
#include <functional>
#include <iosfwd>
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
  int particles(int test) const { return static_cast<int>(prepared_[test].particles.size()); }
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
  std::vector<System> prepared_;
  int threads_ = 1;
};

}  // namespace fe2dem
