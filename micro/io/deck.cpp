// SPDX-License-Identifier: MIT
#include "micro/io/deck.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <unordered_map>

#include "base/csv_table.h"
#include "base/error.h"
#include "base/input.h"
#include "base/memory.h"
#include "micro/contact/sublaws.h"
#include "micro/io/checkpoint.h"
#include "micro/neighbour_list.h"
#include "base/output.h"

namespace fe2dem {

namespace {

Units read_units(InputMap& root) {
  Units u;
  auto m = root.optional_map("units");
  if (!m) {
    root.set_units(u);
    return u;
  }
  u.system = m->choice("system", {"SI", "thesis"}, "SI");
  if (u.system == "thesis") {
    // The unit factors themselves are SI numbers.
    u.time_unit = m->number("time_unit", dims::none, Range::positive());
    u.length_unit = m->number("length_unit", dims::none, Range::positive(), 1.0);
    u.mass_unit = m->number("mass_unit", dims::none, Range::positive(), 1.0);
  }
  m->finish();
  root.set_units(u);
  return u;
}

// The sub-laws by slot, each read by the sub-law its `law:` names (micro/contact/sublaws.h).
void read_law(InputMap& m, ContactLaw& law, bool normal_required) {
  if (normal_required || m.has("normal")) {
    auto n = m.map("normal");
    read_sublaw(ContactSlot::Normal, n, law);
  }
  const std::string limit = m.choice("coulomb_limit", {"with_adhesion", "repulsive"},
                                     law.adhesion_in_friction ? "with_adhesion" : "repulsive");
  law.adhesion_in_friction = limit == "with_adhesion";
  for (const ContactSlot slot : {ContactSlot::Sliding, ContactSlot::Rolling, ContactSlot::Torsion, ContactSlot::Mastic})
    if (auto t = m.optional_map(slot_key(slot))) read_sublaw(slot, *t, law);
}

WallMotion read_motion(InputMap& w) {
  WallMotion mo;
  const std::string kind = w.one_of({"fixed", "sinusoid", "velocity", "servo"});
  if (kind == "fixed") {
    w.boolean("fixed", true);
    mo.kind = WallMotion::Kind::Fixed;
  } else if (kind == "sinusoid") {
    auto s = w.map("sinusoid");
    mo.kind = WallMotion::Kind::Sinusoid;
    mo.amplitude = s.number("amplitude", dims::length, Range::any());
    mo.period = s.number("period", dims::time, Range::positive());
    s.finish();
  } else if (kind == "velocity") {
    mo.kind = WallMotion::Kind::Velocity;
    mo.speed = w.number("velocity", dims::velocity);
  } else {
    auto s = w.map("servo");
    mo.kind = WallMotion::Kind::Servo;
    mo.stress = s.number("stress", dims::stress, Range::positive());
    mo.rate = s.number("rate", dims::rate, Range::positive());
    mo.stress_scale = s.number("stress_scale", dims::stress, Range::positive(),
                               mo.stress / w.units().to_si(dims::stress));
    s.finish();
  }
  w.finish();
  return mo;
}

// Per wall; the groups `all` (six walls) and `sides` (the four lateral ones) set several
// at once, and a wall named on its own overrides its group.
std::array<WallMotion, WallBox::n_walls> read_walls(InputMap& m) {
  std::array<WallMotion, WallBox::n_walls> out{};
  if (m.has("all") && m.has("sides")) m.fail_here("give either all or sides, not both");
  if (auto w = m.optional_map("all")) out.fill(read_motion(*w));
  if (auto w = m.optional_map("sides")) {
    const WallMotion mo = read_motion(*w);
    for (int k = 0; k < 4; ++k) out[k] = mo;
  }
  std::array<bool, WallBox::n_walls> seen{};
  for (const char* name : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max", "bottom", "top"}) {
    auto w = m.optional_map(name);
    if (!w) continue;
    const int idx = WallBox::index(name);
    if (seen[idx]) w->fail_here("wall given twice (bottom = z_min, top = z_max)");
    seen[idx] = true;
    out[idx] = read_motion(*w);
  }
  m.finish();
  return out;
}

// A stage's friction changes: sliding/rolling/torsion blocks for the particle and wall
// laws. The normal law cannot change: the contact histories (delta_max) belong to it,
// and the thesis keeps stiffnesses fixed from preparation to test (section 4.2).
void read_stage_species(InputMap& m, ContactLaw& particle, ContactLaw& wall) {
  for (auto [key, law] : {std::pair{"particle", &particle}, std::pair{"wall", &wall}}) {
    auto l = m.optional_map(key);
    if (!l) continue;
    if (l->has("normal"))
      l->fail("normal", "no normal law in a stage (stiffnesses carry the contact histories; "
                        "only sliding, rolling and torsion may change between stages)");
    read_law(*l, *law, false);
    l->finish();
  }
  m.finish();
}

CellControl read_cell(InputMap& m, double duration) {
  CellControl c;
  c.duration = duration;
  if (int(m.has("velocity_gradient")) + int(m.has("F")) + int(m.has("F_table")) > 1)
    m.fail_here("give one of velocity_gradient, F and F_table");
  if (m.has("velocity_gradient")) c.velocity_gradient = m.matrix("velocity_gradient", dims::rate);
  if (m.has("F")) {
    c.target_F = m.matrix("F", dims::none);
    if (c.target_F->determinant() <= 0) m.fail("F", "a deformation gradient with det F > 0");
  }
  if (m.has("F_table")) c.F_table = deformation_history(CsvTable::read(m.readable_file("F_table", "CSV file").string()));
  if (auto s = m.optional_map("stress")) {
    // Components under servo control: Cauchy stress, tension positive (xx, yy, ...).
    const char* names[3][3] = {{"xx", "xy", "xz"}, {"yx", "yy", "yz"}, {"zx", "zy", "zz"}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (auto v = s->optional_number(names[i][j], dims::stress)) {
          c.servo[i][j] = true;
          c.target_stress(i, j) = *v;
        }
    s->finish();
  }
  if (auto p = m.optional_number("pressure", dims::stress, Range::positive())) {
    for (int i = 0; i < 3; ++i) {
      if (c.servo[i][i]) m.fail("pressure", "either pressure or diagonal stress components, not both");
      c.servo[i][i] = true;
      c.target_stress(i, i) = -*p;
    }
  }
  bool any_servo = false;
  double largest = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (c.servo[i][j]) {
        any_servo = true;
        largest = std::max(largest, std::abs(c.target_stress(i, j)));
      }
  if (any_servo) {
    auto s = m.map("servo");
    c.servo_rate = s.number("rate", dims::rate, Range::positive());
    c.stress_scale = s.number("stress_scale", dims::stress, Range::positive(),
                              largest / m.units().to_si(dims::stress));
    if (!(c.stress_scale > 0)) s.fail("stress_scale", "a positive stress (all targets are zero)");
    s.finish();
  }
  m.finish();
  return c;
}

// Uniform double in [0, 1) from 53 random bits (identical on every platform).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void generate_sample(InputMap& g, System& s, std::uint64_t& seed_out) {
  const long long count = g.integer("count", 1, 100000000);
  auto r = g.map("radius");
  const std::vector<double> ab = r.numbers("uniform", 2, dims::length, Range::positive());
  r.finish();
  if (ab[0] > ab[1]) g.fail("radius", "uniform: [a_min, a_max] with a_min <= a_max");
  const double speed = g.number("speed", dims::velocity, Range::non_negative(), 0.0);
  Vec3 drift = Vec3::Zero();
  if (g.has("velocity")) {
    const std::vector<double> v = g.numbers("velocity", 3, dims::velocity);
    drift = Vec3(v[0], v[1], v[2]);
  }
  const std::uint64_t seed = static_cast<std::uint64_t>(g.integer("seed", 0, (1LL << 62), 1));
  g.finish();
  seed_out = seed;

  // Simple cubic lattice filling the box (thesis section 4.2.1): the largest spacing h
  // with n_x n_y n_z >= count sites, n_d = floor(width_d / h), so that a box of any
  // aspect ratio (a tall sample) is filled evenly; n_d is the same on every axis of a cube.
  const Mat3 H = s.cell ? s.cell->H() : Mat3(s.walls->extent().asDiagonal());
  const Vec3 origin = s.cell ? Vec3::Zero() : s.walls->lo();
  const Vec3 widths = s.cell ? s.cell->perpendicular_widths() : s.walls->extent();
  // A sample that fills almost nothing of its box is a unit slip (a box in mm read as m):
  // refused before the lattice, the neighbour grid or the run are sized by it.
  const double mean_a3 = ab[1] > ab[0] ? (std::pow(ab[1], 4) - std::pow(ab[0], 4)) / (4 * (ab[1] - ab[0]))
                                       : std::pow(ab[0], 3);
  const double solid = static_cast<double>(count) * 4.0 / 3.0 * std::numbers::pi * mean_a3 / widths.prod();
  if (!(std::isfinite(widths.prod()) && solid >= 1e-3)) {
    std::ostringstream o;
    o << "a sample that fills at least 0.1 % of its box: " << count << " particles of radius up to " << ab[1]
      << " m fill " << solid << " of the " << widths[0] << " x " << widths[1] << " x " << widths[2]
      << " m box (the box or the radii in other units?)";
    g.fail("count", o.str());
  }
  std::array<long long, 3> sites{1, 1, 1};
  for (double h = std::cbrt(widths.prod() / static_cast<double>(count));; h *= 0.999) {
    for (int d = 0; d < 3; ++d) sites[d] = std::max(1LL, static_cast<long long>(std::floor(widths[d] / h + 1e-9)));
    if (sites[0] * sites[1] * sites[2] >= count) break;
  }
  double spacing = widths[0] / sites[0];
  for (int d = 1; d < 3; ++d) spacing = std::min(spacing, widths[d] / sites[d]);
  if (2.0 * ab[1] >= spacing)
    g.fail("radius", "a_max below half the lattice spacing (" + std::to_string(0.5 * spacing) +
                         " m for " + std::to_string(count) + " particles in this box)");
  std::mt19937_64 rng(seed);
  s.particles = Particles{};
  for (long long n = 0; n < count; ++n) {
    const long long i = n / (sites[1] * sites[2]);
    const long long j = (n / sites[2]) % sites[1];
    const long long k = n % sites[2];
    const Vec3 frac((i + 0.5) / sites[0], (j + 0.5) / sites[1], (k + 0.5) / sites[2]);
    const double a = ab[0] + (ab[1] - ab[0]) * uniform01(rng);
    s.particles.add(origin + H * frac, a, s.density);
    // Isotropic direction, magnitude uniform in [0, speed].
    const double cz = 2.0 * uniform01(rng) - 1.0, phi = 2.0 * std::numbers::pi * uniform01(rng);
    const double sz = std::sqrt(std::max(0.0, 1.0 - cz * cz));
    const double mag = speed * uniform01(rng);
    s.particles.v.back() = drift + mag * Vec3(sz * std::cos(phi), sz * std::sin(phi), cz);
  }
}

// A packing whose particles lie on top of each other (radii or positions in other units,
// a file written twice over) would make the neighbour list quadratic in their number: the
// pairs within contact reach are counted from a binning (linear in the particles) and the
// packing refused, naming the key, when they need more memory than the node has or far
// more partners a particle than any packing has.
void check_pair_count(InputMap& sample, const Particles& P, const std::string& file) {
  const std::size_t n = P.size();
  double a_max = 0;
  for (double a : P.radius) a_max = std::max(a_max, a);
  const double reach = 2.0 * a_max;
  if (!(reach > 0)) return;
  std::unordered_map<std::uint64_t, long long> bins;
  const auto key = [](long long i, long long j, long long k) {
    return (std::uint64_t(i & 0x1fffff) << 42) | (std::uint64_t(j & 0x1fffff) << 21) | std::uint64_t(k & 0x1fffff);
  };
  const auto bin = [&](double x) { return static_cast<long long>(std::clamp(std::floor(x / reach), -1e15, 1e15)); };
  std::vector<std::array<long long, 3>> bin_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    bin_of[i] = {bin(P.x[i][0]), bin(P.x[i][1]), bin(P.x[i][2])};
    ++bins[key(bin_of[i][0], bin_of[i][1], bin_of[i][2])];
  }
  // Candidate pairs: each bin against itself and its 26 neighbours, each pair once.
  double pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto [bx, by, bz] = bin_of[i];
    for (long long ox = -1; ox <= 1; ++ox)
      for (long long oy = -1; oy <= 1; ++oy)
        for (long long oz = -1; oz <= 1; ++oz) {
          const auto it = bins.find(key(bx + ox, by + oy, bz + oz));
          if (it != bins.end()) pairs += double(it->second);
        }
    pairs -= 1;  // itself
  }
  pairs /= 2;
  // The list and its rebuilt copy, with the histories' index.
  const double need = pairs * 3.0 * sizeof(ParticlePair);
  const std::optional<double> avail = available_memory_bytes();
  const double per_particle = 2 * pairs / double(n);
  if ((avail && need > *avail) || per_particle > 1000) {
    std::ostringstream o;
    o << "a packing whose particles do not lie on top of each other: the " << n << " particles of " << file
      << " (radius up to " << a_max << " m) have about " << std::setprecision(3) << pairs << " pairs within reach ("
      << per_particle << " a particle; a packing has tens), which need " << need / 1e9 << " GB";
    if (avail) o << " of the node's " << *avail / 1e9 << " GB available";
    o << " (radii or positions in other units?)";
    sample.fail("particles", o.str());
  }
}

// A packing from a CSV file with the header x_m,y_m,z_m,radius_m (SI, any extra columns
// ignored), relative paths taken from the deck's folder. Particles start at rest unless the
// file has the velocity columns vx_m_s,vy_m_s,vz_m_s and/or the angular-velocity columns
// wx_rad_s,wy_rad_s,wz_rad_s (each triple all or none).
void read_particles_csv(InputMap& sample, System& s) {
  const std::filesystem::path path = sample.readable_file("particles", "CSV file");
  const CsvTable t = CsvTable::read(path.string());
  const int ix[4] = {t.column("x_m"), t.column("y_m"), t.column("z_m"), t.column("radius_m")};
  // An optional triple of columns: the indices, or none when the header has none of them.
  const auto triple = [&](const char* a, const char* b, const char* c) -> std::optional<std::array<int, 3>> {
    const std::array<int, 3> i{t.find_column(a), t.find_column(b), t.find_column(c)};
    const int found = (i[0] >= 0) + (i[1] >= 0) + (i[2] >= 0);
    if (found == 0) return std::nullopt;
    if (found < 3)
      FE2DEM_FAIL(path.string() << ":" << t.header_line() << ": the columns " << a << "," << b << "," << c
                                << " come together (this header has " << found << " of them)");
    return i;
  };
  const auto iv = triple("vx_m_s", "vy_m_s", "vz_m_s");
  const auto iw = triple("wx_rad_s", "wy_rad_s", "wz_rad_s");
  const auto vec = [&](const CsvTable::Row& row, const std::array<int, 3>& i) {
    return Vec3(t.number(row, i[0], -1e300, 1e300), t.number(row, i[1], -1e300, 1e300),
                t.number(row, i[2], -1e300, 1e300));
  };
  s.particles = Particles{};
  for (const CsvTable::Row& row : t.rows()) {
    const double x = t.number(row, ix[0], -1e300, 1e300), y = t.number(row, ix[1], -1e300, 1e300),
                 z = t.number(row, ix[2], -1e300, 1e300), a = t.number(row, ix[3], 0, 1e300);
    s.particles.add(Vec3(x, y, z), a, s.density);
    if (iv) s.particles.v.back() = vec(row, *iv);
    if (iw) s.particles.omega.back() = vec(row, *iw);
  }
  if (s.particles.size() == 0) sample.fail("particles", "a CSV file with at least one particle");
  check_pair_count(sample, s.particles, path.string());
}

}  // namespace

Deck load_deck(const std::string& file, const std::vector<std::string>& overrides, const DeckSettings& settings) {
  std::vector<InputOverride> typed;
  if (settings.wall_box) {
    YAML::Node box(YAML::NodeType::Sequence);
    for (int d = 0; d < 3; ++d) box.push_back((*settings.wall_box)[d]);
    typed.push_back({"boundary.walls.box", box});
  }
  if (settings.sample_count) typed.push_back({"sample.generate.count", YAML::Node(*settings.sample_count)});
  if (settings.sample_seed) typed.push_back({"sample.generate.seed", YAML::Node(*settings.sample_seed)});
  InputMap root = InputMap::load(file, overrides, typed);
  Deck d;
  d.file = file;
  d.units = read_units(root);
  System& s = d.system;

  // Species: the particle law, and the wall law (defaults to the particle law).
  {
    auto species = root.map("species");
    auto p = species.map("particle");
    s.density = p.number("density", dims::density, Range::positive());
    read_law(p, s.particle_law, true);
    p.finish();
    s.wall_law = s.particle_law;
    if (auto w = species.optional_map("wall")) {
      const std::string base = w->choice("same_as", {"particle"}, "particle");
      (void)base;
      read_law(*w, s.wall_law, false);
      w->finish();
    }
    species.finish();
  }
  if (auto b = root.optional_map("background_damping")) {
    s.gamma_b = b->number("translation", dims::viscosity, Range::non_negative(), 0.0);
    s.gamma_br = b->number("rotation", dims::viscosity, Range::non_negative(), 0.0);
    b->finish();
  }
  if (root.has("gravity")) {
    const auto g = root.numbers("gravity", 3, dims::acceleration);
    s.gravity = Vec3(g[0], g[1], g[2]);
  }

  // Sample source first: a sample read from a file brings its own boundary geometry.
  auto sample = root.map("sample");
  const std::string source = sample.one_of({"generate", "from", "particles"});
  auto boundary = root.map("boundary");
  const std::string kind = boundary.one_of({"walls", "periodic"});
  auto bmap = boundary.map(kind);
  if (source == "from") {
    d.sample_from = sample.readable_file("from", "sample file").string();
    if (bmap.has("box") || bmap.has("H"))
      bmap.fail_here("the geometry comes from the sample file '" + *d.sample_from +
                     "'; remove box/H here");
    load_sample(*d.sample_from, kind == "periodic", s);
  } else {
    if (kind == "walls") {
      const auto box = bmap.numbers("box", 3, dims::length, Range::positive());
      s.walls = WallBox(Vec3::Zero(), Vec3(box[0], box[1], box[2]));
    } else {
      Mat3 H;
      if (bmap.has("H")) {
        H = bmap.matrix("H", dims::length);
        if (H.determinant() <= 0) bmap.fail("H", "cell vectors (columns) with det H > 0");
      } else {
        const auto box = bmap.numbers("box", 3, dims::length, Range::positive());
        H = Vec3(box[0], box[1], box[2]).asDiagonal();
      }
      s.cell = PeriodicCell(H);
    }
    if (source == "generate") {
      auto g = sample.map("generate");
      generate_sample(g, s, d.seed);
    } else {
      read_particles_csv(sample, s);
    }
  }
  bmap.finish();
  boundary.finish();
  sample.finish();

  for (InputMap& st : root.map_list("stages")) {
    StageSpec spec;
    spec.name = st.string("name", "stage" + std::to_string(d.stages.size()));
    spec.duration = st.number("duration", dims::time, Range::positive());
    if (auto g = st.optional_map("growth")) {
      spec.growth.rate = g->number("rate", dims::rate, Range::any());
      spec.growth.until_volume_fraction =
          g->optional_number("until_volume_fraction", dims::none, Range::open(0, 1));
      spec.relaxed_pressure = g->optional_number("relaxed_pressure", dims::stress, Range::positive());
      if (spec.growth.until_volume_fraction && spec.relaxed_pressure)
        g->fail_here("give either until_volume_fraction or relaxed_pressure, not both");
      if (spec.relaxed_pressure) {
        spec.pressure_tolerance = g->number("tolerance", dims::none, Range::open(0, 1), 0.02);
        spec.search_from = g->number("search_from", dims::none, Range::open(0, 0.74), 0.4);
        spec.search_step = g->number("search_step", dims::none, Range::open(0, 0.5), 0.02);
      }
      if ((spec.growth.until_volume_fraction || spec.relaxed_pressure) && !(spec.growth.rate > 0))
        g->fail("rate", "a positive growth rate (the target stops a growing sample)");
      g->finish();
    }
    spec.particle_law = s.particle_law;
    spec.wall_law = s.wall_law;
    if (auto sp = st.optional_map("species"))
      read_stage_species(*sp, spec.particle_law, spec.wall_law);
    spec.gamma_b = s.gamma_b;
    spec.gamma_br = s.gamma_br;
    if (auto b = st.optional_map("background_damping")) {
      const double unit = d.units.to_si(dims::viscosity);
      spec.gamma_b = b->number("translation", dims::viscosity, Range::non_negative(), s.gamma_b / unit);
      spec.gamma_br = b->number("rotation", dims::viscosity, Range::non_negative(), s.gamma_br / unit);
      b->finish();
    }
    if (auto c = st.optional_map("crushing")) {
      CrushingParams& cp = spec.crushing;
      cp.strength = c->number("strength", dims::stress, Range::positive());
      cp.weibull_modulus = c->number("weibull_modulus", dims::none, Range::positive(), cp.weibull_modulus);
      cp.reference_radius = c->number("reference_radius", dims::length, Range::positive());
      cp.min_radius = c->number("min_radius", dims::length, Range::non_negative(), 0.0);
      cp.check_every = static_cast<int>(c->integer("check_every", 1, 1000000, cp.check_every));
      cp.seed = static_cast<std::uint64_t>(c->integer("seed", 0, (1LL << 62), 1));
      c->finish();
    }
    spec.analysis = st.choice("analysis", {"none", "compaction", "hydrostatic", "triaxial"}, "none");
    if (spec.analysis == "none") spec.analysis.clear();
    if (!spec.analysis.empty() && spec.analysis != "hydrostatic" && !s.walls)
      st.fail("analysis", "none or hydrostatic for a periodic cell (compaction and triaxial read wall stresses)");
    if (spec.analysis == "hydrostatic")
      spec.hardening_points = static_cast<int>(st.integer("hardening_points", 2, 1000, 11));
    if (auto w = st.optional_map("walls")) {
      if (!s.walls) w->fail_here("wall motions given for a periodic cell");
      spec.walls = read_walls(*w);
    }
    if (auto c = st.optional_map("cell")) {
      if (!s.cell) c->fail_here("cell control given for a wall box");
      spec.cell = read_cell(*c, spec.duration);
    }
    st.finish();
    d.stages.push_back(std::move(spec));
  }
  // Run controls.
  {
    auto r = root.map("run");
    s.dt = r.number("dt", dims::time, Range::positive());
    d.run.dt = s.dt;
    d.run.record_every = r.integer("record_every", 1, 1LL << 40, 100);
    d.run.snapshot_every = r.integer("snapshot_every", 0, 1LL << 40, 0);
    d.run.checkpoint_every = r.integer("checkpoint_every", 0, 1LL << 40, 0);
    d.run.max_dt_fraction = r.number("max_dt_fraction", dims::none, Range{0, 1, true, false}, 0.2);
    d.run.contact_scatter = r.boolean("contact_scatter", false);
    d.run.progress_interval_s = r.number("progress_interval", dims::none, Range::positive(), 5.0);
    if (auto sc = r.optional_map("solid")) {
      d.run.solid_energy_ratio = sc->number("energy_ratio_below", dims::none, Range::positive(), 1e-2);
      d.run.solid_coordination = sc->number("coordination_above", dims::none, Range::non_negative(), 3.0);
      sc->finish();
    }
    double a_mean = 0;
    for (double a : s.particles.radius) a_mean += a;
    a_mean /= static_cast<double>(s.particles.size());
    s.skin = r.number("skin", dims::length, Range::positive(), 0.4 * a_mean / d.units.to_si(dims::length));
    // The stiffest law of any stage (stages may change the tangential springs).
    double tc = s.shortest_contact_duration();
    const ContactLaw deck_particle = s.particle_law, deck_wall = s.wall_law;
    for (const StageSpec& st : d.stages) {
      s.particle_law = st.particle_law;
      s.wall_law = st.wall_law;
      tc = std::min(tc, s.shortest_contact_duration());
    }
    s.particle_law = deck_particle;
    s.wall_law = deck_wall;
    if (s.dt > d.run.max_dt_fraction * tc) {
      std::ostringstream os;
      os << "dt <= " << d.run.max_dt_fraction << " x the shortest contact duration, "
         << d.run.max_dt_fraction * tc / d.units.to_si(dims::time)
         << " (contact duration " << tc / d.units.to_si(dims::time)
         << " in input units, for the stiffest law and the lightest particle, "
         << *std::min_element(s.particles.mass.begin(), s.particles.mass.end()) << " kg)";
      r.fail("dt", os.str());
    }
    // A stage of more than 1e9 steps (days on this kind of machine) is a unit slip or a typo
    // (a duration of 1e15, a dt of 1e-20), not a run.
    for (const StageSpec& st : d.stages)
      if (st.duration / s.dt > 1e9) {
        std::ostringstream os;
        os << "at most 1e9 steps a stage: stage '" << st.name << "' (duration "
           << st.duration / d.units.to_si(dims::time) << ") takes " << st.duration / s.dt << " steps of this dt";
        r.fail("dt", os.str());
      }
    r.finish();
  }

  root.finish();
  d.as_read = root.echo();
  return d;
}

}  // namespace fe2dem
