/// @file order_statistic.hpp
/// @brief The k-th smallest of an array of doubles, by a quickselect whose partition has no
///        data-dependent branch: the range-noise estimate takes the median of a few hundred
///        second differences every scan, and std::nth_element, whose comparisons mispredict
///        about every other time on such data, takes 4.5 us for 420 values on the 2-core
///        machine against 1.35 us for this one (issue 14).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace dynamic_gap {

/// @brief The value *std::nth_element(v.begin(), v.begin() + k, v.end()) would leave at k (the
///        k-th smallest, counting from 0), for k < v.size() and values without NaN. `v` is left
///        in an unspecified order; `scratch` is a buffer it reuses (no allocation once it has
///        held v.size() values).
inline double kth_smallest(std::vector<double>& v, std::size_t k, std::vector<double>& scratch) {
  scratch.resize(v.size());
  double* from = v.data();  // the part holding the k-th: [from, from + n)
  bool in_scratch = false;  // which buffer `from` points into; a round writes the other
  std::size_t n = v.size();
  // Each round splits the part about a pivot into what is below it (written from the front of
  // the other buffer) and above it (from the back); the equal ones are the gap between,
  // whatever was written there. The k-th is in one of the three. A median-of-three pivot
  // keeps the rounds about halving; after 64 rounds (adversarial data) std::nth_element
  // finishes.
  for (int round = 0; round < 64 && n > 16; ++round) {
    double* const to = in_scratch ? v.data() : scratch.data();
    const double a = from[0], b = from[n / 2], c = from[n - 1];
    const double pivot = std::max(std::min(a, b), std::min(std::max(a, b), c));
    std::size_t below = 0, above = n;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = from[i];
      to[below] = x;
      to[above - 1] = x;
      below += x < pivot;
      above -= x > pivot;
    }
    if (k < below) {
      from = to;
      n = below;
    } else if (k >= above) {
      from = to + above;
      k -= above;
      n -= above;
    } else {
      return pivot;
    }
    in_scratch = !in_scratch;
  }
  std::nth_element(from, from + k, from + n);
  return from[k];
}

}  // namespace dynamic_gap
