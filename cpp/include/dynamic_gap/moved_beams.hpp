/// @file moved_beams.hpp
/// @brief Visiting the beams of a propagated scan that hold a moving point.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "dynamic_gap/scan_propagation.hpp"

namespace dynamic_gap {

/// @brief Calls f(beam) for every beam of L_k that holds a moving point
///        (PropagatedScans::moved), in increasing order, skipping eight beams at a time where
///        none does (most beams of a scene are static structure or free).
template <typename F>
void for_each_moved_beam(const PropagatedScans& scans, std::size_t k, F&& f) {
  const std::uint8_t* moved = scans.moved(k);
  const std::size_t n = scans.beams();
  for (std::size_t b = 0; b < n; ++b) {
    if (b % 8 == 0 && b + 8 <= n) {
      std::uint64_t eight;
      std::memcpy(&eight, moved + b, sizeof eight);
      if (eight == 0) {
        b += 7;
        continue;
      }
    }
    if (moved[b]) f(b);
  }
}

}  // namespace dynamic_gap
