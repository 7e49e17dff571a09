// SPDX-License-Identifier: MIT
#include "lab/mix_design.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "base/error.h"
#include "base/csv_table.h"
#include "base/input.h"

namespace fe2dem {

namespace {

constexpr double kPi = std::numbers::pi;

double sphere_radius(double volume) { return std::cbrt(3.0 * volume / (4.0 * kPi)); }

bool is_stone(const MixRecipe& r, const MixComponent& c) {
  return c.role == "aggregate" && c.sieve_min && *c.sieve_min >= r.stone_min_size * (1 - 1e-12);
}

// Mean of d^3 for diameters uniform in [d1, d2].
double mean_cube(double d1, double d2) {
  if (d2 - d1 < 1e-15) return d1 * d1 * d1;
  return (std::pow(d2, 4) - std::pow(d1, 4)) / (4.0 * (d2 - d1));
}

// The rounding interval of a printed value with `decimals` decimals (with a hair of slack
// so that a value exactly on the boundary counts as inside).
double half_unit(int decimals) { return 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9); }

std::string fmt(double v, int prec = 5) {
  std::ostringstream os;
  os.precision(prec);
  os << v;
  return os.str();
}

}  // namespace

MixRecipe read_recipe(const std::string& file) {
  InputMap root = InputMap::load(file);
  MixRecipe r;
  r.file = file;
  r.name = root.string("name");
  r.source = root.string("source", "");
  r.stone_min_size = root.number("stone_min_size", dims::length, Range::positive(), 2e-3);
  if (root.has("particle_count")) r.particle_count = root.integer("particle_count", 1, 1LL << 40);
  r.printed_total_mass = root.optional_number("printed_total_mass", dims::mass, Range::positive());
  {
    auto m = root.map("mold");
    r.mold_diameter = m.number("diameter", dims::length, Range::positive());
    r.stamp_mass = m.number("stamp_mass", dims::mass, Range::non_negative(), 0.0);
    r.gravity = m.number("gravity", dims::acceleration, Range::positive(), 9.81);
    m.finish();
  }
  if (auto p = root.optional_map("press")) {
    r.press_speed = p->optional_number("speed", dims::velocity, Range::positive());
    r.sample_height = p->optional_number("sample_height", dims::length, Range::positive());
    p->finish();
  }
  for (InputMap& c : root.map_list("components")) {
    MixComponent mc;
    mc.name = c.string("name");
    mc.role = c.choice("role", {"binder", "filler", "aggregate"}, "aggregate");
    mc.mass = c.number("mass", dims::mass, Range::non_negative());
    mc.density = c.number("density", dims::density, Range::positive());
    const bool sieve = c.has("sieve");
    if (sieve) {
      if (mc.role != "aggregate") c.fail("sieve", "a sieve class only for role: aggregate");
      const auto s = c.numbers("sieve", 2, dims::length, Range::non_negative());
      if (s[0] > s[1]) c.fail("sieve", "[d_min, d_max] with d_min <= d_max");
      mc.sieve_min = s[0];
      mc.sieve_max = s[1];
    }
    if (c.has("density_references"))
      for (InputMap& ref : c.map_list("density_references")) {
        mc.density_references.push_back(
            {ref.string("source"), ref.number("density", dims::density, Range::positive())});
        ref.finish();
      }
    // Unknown keys first: a misspelt role or sieve is named as such, not as a missing sieve.
    c.finish();
    if (!sieve && mc.role == "aggregate")
      c.fail("sieve", "the size class [d_min, d_max] (m) of an aggregate component");
    r.components.push_back(std::move(mc));
  }
  root.finish();
  FE2DEM_CHECK(!r.components.empty(), file << ": components: expected at least one component");
  return r;
}

MixDesign design_mix(const MixRecipe& r) {
  MixDesign d;
  for (const MixComponent& c : r.components) {
    d.total_mass += c.mass;
    d.solid_volume += c.mass / c.density;
    if (is_stone(r, c)) {
      d.stone_volume += c.mass / c.density;
      const double per_stone = c.density * kPi / 6.0 * mean_cube(*c.sieve_min, *c.sieve_max);
      d.classes.push_back({c.name, c.mass, c.mass / per_stone});
      d.particle_count_estimate += d.classes.back().count;
    } else {
      d.mastic_volume += c.mass / c.density;
    }
  }
  FE2DEM_CHECK(d.stone_volume > 0, r.file << ": no aggregate at or above the stone size "
                                          << r.stone_min_size << " m: no DEM particles");
  d.rho_solid = d.total_mass / d.solid_volume;
  d.particle_count = r.particle_count ? *r.particle_count : std::llround(d.particle_count_estimate);
  const double n = static_cast<double>(d.particle_count);
  d.stone_radius = sphere_radius(d.stone_volume / n);
  d.particle_radius = sphere_radius((d.stone_volume + d.mastic_volume) / n);
  d.delta_star = d.particle_radius - d.stone_radius;
  d.phi = d.delta_star / d.particle_radius;
  d.mold_area = kPi * r.mold_diameter * r.mold_diameter / 4.0;
  d.p_ref = (r.stamp_mass + d.total_mass) * r.gravity / d.mold_area;
  if (r.press_speed && r.sample_height) d.strain_rate = *r.press_speed / *r.sample_height;
  if (r.printed_total_mass) {
    const double rel = d.total_mass / *r.printed_total_mass - 1.0;
    if (std::abs(rel) > 5e-3)
      d.findings.push_back("the components sum to " + fmt(d.total_mass * 1e3, 6) +
                           " g, the source prints a total of " +
                           fmt(*r.printed_total_mass * 1e3, 6) + " g (" + fmt(100 * rel, 3) +
                           " %); every value here uses the components' masses");
  }
  return d;
}

std::vector<PrintedMixRow> read_mix_table(const std::string& file) {
  const CsvTable t = CsvTable::read(file);
  const int im = t.column("mixture"), ir = t.column("rho_solid_kg_m3"), ip = t.column("phi");
  std::vector<PrintedMixRow> rows;
  for (const CsvTable::Row& r : t.rows()) {
    PrintedMixRow row;
    row.mixture = t.cell(r, im);
    row.rho_solid = t.number(r, ir, 0, 1e5);
    row.phi = t.number(r, ip, 0, 1);
    row.rho_decimals = printed_decimals(t.cell(r, ir));
    row.phi_decimals = printed_decimals(t.cell(r, ip));
    rows.push_back(row);
  }
  return rows;
}

MixTableCheck check_mix_row(const MixRecipe& r, const PrintedMixRow& printed) {
  const MixDesign d = design_mix(r);
  MixTableCheck c;
  c.mixture = printed.mixture;
  c.rho_printed = printed.rho_solid;
  c.phi_printed = printed.phi;
  c.rho_computed = d.rho_solid;
  c.phi_computed = d.phi;
  const double drho = half_unit(printed.rho_decimals), dphi = half_unit(printed.phi_decimals);
  c.rho_consistent = std::abs(d.rho_solid - printed.rho_solid) <= drho;
  c.phi_consistent = std::abs(d.phi - printed.phi) <= dphi;
  if (c.rho_consistent && c.phi_consistent) return c;

  // Which single component density reproduces each printed value? With x = m_c / rho_c
  // the volume of component c and V_o, Va_o, Vm_o the volumes of everything else:
  //   rho_solid = M / (V_o + x)                        (mass unchanged)
  //   (1 - phi)^3 = V_a / (V_a + V_m)                  (eqs. 3-4; phi does not depend on N)
  // each printed value's rounding interval gives an interval of x.
  const auto to_density = [](double mass, double x_lo, double x_hi) -> std::optional<std::array<double, 2>> {
    x_lo = std::max(x_lo, 0.0);
    if (!(x_hi > x_lo)) return std::nullopt;
    return std::array<double, 2>{mass / x_hi, mass / x_lo};
  };
  for (const MixComponent& comp : r.components) {
    if (comp.mass <= 0) continue;
    const double x0 = comp.mass / comp.density;
    const double v_o = d.solid_volume - x0;
    const double r_lo = std::pow(1 - (printed.phi + dphi), 3), r_hi = std::pow(1 - (printed.phi - dphi), 3);
    double p_lo, p_hi;
    if (is_stone(r, comp)) {
      const double va_o = d.stone_volume - x0;
      p_lo = r_lo * d.mastic_volume / (1 - r_lo) - va_o;
      p_hi = r_hi * d.mastic_volume / (1 - r_hi) - va_o;
    } else {
      const double vm_o = d.mastic_volume - x0;
      p_lo = d.stone_volume * (1 - r_hi) / r_hi - vm_o;
      p_hi = d.stone_volume * (1 - r_lo) / r_lo - vm_o;
    }
    DensityExplanation e;
    e.component = comp.name;
    e.printed_density = comp.density;
    e.rho_interval = to_density(comp.mass, d.total_mass / (printed.rho_solid + drho) - v_o,
                                d.total_mass / (printed.rho_solid - drho) - v_o);
    e.phi_interval = to_density(comp.mass, p_lo, p_hi);
    e.explains_both = e.rho_interval && e.phi_interval &&
                      std::max((*e.rho_interval)[0], (*e.phi_interval)[0]) <
                          std::min((*e.rho_interval)[1], (*e.phi_interval)[1]);
    c.explanations.push_back(e);
    for (const DensityReference& ref : comp.density_references) {
      MixRecipe alt = r;
      for (MixComponent& ac : alt.components)
        if (ac.name == comp.name) ac.density = ref.value;
      const MixDesign da = design_mix(alt);
      c.substitutions.push_back({comp.name, ref.source, comp.density, ref.value, da.rho_solid, da.phi,
                                 std::abs(da.rho_solid - printed.rho_solid) <= drho,
                                 std::abs(da.phi - printed.phi) <= dphi});
    }
  }
  const auto score = [&](const ReferenceSubstitution& s) {
    return int(s.rho_consistent) + int(s.phi_consistent);
  };
  const auto residual = [&](const ReferenceSubstitution& s) {
    return std::abs(s.rho_solid - printed.rho_solid) / drho + std::abs(s.phi - printed.phi) / dphi;
  };
  std::stable_sort(c.substitutions.begin(), c.substitutions.end(),
                   [&](const ReferenceSubstitution& a, const ReferenceSubstitution& b) {
                     if (score(a) != score(b)) return score(a) > score(b);
                     return residual(a) < residual(b);
                   });
  const auto interval = [](const std::optional<std::array<double, 2>>& i) {
    return i ? "[" + fmt((*i)[0]) + ", " + fmt((*i)[1]) + "]" : std::string("(none)");
  };
  std::ostringstream os;
  os << "printed rho_solid = " << printed.rho_solid << " kg/m^3 and phi = " << printed.phi
     << "; the recipe (" << r.file << ") gives " << fmt(d.rho_solid, 6) << " kg/m^3 and "
     << fmt(d.phi, 4) << ". ";
  if (!c.substitutions.empty() && score(c.substitutions.front()) > 0) {
    const ReferenceSubstitution& s = c.substitutions.front();
    os << "With the " << s.component << " density " << fmt(s.density) << " kg/m^3 of " << s.source
       << " instead of the " << fmt(s.printed_density) << " printed, rho_solid = "
       << fmt(s.rho_solid, 6) << " (" << (s.rho_consistent ? "reproduced" : "not reproduced")
       << ") and phi = " << fmt(s.phi, 4) << " (" << (s.phi_consistent ? "reproduced" : "not reproduced") << ")";
    if (s.rho_consistent && s.phi_consistent) {
      os << ": the table was computed with that density.";
    } else {
      const bool rho_left = !s.rho_consistent;
      const double off = rho_left ? s.rho_solid - printed.rho_solid : s.phi - printed.phi;
      for (const DensityExplanation& e : c.explanations)
        if (e.component == s.component)
          os << "; the printed " << (rho_left ? "rho_solid" : "phi") << " would need a " << e.component
             << " density in " << interval(rho_left ? e.rho_interval : e.phi_interval)
             << " kg/m^3, which does not give the other value: with the confirmed density it is off by "
             << fmt(off, 3) << " (" << fmt(100 * off / (rho_left ? printed.rho_solid : printed.phi), 2)
             << " %), beyond its rounding - a slip in the table's own arithmetic or rounding.";
    }
  } else {
    bool any = false;
    for (const DensityExplanation& e : c.explanations)
      if (e.explains_both) {
        os << (any ? "; " : "Both printed values would follow from a ") << e.component
           << " density in " << interval(e.rho_interval) << " and " << interval(e.phi_interval)
           << " kg/m^3 (printed " << fmt(e.printed_density) << ")";
        any = true;
      }
    os << (any ? ", but no reference value confirms it." : "No single component density reproduces both printed values.");
  }
  c.explanation = os.str();
  return c;
}

}  // namespace fe2dem
