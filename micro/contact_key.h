// SPDX-License-Identifier: MIT
#pragma once
// The identity of a particle-particle contact that survives periodic wrapping: the pair
// (i, j) and the image offset between their unwrapped positions, K = shift + image_i -
// image_j, which does not change when a particle is wrapped back into the cell.
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <vector>

#include "base/types.h"

namespace fe2dem {

struct ContactKey {
  std::uint32_t i = 0, j = 0;
  Int3 K = Int3::Zero();

  /// The key of a pair (i, j) whose j sits at its image `shift`.
  static ContactKey of(std::uint32_t i, std::uint32_t j, const Int3& shift, const std::vector<Int3>& image) {
    return {i, j, shift + image[i] - image[j]};
  }

  bool operator==(const ContactKey& o) const { return i == o.i && j == o.j && K == o.K; }
  bool operator<(const ContactKey& o) const {
    return std::tie(i, j, K[0], K[1], K[2]) < std::tie(o.i, o.j, o.K[0], o.K[1], o.K[2]);
  }
};

struct ContactKeyHash {
  std::size_t operator()(const ContactKey& k) const {
    std::size_t h = k.i;
    h = h * 1000003u ^ k.j;
    for (int d = 0; d < 3; ++d) h = h * 1000003u ^ static_cast<std::size_t>(k.K[d] + 1024);
    return h;
  }
};

}  // namespace fe2dem
