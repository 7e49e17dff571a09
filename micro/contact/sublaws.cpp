// SPDX-License-Identifier: MIT
#include "micro/contact/sublaws.h"

#include <sstream>

#include "base/error.h"

namespace fe2dem {

namespace {

void read_luding(InputMap& m, ContactLaw& law) {
  LudingNormalParams& p = law.normal;
  p.k1 = m.number("k1", dims::stiffness, Range::positive());
  p.k2_max = m.number("k2_max", dims::stiffness, Range::positive());
  if (p.k1 > p.k2_max) {
    std::ostringstream os;
    os << "k1 <= k2_max (the plastic loading stiffness cannot exceed the elastic one; k2_max = "
       << p.k2_max / m.units().to_si(dims::stiffness) << ")";
    m.fail("k1", os.str());
  }
  p.kc = m.number("kc", dims::stiffness, Range::non_negative(), 0.0);
  p.gamma = m.number("gamma", dims::viscosity, Range::non_negative(), 0.0);
  p.constant_k2 = m.choice("k2", {"luding", "constant"}, "luding") == "constant";
  if (!p.is_linear() && !p.constant_k2) {
    p.phi = m.number("phi", dims::none, Range::open(0.0, 1.0));
  } else {
    p.phi = m.number("phi", dims::none, Range::open(0.0, 1.0), 0.1);
  }
}

void read_linear(InputMap& m, ContactLaw& law) {
  LudingNormalParams& p = law.normal;
  p.k1 = p.k2_max = m.number("k", dims::stiffness, Range::positive());
  p.gamma = m.number("gamma", dims::viscosity, Range::non_negative(), 0.0);
}

TangentialParams& tangential(ContactSlot slot, ContactLaw& law) {
  return slot == ContactSlot::Sliding ? law.sliding : slot == ContactSlot::Rolling ? law.rolling : law.torsion;
}

// Coulomb-limited spring-dashpot: unset keys keep the values in force (a stage changes
// only what it names).
void read_coulomb(ContactSlot slot, InputMap& m, ContactLaw& law) {
  TangentialParams& p = tangential(slot, law);
  p.k = m.number("k", dims::stiffness, Range::non_negative(), p.k / m.units().to_si(dims::stiffness));
  if (m.has("mu")) {
    p.mu_static = p.mu_dynamic = m.number("mu", dims::none, Range::non_negative());
  } else {
    p.mu_static = m.number("mu_static", dims::none, Range::non_negative(), p.mu_static);
    p.mu_dynamic = m.number("mu_dynamic", dims::none, Range::non_negative(), p.mu_static);
  }
  if (p.mu_dynamic > p.mu_static) m.fail("mu_dynamic", "mu_dynamic <= mu_static (" + std::to_string(p.mu_static) + ")");
  p.gamma = m.number("gamma", dims::viscosity, Range::non_negative(), p.gamma / m.units().to_si(dims::viscosity));
}

void read_maxwell(InputMap& m, ContactLaw& law) {
  law.mastic.k = m.number("k", dims::stiffness, Range::non_negative());
  law.mastic.tau = m.number("tau", dims::time, Range::positive());
}

std::vector<SubLaw> make_registry() {
  // Luding's adhesive elasto-plastic law (k1, k2_max, kc, phi, gamma), the linear
  // spring-dashpot (k, gamma), the Maxwell mastic (k, tau) and, for the three tangential
  // slots, the Coulomb-limited spring-dashpot (k, mu or mu_static/mu_dynamic, gamma).
  std::vector<SubLaw> r = {{ContactSlot::Normal, "luding", read_luding},
                           {ContactSlot::Normal, "linear", read_linear},
                           {ContactSlot::Mastic, "maxwell", read_maxwell}};
  for (const ContactSlot s : {ContactSlot::Sliding, ContactSlot::Rolling, ContactSlot::Torsion})
    r.push_back({s, "coulomb", [s](InputMap& m, ContactLaw& law) { read_coulomb(s, m, law); }});
  return r;
}

}  // namespace

const char* slot_key(ContactSlot slot) {
  switch (slot) {
    case ContactSlot::Normal: return "normal";
    case ContactSlot::Sliding: return "sliding";
    case ContactSlot::Rolling: return "rolling";
    case ContactSlot::Torsion: return "torsion";
    case ContactSlot::Mastic: return "mastic";
  }
  return "?";
}

const std::vector<SubLaw>& sublaw_registry() {
  static const std::vector<SubLaw> r = make_registry();
  return r;
}

void read_sublaw(ContactSlot slot, InputMap& m, ContactLaw& law) {
  std::vector<std::string> names;
  for (const SubLaw& s : sublaw_registry())
    if (s.slot == slot) names.push_back(s.name);
  FE2DEM_ASSERT(!names.empty(), "no sub-law registered for slot " << slot_key(slot));
  const std::string name = m.choice("law", names, names.front());
  for (const SubLaw& s : sublaw_registry())
    if (s.slot == slot && s.name == name) s.read(m, law);
  m.finish();
}

}  // namespace fe2dem
