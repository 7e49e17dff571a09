// SPDX-License-Identifier: MIT
#pragma once
// SplitMix64 (Steele, Lea & Flood 2014): a 64-bit mixing function and the stream built on
// it, for hashes and random draws that must be the same on every platform and library
// (the standard library's distributions are implementation-defined).
#include <cmath>
#include <cstdint>

namespace fe2dem {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// A value in the open interval (0, 1) from 64 hashed bits.
inline double open_unit_interval(std::uint64_t h) { return ((h >> 11) + 0.5) * 0x1.0p-53; }

/// The SplitMix64 stream from a seed.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    const std::uint64_t r = splitmix64(state_);
    state_ += 0x9e3779b97f4a7c15ULL;
    return r;
  }

 private:
  std::uint64_t state_;
};

/// Standard normal deviates from a seeded SplitMix64 stream (Box-Muller), the same on
/// every platform and library.
class NormalDeviates {
 public:
  explicit NormalDeviates(std::uint64_t seed) : stream_(seed) {}
  double operator()() {
    const double u1 = (stream_.next() >> 11) * 0x1.0p-53, u2 = (stream_.next() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2 * M_PI * u2);
  }

 private:
  SplitMix64 stream_;
};

}  // namespace fe2dem
