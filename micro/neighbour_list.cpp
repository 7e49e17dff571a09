// SPDX-License-Identifier: MIT
#include "micro/neighbour_list.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "base/error.h"
#include "micro/contact_key.h"

namespace fe2dem {

namespace {

std::uint64_t wall_key(std::uint32_t i, int wall) {
  return std::uint64_t(i) * WallBox::n_walls + std::uint64_t(wall);
}

// Positions back into the cell; the image counters keep the unwrapped positions.
void wrap_positions(Particles& particles, const PeriodicCell* cell) {
  if (!cell) return;
  const Mat3& Hi = cell->H_inv();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Vec3 s = Hi * particles.x[i];
    const Int3 k(static_cast<int>(std::floor(s[0])), static_cast<int>(std::floor(s[1])),
                 static_cast<int>(std::floor(s[2])));
    if (k != Int3::Zero()) {
      particles.x[i] -= cell->H() * k.cast<double>();
      particles.image[i] += k;
    }
  }
}

}  // namespace

bool NeighbourList::needs_rebuild(const Particles& particles, const PeriodicCell* cell, const WallBox* walls,
                                  double skin) const {
  double d2 = 0, da = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    d2 = std::max(d2, (particles.x[i] - ref_.x_ref[i]).squaredNorm());
    da = std::max(da, particles.radius[i] - ref_.a_ref[i]);
  }
  double bound = 2.0 * std::sqrt(d2) + 2.0 * da;
  if (cell) bound += std::sqrt(3.0) * (cell->H() - ref_.H_ref).norm();
  if (walls) {
    double dw = 0;
    for (int w = 0; w < WallBox::n_walls; ++w)
      dw = std::max(dw, std::abs(walls->wall(w).position - ref_.wall_ref[w]));
    bound += dw;
  }
  return bound > skin;
}

void NeighbourList::rebuild(Particles& particles, const PeriodicCell* cell, const WallBox* walls, double skin,
                            double time) {
  ++n_rebuilds_;
  // Histories of the contacts that were touching, keyed before wrapping changes the images.
  std::unordered_map<ContactKey, ContactHistory, ContactKeyHash> old;
  old.reserve(pairs_.size());
  for (const ParticlePair& p : pairs_)
    if (p.touching) old.emplace(ContactKey::of(p.i, p.j, p.shift, particles.image), p.history);
  std::unordered_map<std::uint64_t, ContactHistory> old_wall;  // key: i * n_walls + wall
  for (const WallPair& p : wall_pairs_)
    if (p.touching) old_wall.emplace(wall_key(p.i, p.wall), p.history);

  wrap_positions(particles, cell);
  const std::size_t n = particles.size();
  double a_max = 0;
  for (double a : particles.radius) a_max = std::max(a_max, a);
  const double reach = 2.0 * a_max + skin;

  // Bins in (fractional) box coordinates, at least `reach` wide.
  const auto bins_along = [&](double w) { return static_cast<int>(std::clamp(std::floor(w / reach), 1.0, 1e9)); };
  Vec3 origin = Vec3::Zero(), extent;
  Int3 nb;
  if (cell) {
    const Vec3 w = cell->perpendicular_widths();
    for (int d = 0; d < 3; ++d) {
      FE2DEM_CHECK(w[d] >= 2.0 * reach,
                   "periodic cell too small: width " << w[d] << " m along cell vector " << d
                       << " is below twice the interaction reach " << reach << " m");
      nb[d] = bins_along(w[d]);
    }
  } else {
    origin = walls->lo();
    extent = walls->extent();
    for (int d = 0; d < 3; ++d) {
      FE2DEM_CHECK(extent[d] > 0, "wall box collapsed along axis " << d);
      nb[d] = bins_along(extent[d]);
    }
  }
  const auto frac = [&](const Vec3& x) -> Vec3 {
    if (cell) return cell->H_inv() * x;
    return (x - origin).cwiseQuotient(extent);
  };
  // At most 2^24 bins (or 8 per particle): a sparse sample in a large box (a unit slip)
  // would otherwise ask for more bins than memory; larger bins only cost more pair checks.
  // No deck of the project comes near it, so their pair order (and bits) are unchanged.
  {
    const double cap = std::max(8.0 * double(n), 16777216.0);
    double log_bins = 0;
    for (int d = 0; d < 3; ++d) log_bins += std::log(double(nb[d]));
    if (log_bins > std::log(cap)) {
      const double shrink = std::exp((log_bins - std::log(cap)) / 3);
      for (int d = 0; d < 3; ++d) nb[d] = std::max(1, static_cast<int>(std::floor(nb[d] / shrink)));
    }
  }
  const int n_bins = nb[0] * nb[1] * nb[2];
  std::vector<int> bin_of(n);
  std::vector<int> count(n_bins + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 s = frac(particles.x[i]);
    int b[3];
    for (int d = 0; d < 3; ++d)
      b[d] = std::clamp(static_cast<int>(std::floor(s[d] * nb[d])), 0, nb[d] - 1);
    bin_of[i] = (b[0] * nb[1] + b[1]) * nb[2] + b[2];
    ++count[bin_of[i] + 1];
  }
  for (int b = 0; b < n_bins; ++b) count[b + 1] += count[b];
  std::vector<std::uint32_t> sorted(n);
  {
    std::vector<int> fill(count.begin(), count.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sorted[fill[bin_of[i]]++] = static_cast<std::uint32_t>(i);
  }

  std::vector<ParticlePair> pairs;
  pairs.reserve(pairs_.size() + n);
  for (std::size_t ii = 0; ii < n; ++ii) {
    const std::uint32_t i = static_cast<std::uint32_t>(ii);
    const int b = bin_of[i];
    const int bx = b / (nb[1] * nb[2]), by = (b / nb[2]) % nb[1], bz = b % nb[2];
    for (int ox = -1; ox <= 1; ++ox)
      for (int oy = -1; oy <= 1; ++oy)
        for (int oz = -1; oz <= 1; ++oz) {
          int c[3] = {bx + ox, by + oy, bz + oz};
          Int3 shift = Int3::Zero();
          bool skip = false;
          for (int d = 0; d < 3; ++d) {
            if (c[d] < 0 || c[d] >= nb[d]) {
              if (!cell) { skip = true; break; }
              shift[d] = c[d] < 0 ? -1 : 1;
              c[d] -= shift[d] * nb[d];
            }
          }
          if (skip) continue;
          // With one or two bins along a direction, several offsets reach the same bin
          // with different shifts; each is a distinct image and is tested on its own.
          const int nbin = (c[0] * nb[1] + c[1]) * nb[2] + c[2];
          const Vec3 offset = cell ? Vec3(cell->H() * shift.cast<double>()) : Vec3::Zero();
          for (int s = count[nbin]; s < count[nbin + 1]; ++s) {
            const std::uint32_t j = sorted[s];
            if (j <= i) continue;
            const Vec3 r = particles.x[i] - particles.x[j] - offset;
            const double cut = particles.radius[i] + particles.radius[j] + skin;
            if (r.squaredNorm() >= cut * cut) continue;
            ParticlePair p;
            p.i = i;
            p.j = j;
            p.shift = shift;
            p.image = shift != Int3::Zero();
            auto it = old.find(ContactKey::of(i, j, shift, particles.image));
            if (it != old.end()) {
              p.history = it->second;
              p.touching = true;
            }
            pairs.push_back(p);
          }
        }
  }
  // Deterministic order independent of the binning: by (i, j, shift).
  std::sort(pairs.begin(), pairs.end(), [](const ParticlePair& a, const ParticlePair& b) {
    if (a.i != b.i) return a.i < b.i;
    if (a.j != b.j) return a.j < b.j;
    return std::lexicographical_compare(a.shift.data(), a.shift.data() + 3, b.shift.data(),
                                        b.shift.data() + 3);
  });
  pairs_ = std::move(pairs);

  wall_pairs_.clear();
  if (walls) {
    const Vec3 lo = walls->lo(), hi = walls->hi();
    for (std::size_t ii = 0; ii < n; ++ii) {
      const std::uint32_t i = static_cast<std::uint32_t>(ii);
      const Vec3& x = particles.x[i];
      const double a = particles.radius[i];
      for (int d = 0; d < 3; ++d)
        FE2DEM_CHECK(x[d] > lo[d] - a && x[d] < hi[d] + a,
                     "particle " << i << " escaped the wall box along axis " << d << " at t = "
                                 << time << " s (x = " << x[d] << " m, box [" << lo[d] << ", "
                                 << hi[d] << "]); reduce the time step or the velocities");
      for (int w = 0; w < WallBox::n_walls; ++w) {
        if (walls->wall(w).distance(x) - a >= skin) continue;
        WallPair p;
        p.i = i;
        p.wall = w;
        auto it = old_wall.find(wall_key(i, w));
        if (it != old_wall.end()) {
          p.history = it->second;
          p.touching = true;
        }
        wall_pairs_.push_back(p);
      }
    }
  }

  ref_.x_ref = particles.x;
  ref_.a_ref = particles.radius;
  if (cell) ref_.H_ref = cell->H();
  if (walls)
    for (int w = 0; w < WallBox::n_walls; ++w) ref_.wall_ref[w] = walls->wall(w).position;
}

void NeighbourList::restore(std::vector<ParticlePair> pairs, std::vector<WallPair> wall_pairs, Reference ref,
                            std::int64_t n_rebuilds) {
  pairs_ = std::move(pairs);
  for (ParticlePair& p : pairs_) p.image = p.shift != Int3::Zero();
  wall_pairs_ = std::move(wall_pairs);
  ref_ = std::move(ref);
  n_rebuilds_ = n_rebuilds;
}

}  // namespace fe2dem
