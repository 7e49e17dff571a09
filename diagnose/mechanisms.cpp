// SPDX-License-Identifier: MIT
#include "diagnose/mechanisms.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <sstream>

#include "base/error.h"
#include "micro/contact/mastic.h"

namespace fe2dem {

namespace {

constexpr double kReferenceTemperature = 293.15;  // K, the thesis's lab (20 C)

double stiffness_unit(const ForwardModel& m) { return m.units().to_si(dims::stiffness); }

double median_loading_time(const Dataset& d, const ForwardModel& m) {
  std::vector<double> t;
  for (std::size_t i = 0; i < d.tests.size(); ++i)
    if (!d.tests[i].points.empty()) t.push_back(m.physical_loading_time(static_cast<int>(i)));
  std::sort(t.begin(), t.end());
  return t.empty() ? 1.0 : t[t.size() / 2];
}

// The Maxwell mastic with a physical relaxation time tau (s): on the model's clock the
// test's loading takes model_loading_time instead of its own, so tau is mapped by that
// ratio (the Deborah number tau * strain rate is kept). Its spring equals the plastic
// stiffness k1 (the binder film's instantaneous stiffness; one parameter, tau, sets how
// much of it the test's strain rate engages).
void add_mastic(double tau, int test, const ForwardModel& m, CompactionSetup& s) {
  const double tau_model = tau * m.model_loading_time() / m.physical_loading_time(test);
  for (ContactLaw* law : {&s.particle_law, &s.wall_law}) law->mastic = {s.particle_law.normal.k1, tau_model};
}

// Friction between the sample and the mold wall (Janssen): the wall carries part of the
// load by friction, so the far platen sees less than the loaded one, the more the
// slenderer the sample.
class WallFriction : public Mechanism {
 public:
  std::string name() const override { return "wall_friction"; }
  std::string cause() const override {
    return "friction between the sample and the mold wall (Janssen): the wall carries part of the "
           "load, the bottom platen sees less than the top, the more the taller the sample";
  }
  std::vector<ParamSpec> params(const Dataset&, const ForwardModel&) const override {
    ParamSpec p{"mu_wall", "-", "particle-wall Coulomb friction coefficient", 0.2, 0.01, 1.0, true};
    p.neutral = p.lo;  // 0.01: a smooth wall within the fit's resolution
    return {p};
  }
  std::vector<std::string> covariates() const override {
    return {covariate::slenderness, covariate::platen};
  }
  void apply(const double* v, int, const ForwardModel&, CompactionSetup& s) const override {
    s.wall_law.sliding.mu_static = s.wall_law.sliding.mu_dynamic = v[0];
    if (s.wall_law.sliding.k <= 0) s.wall_law.sliding.k = s.particle_law.sliding.k;
  }
};

// Rate-dependent mastic: a Maxwell binder film in every contact (micro/contact/mastic.h).
class RateMastic : public Mechanism {
 public:
  std::string name() const override { return "rate_mastic"; }
  std::string cause() const override {
    return "rate-dependent (viscoelastic) mastic: a Maxwell binder film in the contacts makes the "
           "stress rise with the strain rate";
  }
  std::vector<ParamSpec> params(const Dataset& d, const ForwardModel& m) const override {
    const double t = median_loading_time(d, m);
    ParamSpec p{"tau", "s", "relaxation time of the mastic (Maxwell, spring = k1)", 0.1 * t, 1e-3 * t, 1e2 * t, true};
    p.neutral = p.lo;  // relaxes within 1e-3 of the loading: no rate effect left
    return {p};
  }
  std::vector<std::string> covariates() const override { return {covariate::rate}; }
  // The temperature shift without its temperature dependence (its relaxation time at the
  // reference temperature).
  std::vector<double> start_from(const Mechanism& other, const std::vector<double>& v) const override {
    if (other.name() != "temperature_shift") return {};
    return {v[0]};
  }
  void apply(const double* v, int test, const ForwardModel& m, CompactionSetup& s) const override {
    add_mastic(v[0], test, m, s);
  }
};

// Binder temperature: the mastic's relaxation time shifts with temperature (Arrhenius
// time-temperature superposition, micro/contact/mastic.h).
class TemperatureShift : public Mechanism {
 public:
  std::string name() const override { return "temperature_shift"; }
  std::string cause() const override {
    return "binder temperature: the mastic's relaxation time follows a time-temperature shift "
           "(Arrhenius), so warmer tests are softer";
  }
  std::vector<ParamSpec> params(const Dataset& d, const ForwardModel& m) const override {
    const double t = median_loading_time(d, m);
    std::vector<ParamSpec> p = {{"tau_ref", "s", "mastic relaxation time at 20 C", 0.1 * t, 1e-3 * t, 1e2 * t, true},
                                {"activation_energy", "J/mol", "Arrhenius activation energy of the binder", 8e4, 0.0, 3e5, false}};
    p[0].neutral = p[0].lo;
    p[1].neutral = 0;
    return p;
  }
  std::vector<std::string> covariates() const override { return {covariate::temperature, covariate::rate}; }
  std::string not_applicable(const Dataset& d) const override {
    std::set<long> temps;
    for (const MeasuredTest& t : d.tests)
      if (!t.points.empty()) temps.insert(std::lround(t.temperature * 10));
    return temps.size() >= 2 ? "" : "every test is at one temperature";
  }
  // The rate-dependent mastic is the limit of no temperature dependence, E_a = 0.
  std::vector<double> start_from(const Mechanism& other, const std::vector<double>& v) const override {
    if (other.name() != "rate_mastic") return {};
    return {v[0], 0.0};
  }
  void apply(const double* v, int test, const ForwardModel& m, CompactionSetup& s) const override {
    const double T = m.dataset().tests[test].temperature;
    add_mastic(v[0] * arrhenius_shift(T, kReferenceTemperature, v[1]), test, m, s);
  }
};

// Particle crushing: stones split above a Weibull strength (micro/crushing.h).
class Crushing : public Mechanism {
 public:
  std::string name() const override { return "crushing"; }
  std::string cause() const override {
    return "particle crushing above a strength (Weibull, size-dependent): broken stones split, the "
           "packing rearranges and the stress grows more slowly above the crushing stress";
  }
  std::vector<ParamSpec> params(const Dataset&, const ForwardModel&) const override {
    ParamSpec p{"strength", "Pa", "characteristic crushing strength sigma_0 = F/d^2 of a mean-sized stone (model stress)",
                3e6, 1e5, 1e8, true};
    p.model_stress = true;
    p.neutral = p.hi;  // the least crushing the fit considers
    return {p};
  }
  std::vector<std::string> covariates() const override { return {covariate::stress}; }
  void apply(const double* v, int, const ForwardModel& m, CompactionSetup& s) const override {
    s.crushing.strength = v[0];
    s.crushing.weibull_modulus = 3;
    s.crushing.reference_radius = m.mean_radius();
    s.crushing.min_radius = 0.25 * m.mean_radius();
    s.crushing.check_every = 50;
  }
};

}  // namespace

const std::vector<std::unique_ptr<Mechanism>>& mechanism_registry() {
  static const std::vector<std::unique_ptr<Mechanism>> r = [] {
    std::vector<std::unique_ptr<Mechanism>> v;
    v.push_back(std::make_unique<WallFriction>());
    v.push_back(std::make_unique<RateMastic>());
    v.push_back(std::make_unique<TemperatureShift>());
    v.push_back(std::make_unique<Crushing>());
    return v;
  }();
  return r;
}

const Mechanism& find_mechanism(const std::string& name) {
  std::ostringstream known;
  for (const auto& m : mechanism_registry()) {
    if (m->name() == name) return *m;
    known << " " << m->name();
  }
  FE2DEM_FAIL("unknown mechanism '" << name << "' (registered:" << known.str() << ")");
}

namespace {

bool any_unloading(const Dataset& d) {
  return std::any_of(d.tests.begin(), d.tests.end(), [](const MeasuredTest& t) { return t.has_unloading; });
}

}  // namespace

std::vector<ParamSpec> baseline_params(const ForwardModel& m) {
  const LudingNormalParams& n = m.deck_particle_law().normal;
  const double u = stiffness_unit(m);
  const double k1 = n.k1 / u;
  const double mu = std::max(0.02, m.deck_particle_law().sliding.mu_static);
  // Loading only: k1 sets the curve's shape through k1/k2* with k2* the model deck's (so
  // k1 < k2*); where the data unload, the unloading stiffness is theirs to set - k2*/k1 is
  // a baseline constant, never a mechanism's stand-in.
  if (!any_unloading(m.dataset())) {
    const double cap = 0.95 * n.k2_max / u;
    return {{"k1", "model stiffness unit", "plastic (loading) stiffness k1 (k2* as in the model deck)", k1, 0.25 * k1,
             std::min(4 * k1, cap), true, false, k1 / 64, cap},
            {"mu", "-", "particle-particle Coulomb friction during the test", mu, 0.01, 1.0, true, false, 1e-3, 2.0}};
  }
  return {{"k1", "model stiffness unit", "plastic (loading) stiffness k1", k1, 0.25 * k1, 4 * k1, true, false, k1 / 64,
           64 * k1},
          {"mu", "-", "particle-particle Coulomb friction during the test", mu, 0.01, 1.0, true, false, 1e-3, 2.0},
          {"k2_over_k1", "-", "unloading (elastic) stiffness over k1, k2*/k1 (Luding)", n.k2_max / n.k1, 1.2, 50.0, true,
           false, 1.01, 500.0}};
}

CompactionSetup baseline_setup(const double* v, const ForwardModel& m) {
  CompactionSetup s{m.deck_particle_law(), m.deck_wall_law(), CrushingParams{}};
  const double k1 = v[0] * stiffness_unit(m);
  const bool unloading = any_unloading(m.dataset());
  for (ContactLaw* law : {&s.particle_law, &s.wall_law}) {
    law->normal.k1 = k1;
    if (unloading) law->normal.k2_max = v[2] * k1;  // else the model deck's k2*
  }
  s.particle_law.sliding.mu_static = s.particle_law.sliding.mu_dynamic = v[1];
  return s;
}

namespace {

// What a test varying one covariate (the other mechanism's held fixed) looks like.
std::string separating_design(const std::string& c) {
  if (c == covariate::rate) return "a test at another press speed with the same sample height (strain rate varied alone)";
  if (c == covariate::slenderness)
    return "a test with another sample height at the same strain rate (press speed scaled with l0)";
  if (c == covariate::platen) return "the force on the opposite platen as well (load cells top and bottom)";
  if (c == covariate::temperature) return "a test at another temperature with the same height and press speed";
  if (c == covariate::branch) return "an unloading branch (the press driven back while the force is recorded)";
  if (c == covariate::stress) return "tests stopped at different peak stresses";
  return "a test varying " + c;
}

// Whether the dataset already has the test separating_design(c) asks for: the force on
// both platens, an unloading branch, or two tests that differ in c alone (strain rate,
// l0/D or temperature, the other two equal).
bool varied_in(const std::string& c, const Dataset& d) {
  const auto key = [](const MeasuredTest& t) {
    return std::array<long, 3>{std::lround(100 * std::log(t.strain_rate)), std::lround(100 * std::log(t.slenderness())),
                               std::lround(10 * t.temperature)};
  };
  const int which = c == covariate::rate ? 0 : c == covariate::slenderness ? 1 : c == covariate::temperature ? 2 : -1;
  for (std::size_t i = 0; i < d.tests.size(); ++i) {
    const MeasuredTest& a = d.tests[i];
    if (a.points.empty()) continue;
    if (c == covariate::platen && a.has_other_platen) return true;
    if (c == covariate::branch && a.has_unloading) return true;
    if (which < 0) continue;
    for (std::size_t j = i + 1; j < d.tests.size(); ++j) {
      if (d.tests[j].points.empty()) continue;
      const auto ka = key(a), kb = key(d.tests[j]);
      bool alone = ka[which] != kb[which];
      for (int k = 0; k < 3; ++k) alone = alone && (k == which || ka[k] == kb[k]);
      if (alone) return true;
    }
  }
  return false;
}

}  // namespace

std::string separating_test(const Mechanism& a, const Mechanism& b, const Dataset& d) {
  const auto ca = a.covariates(), cb = b.covariates();
  std::vector<std::string> only_a, only_b;
  for (const auto& c : ca)
    if (std::find(cb.begin(), cb.end(), c) == cb.end()) only_a.push_back(c);
  for (const auto& c : cb)
    if (std::find(ca.begin(), ca.end(), c) == ca.end()) only_b.push_back(c);
  std::ostringstream os;
  os << "to separate " << a.name() << " from " << b.name() << ": ";
  std::vector<std::string> ways, present;
  const auto add = [&](const std::string& c, const Mechanism& m) {
    (varied_in(c, d) ? present : ways).push_back(separating_design(c) + " (only " + m.name() + " responds to it)");
  };
  for (const auto& c : only_a) add(c, a);
  for (const auto& c : only_b) add(c, b);
  if (ways.empty() && present.empty())
    return os.str() + "no covariate tells them apart; compare their fitted parameters with independent measurements";
  for (std::size_t k = 0; k < ways.size(); ++k) os << (k ? "; or " : "") << ways[k];
  if (!present.empty()) {
    os << (ways.empty() ? "" : ". ") << "The data already have ";
    for (std::size_t k = 0; k < present.size(); ++k) os << (k ? "; and " : "") << present[k];
    os << ", and it does not tell them apart at this noise and model size: a larger model (diagnosis.particles_per_box)"
          " or replicate tests would";
  }
  return os.str();
}

}  // namespace fe2dem
