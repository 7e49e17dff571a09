// SPDX-License-Identifier: MIT
#include "micro/io/checkpoint.h"

#include <filesystem>

#include "base/error.h"
#include "base/hdf5_file.h"

namespace fe2dem {

namespace {

// 3: contact records packed by sub-law (ContactRecord::pack).
constexpr const char* kFormat = "fe2dem-dem-checkpoint-3";

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int d = 0; d < 3; ++d) out[3 * i + d] = v[i][d];
  return out;
}
std::vector<Vec3> unflat(const std::vector<double>& f) {
  std::vector<Vec3> v(f.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = Vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
  return v;
}
std::vector<double> flat(const Mat3& m) {
  std::vector<double> out(9);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[3 * i + j] = m(i, j);
  return out;
}
Mat3 unflat_mat(const std::vector<double>& f) {
  FE2DEM_CHECK(f.size() == 9, "expected a 3x3 matrix, found " << f.size() << " values");
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = f[3 * i + j];
  return m;
}

// Contact records as rows of ContactRecord::packed_size doubles (ContactRecord::pack).
constexpr std::size_t kHistCols = ContactRecord::packed_size;

void write_state(H5Group& g, const System& s) {
  const Particles& P = s.particles;
  g.write_string("format", kFormat);
  g.write_scalar("time", s.time);
  g.write_scalar("step", static_cast<std::int64_t>(s.step));
  g.write_scalar("growing", static_cast<std::int64_t>(s.growing));
  g.write_scalar("n_rebuilds", s.n_rebuilds());

  auto p = g.create_group("particles");
  p.write("position", flat(P.x), 3);
  p.write("velocity", flat(P.v), 3);
  p.write("angular_velocity", flat(P.omega), 3);
  p.write("force", flat(P.f), 3);
  p.write("torque", flat(P.torque), 3);
  p.write("radius", P.radius);
  p.write("mass", P.mass);
  p.write("inertia", P.inertia);
  std::vector<std::int64_t> img(3 * P.size());
  for (std::size_t i = 0; i < P.size(); ++i)
    for (int d = 0; d < 3; ++d) img[3 * i + d] = P.image[i][d];
  p.write("image", img, 3);

  if (s.walls) {
    auto w = g.create_group("walls");
    std::vector<double> pos, start, vel, force;
    for (int k = 0; k < WallBox::n_walls; ++k) {
      const Wall& wl = s.walls->wall(k);
      pos.push_back(wl.position);
      start.push_back(wl.stage_start_position);
      vel.push_back(wl.velocity);
      for (int d = 0; d < 3; ++d) force.push_back(wl.force[d]);
    }
    w.write("position", pos);
    w.write("stage_start_position", start);
    w.write("velocity", vel);
    w.write("force", force, 3);
    w.write_scalar("stage_t0", s.walls->stage_t0());
  }
  if (s.cell) {
    auto c = g.create_group("cell");
    c.write("H", flat(s.cell->H()), 3);
    c.write("L", flat(s.cell->L()), 3);
    c.write("H_stage", flat(s.cell->H_stage()), 3);
    c.write_scalar("stage_t0", s.cell->stage_t0());
  }

  auto l = g.create_group("lists");
  const auto& pairs = s.pairs();
  std::vector<std::int64_t> idx;
  std::vector<double> hist(pairs.size() * kHistCols);
  idx.reserve(pairs.size() * 6);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const ParticlePair& pr = pairs[k];
    for (std::int64_t v : {std::int64_t(pr.i), std::int64_t(pr.j), std::int64_t(pr.shift[0]),
                           std::int64_t(pr.shift[1]), std::int64_t(pr.shift[2]),
                           std::int64_t(pr.touching)})
      idx.push_back(v);
    pr.pack(&hist[k * kHistCols]);
  }
  l.write("pairs", idx, 6);
  l.write("pair_history", hist, kHistCols);
  const auto& wpairs = s.wall_pairs();
  std::vector<std::int64_t> widx;
  std::vector<double> whist(wpairs.size() * kHistCols);
  for (std::size_t k = 0; k < wpairs.size(); ++k) {
    const WallPair& pr = wpairs[k];
    for (std::int64_t v : {std::int64_t(pr.i), std::int64_t(pr.wall), std::int64_t(pr.touching)})
      widx.push_back(v);
    pr.pack(&whist[k * kHistCols]);
  }
  l.write("wall_pairs", widx, 3);
  l.write("wall_pair_history", whist, kHistCols);
  const System::ListState& ref = s.list_state();
  l.write("x_ref", flat(ref.x_ref), 3);
  l.write("a_ref", ref.a_ref);
  l.write("H_ref", flat(ref.H_ref), 3);
  l.write("wall_ref", std::vector<double>(ref.wall_ref.begin(), ref.wall_ref.end()));
}

// The exact saved state: particles, boundary with its stage data, lists, clock.
void read_state(const H5Group& g, System& s) {
  const std::string format = g.read_string("format");
  FE2DEM_CHECK(format == kFormat, "unsupported checkpoint format '"
                                      << format << "' (expected " << kFormat
                                      << "; a file of an earlier version: run the deck that wrote it again)");
  Particles& P = s.particles;
  auto p = g.open_group("particles");
  P = Particles{};
  const auto x = unflat(p.read_doubles("position", 3));
  P.resize(x.size());
  P.x = x;
  P.v = unflat(p.read_doubles("velocity", 3));
  P.omega = unflat(p.read_doubles("angular_velocity", 3));
  P.f = unflat(p.read_doubles("force", 3));
  P.torque = unflat(p.read_doubles("torque", 3));
  P.radius = p.read_doubles("radius");
  P.mass = p.read_doubles("mass");
  P.inertia = p.read_doubles("inertia");
  const auto img = p.read_ints("image", 3);
  const std::size_t n = P.size();
  FE2DEM_CHECK(P.v.size() == n && P.omega.size() == n && P.f.size() == n && P.torque.size() == n &&
                   P.radius.size() == n && P.mass.size() == n && P.inertia.size() == n &&
                   img.size() == 3 * n,
               "inconsistent particle arrays in checkpoint");
  for (std::size_t i = 0; i < n; ++i) {
    P.image[i] = Int3(int(img[3 * i]), int(img[3 * i + 1]), int(img[3 * i + 2]));
  }

  if (g.has("walls")) {
    auto w = g.open_group("walls");
    const auto pos = w.read_doubles("position"), start = w.read_doubles("stage_start_position"),
               vel = w.read_doubles("velocity"), force = w.read_doubles("force", 3);
    if (!s.walls) s.walls = WallBox(Vec3::Zero(), Vec3::Ones());
    for (int k = 0; k < WallBox::n_walls; ++k) {
      Wall& wl = s.walls->wall(k);
      wl.position = pos[k];
      wl.stage_start_position = start[k];
      wl.velocity = vel[k];
      wl.force = Vec3(force[3 * k], force[3 * k + 1], force[3 * k + 2]);
    }
    s.walls->set_stage_t0(w.read_double("stage_t0"));
  }
  if (g.has("cell")) {
    auto c = g.open_group("cell");
    const Mat3 H = unflat_mat(c.read_doubles("H", 3));
    if (!s.cell) s.cell = PeriodicCell(H);
    s.cell->set_H(H);
    s.cell->restore_stage(unflat_mat(c.read_doubles("H_stage", 3)), c.read_double("stage_t0"),
                          unflat_mat(c.read_doubles("L", 3)));
  }

  auto l = g.open_group("lists");
  const auto idx = l.read_ints("pairs", 6);
  const auto hist = l.read_doubles("pair_history", kHistCols);
  std::vector<ParticlePair> pairs(idx.size() / 6);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    ParticlePair& pr = pairs[k];
    pr.i = static_cast<std::uint32_t>(idx[6 * k]);
    pr.j = static_cast<std::uint32_t>(idx[6 * k + 1]);
    pr.shift = Int3(int(idx[6 * k + 2]), int(idx[6 * k + 3]), int(idx[6 * k + 4]));
    pr.touching = idx[6 * k + 5] != 0;
    pr.unpack(&hist[k * kHistCols]);
  }
  const auto widx = l.read_ints("wall_pairs", 3);
  const auto whist = l.read_doubles("wall_pair_history", kHistCols);
  std::vector<WallPair> wpairs(widx.size() / 3);
  for (std::size_t k = 0; k < wpairs.size(); ++k) {
    WallPair& pr = wpairs[k];
    pr.i = static_cast<std::uint32_t>(widx[3 * k]);
    pr.wall = int(widx[3 * k + 1]);
    pr.touching = widx[3 * k + 2] != 0;
    pr.unpack(&whist[k * kHistCols]);
  }
  System::ListState ref;
  ref.x_ref = unflat(l.read_doubles("x_ref", 3));
  ref.a_ref = l.read_doubles("a_ref");
  ref.H_ref = unflat_mat(l.read_doubles("H_ref", 3));
  const auto wr = l.read_doubles("wall_ref");
  for (int k = 0; k < WallBox::n_walls && k < int(wr.size()); ++k) ref.wall_ref[k] = wr[k];
  s.restore(std::move(pairs), std::move(wpairs), std::move(ref), g.read_int("n_rebuilds"));
  s.time = g.read_double("time");
  s.step = g.read_int("step");
  s.growing = g.read_int("growing") != 0;
}

// Flat packing (periodic systems): the same state as write_state, as one array of doubles
// (integers up to 2^53 are exact).
void put(std::vector<double>& o, const Vec3& v) { o.insert(o.end(), v.data(), v.data() + 3); }
void put(std::vector<double>& o, const Mat3& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) o.push_back(m(i, j));
}
struct Reader {
  const double* p;
  const double* end;
  double next() {
    FE2DEM_CHECK(p < end, "packed DEM state is truncated");
    return *p++;
  }
  Vec3 vec() {
    const double a = next(), b = next();
    return Vec3(a, b, next());
  }
  Mat3 mat() {
    Mat3 m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = next();
    return m;
  }
};

RunPosition read_run(const H5Group& state) {
  auto r = state.open_group("run");
  RunPosition p;
  p.stage = r.read_int("stage");
  p.stage_first_step = r.read_int("stage_first_step");
  p.reference_volume = r.read_double("reference_volume");
  p.stress_bottom_max = r.read_double("stress_bottom_max");
  p.stress_top_max = r.read_double("stress_top_max");
  p.stage_volume = r.read_double("stage_volume");
  p.stage_height = r.read_double("stage_height");
  p.stage_growth_target = r.read_double("stage_growth_target");
  p.stage_columns = static_cast<std::size_t>(r.read_int("stage_columns"));
  if (r.has("stage_rows")) p.stage_rows = r.read_doubles("stage_rows", p.stage_columns);
  if (r.has("deck")) p.deck = r.read_string("deck");
  if (r.has("series_rows")) p.series_rows = r.read_doubles("series_rows", p.stage_columns);
  if (r.has("stages")) p.stages = r.read_string("stages");
  if (r.has("run_first_step")) p.run_first_step = r.read_int("run_first_step");
  return p;
}

}  // namespace

void save_checkpoint(const std::string& path, const System& s, const RunPosition& pos) {
  const std::string tmp = path + ".tmp";
  {
    H5File f(tmp, H5File::Mode::Create);
    H5Group root = f.root();
    auto g = root.create_group("state");
    write_state(g, s);
    auto r = g.create_group("run");
    r.write_scalar("stage", pos.stage);
    r.write_scalar("stage_first_step", pos.stage_first_step);
    r.write_scalar("reference_volume", pos.reference_volume);
    r.write_scalar("stress_bottom_max", pos.stress_bottom_max);
    r.write_scalar("stress_top_max", pos.stress_top_max);
    r.write_scalar("stage_volume", pos.stage_volume);
    r.write_scalar("stage_height", pos.stage_height);
    r.write_scalar("stage_growth_target", pos.stage_growth_target);
    r.write_scalar("stage_columns", static_cast<std::int64_t>(pos.stage_columns));
    if (!pos.stage_rows.empty()) r.write("stage_rows", pos.stage_rows, pos.stage_columns);
    if (!pos.deck.empty()) r.write_string("deck", pos.deck);
    if (!pos.series_rows.empty()) r.write("series_rows", pos.series_rows, pos.stage_columns);
    if (!pos.stages.empty()) r.write_string("stages", pos.stages);
    r.write_scalar("run_first_step", pos.run_first_step);
  }
  std::filesystem::rename(tmp, path);
}

RunPosition load_checkpoint(const std::string& path, System& s) {
  H5File f(path, H5File::Mode::Read);
  H5Group root = f.root();
  auto g = root.open_group("state");
  read_state(g, s);
  return read_run(g);
}

RunPosition read_run_position(const std::string& path) {
  H5File f(path, H5File::Mode::Read);
  H5Group root = f.root();
  return read_run(root.open_group("state"));
}

void load_sample(const std::string& path, bool periodic, System& s) {
  H5File f(path, H5File::Mode::Read);
  H5Group root = f.root();
  auto g = root.open_group("state");
  FE2DEM_CHECK(g.has(periodic ? "cell" : "walls"),
               "sample file '" << path << "' has no " << (periodic ? "periodic cell" : "wall box")
                               << "; the deck's boundary must match the sample's");
  System saved;
  read_state(g, saved);
  adopt_sample(saved, s);
}

void adopt_sample(const System& prepared, System& s) {
  FE2DEM_CHECK(!(prepared.cell && s.walls) && !(prepared.walls && s.cell),
               "the prepared sample's boundary (" << (prepared.cell ? "periodic cell" : "wall box")
                                                  << ") does not match the deck's");
  s.particles = prepared.particles;
  // The sample's boundary geometry, at rest and at the start of a stage.
  if (prepared.walls) {
    if (!s.walls) s.walls = WallBox(Vec3::Zero(), Vec3::Ones());
    for (int k = 0; k < WallBox::n_walls; ++k) {
      const Wall& from = prepared.walls->wall(k);
      Wall& wl = s.walls->wall(k);
      wl.position = from.position;
      wl.stage_start_position = from.position;
      wl.velocity = 0.0;
      wl.force = from.force;
    }
    s.walls->set_stage_t0(0.0);
  }
  if (prepared.cell) {
    if (!s.cell) s.cell = PeriodicCell(prepared.cell->H());
    s.cell->set_H(prepared.cell->H());
  }
  s.restore(prepared.pairs(), prepared.wall_pairs(), prepared.list_state(), prepared.n_rebuilds());
  // A new experiment on a prepared sample: its own clock and the deck's density.
  s.time = 0;
  s.step = 0;
  s.growing = false;
  for (std::size_t i = 0; i < s.particles.size(); ++i) s.particles.set_radius(i, s.particles.radius[i], s.density);
}

void pack_system(const System& s, std::vector<double>& o) {
  FE2DEM_CHECK(s.cell && !s.walls, "only periodic DEM systems are packed");
  const Particles& P = s.particles;
  const std::size_t n = P.size();
  o.push_back(s.time);
  o.push_back(double(s.step));
  o.push_back(s.growing ? 1.0 : 0.0);
  o.push_back(double(s.n_rebuilds()));
  o.push_back(double(n));
  for (std::size_t i = 0; i < n; ++i) {
    for (const Vec3* v : {&P.x[i], &P.v[i], &P.omega[i], &P.f[i], &P.torque[i]}) put(o, *v);
    o.push_back(P.radius[i]);
    o.push_back(P.mass[i]);
    o.push_back(P.inertia[i]);
    for (int d = 0; d < 3; ++d) o.push_back(double(P.image[i][d]));
  }
  put(o, s.cell->H());
  put(o, s.cell->L());
  put(o, s.cell->H_stage());
  o.push_back(s.cell->stage_t0());
  o.push_back(double(s.pairs().size()));
  double row[kHistCols];
  for (const ParticlePair& pr : s.pairs()) {
    for (double v : {double(pr.i), double(pr.j), double(pr.shift[0]), double(pr.shift[1]),
                     double(pr.shift[2]), pr.touching ? 1.0 : 0.0})
      o.push_back(v);
    pr.pack(row);
    o.insert(o.end(), row, row + kHistCols);
  }
  const System::ListState& ref = s.list_state();
  for (std::size_t i = 0; i < n; ++i) put(o, ref.x_ref[i]);
  o.insert(o.end(), ref.a_ref.begin(), ref.a_ref.end());
  put(o, ref.H_ref);
}

const double* unpack_system(const double* in, const double* end, System& s) {
  Reader r{in, end};
  s.time = r.next();
  s.step = std::int64_t(r.next());
  s.growing = r.next() != 0.0;
  const std::int64_t n_rebuilds = std::int64_t(r.next());
  const std::size_t n = std::size_t(r.next());
  Particles& P = s.particles;
  P.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (Vec3* v : {&P.x[i], &P.v[i], &P.omega[i], &P.f[i], &P.torque[i]}) *v = r.vec();
    P.radius[i] = r.next();
    P.mass[i] = r.next();
    P.inertia[i] = r.next();
    const Vec3 img = r.vec();
    P.image[i] = img.cast<int>();
  }
  const Mat3 H = r.mat();
  if (!s.cell) s.cell = PeriodicCell(H);
  s.cell->set_H(H);
  const Mat3 L = r.mat();
  const Mat3 H_stage = r.mat();
  s.cell->restore_stage(H_stage, r.next(), L);
  std::vector<ParticlePair> pairs(std::size_t(r.next()));
  for (ParticlePair& pr : pairs) {
    pr.i = std::uint32_t(r.next());
    pr.j = std::uint32_t(r.next());
    const Vec3 shift = r.vec();
    pr.shift = shift.cast<int>();
    pr.touching = r.next() != 0.0;
    FE2DEM_CHECK(r.end - r.p >= std::ptrdiff_t(kHistCols), "packed DEM state is truncated");
    pr.unpack(r.p);
    r.p += kHistCols;
  }
  System::ListState ref;
  ref.x_ref.resize(n);
  for (std::size_t i = 0; i < n; ++i) ref.x_ref[i] = r.vec();
  ref.a_ref.resize(n);
  for (std::size_t i = 0; i < n; ++i) ref.a_ref[i] = r.next();
  ref.H_ref = r.mat();
  s.restore(std::move(pairs), {}, std::move(ref), n_rebuilds);
  return r.p;
}

}  // namespace fe2dem
