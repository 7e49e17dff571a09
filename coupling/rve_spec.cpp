// SPDX-License-Identifier: MIT
#include "coupling/rve_spec.h"

#include <optional>
#include <ostream>

#include "base/error.h"
#include "micro/io/checkpoint.h"
#include "micro/io/deck.h"
#include "micro/run.h"

namespace fe2dem {

RveSpec read_rve_spec(InputMap& m, const std::filesystem::path& deck_dir, double adaptive_strain) {
  RveSpec s;
  s.deck = (deck_dir / m.string("deck")).string();
  if (!std::filesystem::exists(s.deck)) m.fail("deck", "an existing DEM deck (.yaml)");
  if (m.has("set")) s.deck_overrides = m.strings("set");
  if (m.has("sample")) {
    s.sample = (deck_dir / m.string("sample")).string();
    if (!std::filesystem::exists(*s.sample))
      m.fail("sample", "an existing prepared sample (the final.h5 of a periodic `fe2dem dem` run)");
  }
  DemRveSettings& st = *s.settings;
  st.inertial_number = m.number("inertial_number", dims::none, Range::open(0, 1), st.inertial_number);
  st.min_substeps = int(m.integer("min_substeps", 1, 1 << 30, st.min_substeps));
  st.pressure_floor = m.number("pressure_floor", dims::stress, Range::positive(), st.pressure_floor);
  QuasiStaticRule& rule = st.hold;
  rule.stress_floor = st.pressure_floor;
  if (auto h = m.optional_map("hold")) {
    const std::string c = h->choice("criterion", {"stress_window", "unbalanced_force", "energy_ratio"},
                                    criterion_name(rule.criterion));
    rule.criterion = c == "stress_window"      ? QuasiStaticRule::Criterion::StressWindow
                     : c == "unbalanced_force" ? QuasiStaticRule::Criterion::UnbalancedForce
                                               : QuasiStaticRule::Criterion::EnergyRatio;
    rule.tolerance = h->number("tolerance", dims::none, Range::positive(), rule.tolerance);
    rule.window = int(h->integer("window", 1, 1 << 30, rule.window));
    rule.max_steps = h->integer("max_steps", 1, 1LL << 40, rule.max_steps);
    const std::string r = h->choice("relaxation", {"none", "fire"}, relaxation_name(rule.relaxation));
    rule.relaxation = r == "fire" ? QuasiStaticRule::Relaxation::Fire : QuasiStaticRule::Relaxation::None;
    if (auto f = h->optional_map("fire")) {
      FireSettings& fs = rule.fire;
      fs.dt_max_factor = f->number("dt_max", dims::none, Range::at_least(1), fs.dt_max_factor);
      fs.n_min = int(f->integer("n_min", 0, 1 << 20, fs.n_min));
      fs.f_inc = f->number("f_inc", dims::none, Range::at_least(1), fs.f_inc);
      fs.f_dec = f->number("f_dec", dims::none, Range::open(0, 1), fs.f_dec);
      fs.alpha_start = f->number("alpha", dims::none, Range::open(0, 1), fs.alpha_start);
      fs.f_alpha = f->number("f_alpha", dims::none, Range::open(0, 1), fs.f_alpha);
      f->finish();
    }
    st.stress_resolution = h->number("stress_resolution", dims::none, Range::open(0, 1), 0.0);
    h->finish();
  }
  const std::string t = m.choice("tangent", {"condensed", "finite_difference", "affine"}, "condensed");
  st.tangent = t == "condensed"           ? DemRveSettings::Tangent::Condensed
               : t == "finite_difference" ? DemRveSettings::Tangent::FiniteDifference
                                          : DemRveSettings::Tangent::Affine;
  st.fd_step = m.number("fd_step", dims::none, Range::open(0, 0.1), st.fd_step);
  st.regularisation = m.number("regularisation", dims::none, Range::open(0, 1), st.regularisation);
  st.track_work = m.boolean("track_work", st.track_work);
  st.adaptive_strain = adaptive_strain;
  if (auto a = m.optional_map("adaptive")) {
    st.adaptive_strain = a->number("strain", dims::none, Range::non_negative(), st.adaptive_strain);
    st.adaptive_max_skips = int(a->integer("max_skips", 0, 1 << 30, st.adaptive_max_skips));
    a->finish();
  }
  s.variants = int(m.integer("variants", 1, 1000, 1));
  if (s.variants > 1 && s.sample)
    m.fail("variants", "1 with a given `sample` (variants re-seed the deck's generated sample)");
  return s;
}

RveSpec variant_spec(const RveSpec& spec, int k) {
  RveSpec v = spec;
  if (k == 0) return v;
  const Deck d = load_deck(spec.deck, spec.deck_overrides, spec.deck_settings);
  FE2DEM_CHECK(!d.sample_from && d.as_read["sample"].contains("generate"),
               spec.deck << ": RVE variants re-seed sample.generate; this deck does not generate its sample");
  v.deck_settings.sample_seed = d.seed + std::uint64_t(k);
  return v;
}

System prepare_rve_sample(const RveSpec& spec, std::ostream* log, System* as_read) {
  Deck d = load_deck(spec.deck, spec.deck_overrides, spec.deck_settings);
  FE2DEM_CHECK(d.system.cell, spec.deck << ": an RVE sample needs a periodic boundary");
  std::string source = spec.sample ? *spec.sample : spec.deck;
  if (spec.sample) {
    load_sample(*spec.sample, true, d.system);
  } else {
    // The deck's run, kept in memory: its final state is the sample.
    Deck prep = load_deck(spec.deck, spec.deck_overrides, spec.deck_settings);
    if (log) *log << "[rve] preparing the sample: " << spec.deck << std::endl;
    RunOptions opt;
    opt.write_outputs = false;
    run_dem(prep, opt);
    adopt_sample(prep.system, d.system);
    source = "prepared from " + spec.deck;
  }
  if (as_read) *as_read = d.system;
  d.system.initialize();
  if (log)
    *log << "[rve] sample " << source << ": " << d.system.particles.size() << " particles, volume fraction "
         << d.system.volume_fraction() << ", p = " << d.system.boundary_pressure() << " Pa" << std::endl;
  return std::move(d.system);
}

std::vector<System> prepare_rve_samples(const RveSpec& spec, MPI_Comm comm, std::ostream* log,
                                        std::vector<System>* as_read) {
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::vector<System> samples;
  for (int k = 0; k < spec.variants; ++k) {
    const RveSpec vk = variant_spec(spec, k);
    const int owner = k % size;
    std::vector<double> packed;
    std::optional<System> mine;
    std::string error;
    System read;
    if (rank == owner) {
      try {
        mine = prepare_rve_sample(vk, rank == 0 ? log : nullptr, &read);
        pack_system(read, packed);
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    // A failure on the owner reaches every rank (n = -1) instead of leaving them waiting.
    long n = error.empty() ? long(packed.size()) : -1;
    MPI_Bcast(&n, 1, MPI_LONG, owner, comm);
    if (!error.empty()) throw Error(error);
    FE2DEM_CHECK(n >= 0, "RVE sample " << k << " could not be prepared on rank " << owner
                                       << " (its error is in that rank's output)");
    packed.resize(std::size_t(n));
    MPI_Bcast(packed.data(), int(n), MPI_DOUBLE, owner, comm);
    if (!mine) {
      Deck d = load_deck(vk.deck, vk.deck_overrides, vk.deck_settings);
      const double* end = unpack_system(packed.data(), packed.data() + packed.size(), d.system);
      FE2DEM_CHECK(end == packed.data() + packed.size(), "RVE sample " << k << ": packed state mismatch");
      if (as_read) read = d.system;
      d.system.initialize();
      mine = std::move(d.system);
    }
    if (as_read) as_read->push_back(std::move(read));
    samples.push_back(std::move(*mine));
  }
  return samples;
}

}  // namespace fe2dem
