// SPDX-License-Identifier: MIT
#pragma once
// Particle crushing (thesis section 2.3: crushing audible from ~2e5 Pa; Fig. 7). A stone
// breaks when its characteristic stress, the largest normal contact force over its
// squared diameter (Jaeger's sigma = F / d^2), exceeds its strength. Strengths follow
// Weibull statistics with the size effect of brittle grains (McDowell & Bolton 1998):
//   sigma_c = sigma_0 (a / a_ref)^(-3/m) (-ln U)^(1/m),
// U uniform in (0, 1), drawn from a hash of the seed, the particle's index and its
// radius, so a fragment draws anew and no state is kept (restarts continue exactly). A
// broken stone splits into two halves of its volume (mass conserved) that separate
// perpendicular to the force that broke it (split_particles); fragments below min_radius
// no longer break.
#include <cstdint>
#include <utility>
#include <vector>

#include "base/types.h"

namespace fe2dem {

class System;

struct CrushingParams {
  double strength = 0;          ///< sigma_0, Pa (0: no crushing)
  double weibull_modulus = 3;   ///< m
  double reference_radius = 0;  ///< a_ref, m
  double min_radius = 0;        ///< no split below this radius, m
  int check_every = 100;        ///< steps between checks
  std::uint64_t seed = 1;
  bool active() const { return strength > 0; }
};

/// Strength of particle i of radius a, Pa.
double particle_strength(const CrushingParams& p, std::size_t i, double a);

/// Splits every particle whose characteristic stress exceeds its strength; returns how
/// many split.
int crush_particles(System& s, const CrushingParams& p);

/// Splits each particle i of `splits` (distinct) into two spheres of half its volume
/// (mass and momentum conserved), centred inside its envelope at +-(a - a/2^(1/3)) e (e a
/// unit vector); the first keeps index i, the second is appended. Both continue the
/// parent's contact histories; their mutual overlap is absorbed by the pair's overlap
/// offset. One rebuild of the lists for all of them.
void split_particles(System& s, const std::vector<std::pair<std::size_t, Vec3>>& splits);

}  // namespace fe2dem
