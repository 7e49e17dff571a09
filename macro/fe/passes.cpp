// SPDX-License-Identifier: MIT
#include "macro/fe/passes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "base/error.h"
#include "base/hdf5_file.h"
#include "macro/fe/gather.h"

namespace fe2dem {

namespace {

/// The columns of passes.csv and the keys of summary.json's `passes`.
constexpr std::array<const char*, PassRecorder::kPassColumns> kPassNames = {
    "pass", "time", "volume_fraction", "air_voids", "eps_vol", "eps_vol_plastic", "rut_depth_m", "bow_wave_m",
    "max_sinkage_m", "contact_length_m", "peak_pressure_Pa", "rolling_resistance_N_per_m", "drum_work_J_per_m",
    "stored_energy_J_per_m", "dissipated_J_per_m", "zone_length_m"};
constexpr std::size_t kStoredColumn = 13;
static_assert(std::string_view(kPassNames[kStoredColumn]) == "stored_energy_J_per_m");

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + long(m), v.end());
  if (v.size() % 2) return v[m];
  return 0.5 * (v[m] + *std::max_element(v.begin(), v.begin() + long(m)));
}

}  // namespace

PassRecorder::PassRecorder(const MacroDeck& deck, const Solid& solid, const std::filesystem::path& dir,
                           MPI_Comm comm)
    : comm_(comm), dim_(solid.dim()), nu0_(deck.initial_volume_fraction), ends_(deck.drum->pass_ends) {
  MPI_Comm_rank(comm_, &rank_);
  FE2DEM_CHECK(!ends_.empty(), "PassRecorder needs a drum path of passes");
  // The rolled zone: the path clipped to the surface's extent along x.
  const int v = dim_ - 1;
  double ext[3] = {-1e300, -1e300, -1e300};  // max of -x, x, height
  for (const DrumContact::SurfacePoint& s : solid.drum()->surface()) {
    ext[0] = std::max(ext[0], -s.X[0]);
    ext[1] = std::max(ext[1], s.X[0]);
    ext[2] = std::max(ext[2], s.X[v]);
  }
  MPI_Allreduce(MPI_IN_PLACE, ext, 3, MPI_DOUBLE, MPI_MAX, comm_);
  const double lo = std::min(deck.drum->path_from, deck.drum->path_to);
  const double hi = std::max(deck.drum->path_from, deck.drum->path_to);
  zone_lo_ = std::max(lo, -ext[0]);
  zone_hi_ = std::min(hi, ext[1]);
  top_ = ext[2];
  if (rank_ != 0) return;
  passes_ = std::make_unique<CsvWriter>(dir / "passes.csv",
                                        std::vector<std::string>(kPassNames.begin(), kPassNames.end()));
  surface_ = std::make_unique<CsvWriter>(dir / "surface_profiles.csv",
                                         std::vector<std::string>{"pass", "X", "Y", "ux", "uv", "height"});
  depth_ = std::make_unique<CsvWriter>(
      dir / "depth_profiles.csv",
      std::vector<std::string>{"pass", "x", "depth", "volume_fraction", "eps_vol", "eps_vol_plastic", "sigma_x_Pa",
                               "sigma_vertical_Pa", "sigma_lateral_Pa"});
}

double PassRecorder::next_end() const {
  return std::size_t(done_) < ends_.size() ? ends_[std::size_t(done_)] : std::numeric_limits<double>::infinity();
}

void PassRecorder::step(const DrumContact::Measures& m, double dt) {
  const int v = dim_ - 1;
  Accumulator& a = acc_;
  const double f[2] = {m.force[0], m.force[v]};
  if (std::isfinite(a.x)) {
    // The work the drum does on the body: minus the work of the body's force on the drum
    // along the axis's path (trapezoidal in the step).
    a.work -= 0.5 * (a.f[0] + f[0]) * (m.x - a.x) + 0.5 * (a.f[1] + f[1]) * (m.height - a.height);
    if (m.nodes_in_contact > 0 && dt > 0) {
      const double dir = m.x > a.x ? 1.0 : m.x < a.x ? -1.0 : 0.0;
      a.on_layer_time += dt;
      a.contact_length += m.contact_length * dt;
      a.peak_pressure += m.peak_pressure * dt;
      a.fx += -f[0] * dir * dt;
    }
  }
  a.max_sinkage = std::max(a.max_sinkage, m.sinkage);
  a.x = m.x, a.height = m.height, a.f[0] = f[0], a.f[1] = f[1];
}

void PassRecorder::pass_end(const Solid& solid, double t) {
  const int v = dim_ - 1;
  const int pass = ++done_;
  // Cells: reference centroid x and height, volume, eps_vol, plastic eps_vol, the Cauchy
  // stress along x, vertical and lateral (out of plane in 2D, across in 3D); on rank 0. The
  // layer's stored energy (the sum over all its cells).
  const Solid::CellFields cf = solid.cell_fields();
  const std::size_t sv = dim_ == 3 ? 5 : 3, sl = dim_ == 3 ? 3 : 5;  // Tensor6: xx xy xz yy yz zz
  std::vector<double> cells;
  double stored = 0;
  for (std::size_t c = 0; c < cf.volume0.size(); ++c) {
    cells.insert(cells.end(), {cf.centroid[3 * c], cf.centroid[3 * c + std::size_t(v)], cf.volume0[c], cf.eps_vol[c],
                               cf.eps_vol_plastic[c], cf.sigma[6 * c], cf.sigma[6 * c + sv], cf.sigma[6 * c + sl]});
    stored += cf.stored_energy[c];
  }
  MPI_Allreduce(MPI_IN_PLACE, &stored, 1, MPI_DOUBLE, MPI_SUM, comm_);
  const double springs = solid.drum()->measures().spring_energy;
  std::vector<double> surf;
  for (const DrumContact::SurfacePoint& s : solid.drum()->surface())
    surf.insert(surf.end(), {s.X[0], dim_ == 3 ? s.X[1] : 0.0, s.X[v], s.u[0], s.u[v]});
  const std::vector<double> all_cells = gather(cells, comm_), all_surf = gather(surf, comm_);
  // The next pass starts from the drum where this one ended.
  const Accumulator a = acc_;
  acc_ = Accumulator{};
  acc_.x = a.x, acc_.height = a.height, acc_.f[0] = a.f[0], acc_.f[1] = a.f[1];
  if (rank_ != 0) return;
  const auto nu_of = [&](double ev) { return nu0_ ? *nu0_ / (1 - ev) : NAN; };
  // The rolled zone's cells: volume-weighted means of the volumetric strains.
  double V0 = 0, V = 0, Vp = 0;
  for (std::size_t i = 0; i + kCell <= all_cells.size(); i += kCell) {
    const double x = all_cells[i], w = all_cells[i + 2];
    if (x < zone_lo_ || x > zone_hi_) continue;
    V0 += w;
    V += w * (1 - all_cells[i + 3]);
    Vp += w * all_cells[i + 4];
  }
  const double ev = V0 > 0 ? 1 - V / V0 : NAN, evp = V0 > 0 ? Vp / V0 : NAN;
  // Over depth: per row of cells (the same reference centroid height), volume-weighted means
  // over the middle half of the zone along x (and the width in 3D). Bilinear cells leave a
  // checkerboard in the volumetric strain of a plastic layer; the row means do not see it.
  const double q = 0.25 * (zone_hi_ - zone_lo_), tol = 1e-9 * std::max(1.0, std::abs(top_));
  std::vector<std::array<double, 7>> by_depth;  // depth, volume, and volume x eps_vol, plastic, 3 stresses
  for (std::size_t i = 0; i + kCell <= all_cells.size(); i += kCell) {
    const double x = all_cells[i], w = all_cells[i + 2];
    if (x < zone_lo_ + q || x > zone_hi_ - q) continue;
    const double depth = top_ - all_cells[i + 1];
    auto it = std::find_if(by_depth.begin(), by_depth.end(), [&](const auto& r) { return std::abs(r[0] - depth) < tol; });
    if (it == by_depth.end()) it = by_depth.insert(by_depth.end(), {depth, 0, 0, 0, 0, 0, 0});
    (*it)[1] += w;
    for (std::size_t k = 2; k < 7; ++k) (*it)[k] += w * all_cells[i + k + 1];
  }
  std::sort(by_depth.begin(), by_depth.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
  std::vector<std::array<double, kDepthColumns>> column;
  for (const auto& r : by_depth)
    column.push_back({double(pass), 0.5 * (zone_lo_ + zone_hi_), r[0], nu_of(r[2] / r[1]), r[2] / r[1], r[3] / r[1],
                      r[4] / r[1], r[5] / r[1], r[6] / r[1]});
  // The surface: the median settlement over the middle half of the zone (the rut; a median,
  // because a drum that climbs over its bow wave leaves a ridge in the rut), the largest
  // uplift anywhere (the bow wave pushed ahead, left at the turns or climbed over).
  double bow = 0;
  std::vector<double> settlement;
  std::vector<std::array<double, 6>> profile;
  for (std::size_t i = 0; i + 5 <= all_surf.size(); i += 5) {
    const double X = all_surf[i], uv = all_surf[i + 4];
    profile.push_back({double(pass), X, all_surf[i + 1], all_surf[i + 3], uv, all_surf[i + 2] + uv});
    bow = std::max(bow, uv);
    if (X >= zone_lo_ + q && X <= zone_hi_ - q) settlement.push_back(-uv);
  }
  std::sort(profile.begin(), profile.end(),
            [](const auto& a, const auto& b) { return a[2] != b[2] ? a[2] < b[2] : a[1] < b[1]; });
  const double T = a.on_layer_time > 0 ? a.on_layer_time : NAN;
  // The energy the layer and the contact springs stored at the last pass's end (none at the
  // unstressed start); what the drum's work did not add to it was dissipated (plastic flow
  // and frictional slip).
  const double stored_before = pass > 1 ? springs_before_ + pass_rows_[pass_rows_.size() - kPassColumns + kStoredColumn] : 0.0;
  springs_before_ = springs;
  const std::vector<double> row = {double(pass),
                                   t,
                                   nu_of(ev),
                                   nu0_ ? 1 - nu_of(ev) : NAN,
                                   ev,
                                   evp,
                                   median(settlement),
                                   bow,
                                   a.max_sinkage,
                                   a.contact_length / T,
                                   a.peak_pressure / T,
                                   a.fx / T,
                                   a.work,
                                   stored,
                                   a.work - (stored + springs - stored_before),
                                   zone_hi_ - zone_lo_};
  pass_rows_.insert(pass_rows_.end(), row.begin(), row.end());
  passes_->row(row);
  passes_->flush();
  for (const auto& r : profile) {
    surface_rows_.insert(surface_rows_.end(), r.begin(), r.end());
    surface_->row(std::vector<double>(r.begin(), r.end()));
  }
  surface_->flush();
  for (const auto& r : column) {
    depth_rows_.insert(depth_rows_.end(), r.begin(), r.end());
    depth_->row(std::vector<double>(r.begin(), r.end()));
  }
  depth_->flush();
}

nlohmann::json PassRecorder::summary() const {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i + kPassColumns <= pass_rows_.size(); i += kPassColumns) {
    nlohmann::json p;
    for (std::size_t k = 0; k < kPassColumns; ++k)
      if (std::isfinite(pass_rows_[i + k])) p[kPassNames[k]] = pass_rows_[i + k];
    p["pass"] = long(pass_rows_[i]);
    out.push_back(p);
  }
  return out;
}

void PassRecorder::save(H5Group* g) const {
  if (!g) return;
  H5Group p = g->create_group("passes");
  p.write("passes", pass_rows_, kPassColumns);
  p.write("surface", surface_rows_, kSurfaceColumns);
  p.write("depth", depth_rows_, kDepthColumns);
  p.write("accumulator", std::vector<double>{double(done_), acc_.max_sinkage, acc_.contact_length, acc_.peak_pressure,
                                             acc_.fx, acc_.work, acc_.on_layer_time, acc_.x, acc_.height, acc_.f[0],
                                             acc_.f[1], springs_before_});
}

void PassRecorder::load(const H5Group* g) {
  std::vector<double> a(12, 0.0);
  if (rank_ == 0) {
    FE2DEM_CHECK(g->has("passes"), "the checkpoint has no pass records (written before they existed)");
    const H5Group p = g->open_group("passes");
    pass_rows_ = p.read_doubles("passes", kPassColumns);
    surface_rows_ = p.read_doubles("surface", kSurfaceColumns);
    depth_rows_ = p.read_doubles("depth", kDepthColumns);
    a = p.read_doubles("accumulator");
    FE2DEM_CHECK(a.size() == 12, "the checkpoint's pass accumulator has " << a.size() << " values, expected 12");
    write_rows(passes_.get(), pass_rows_, kPassColumns);
    write_rows(surface_.get(), surface_rows_, kSurfaceColumns);
    write_rows(depth_.get(), depth_rows_, kDepthColumns);
  }
  MPI_Bcast(a.data(), 12, MPI_DOUBLE, 0, comm_);
  done_ = int(a[0]);
  acc_ = Accumulator{a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], {a[9], a[10]}};
  springs_before_ = a[11];
}

void PassRecorder::write_rows(CsvWriter* w, const std::vector<double>& rows, std::size_t cols) const {
  if (!w) return;
  for (std::size_t i = 0; i + cols <= rows.size(); i += cols)
    w->row(std::vector<double>(rows.begin() + long(i), rows.begin() + long(i + cols)));
  w->flush();
}

void PassRecorder::close() {
  passes_.reset();
  surface_.reset();
  depth_.reset();
}

}  // namespace fe2dem
