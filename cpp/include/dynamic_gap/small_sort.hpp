/// @file small_sort.hpp
/// @brief A stable sort for the short lists of one cycle (gaps, gap points: tens).
#pragma once

#include <iterator>
#include <utility>

namespace dynamic_gap {

/// @brief Insertion sort: the order std::stable_sort gives (equal elements keep their order),
///        without the temporary buffer std::stable_sort allocates on every call. O(n^2): only
///        for lists of a few tens, as a cycle's gaps and gap points are.
template <typename It, typename Less>
void stable_small_sort(It first, It last, Less less) {
  for (It i = first; i != last; ++i) {
    auto value = std::move(*i);
    It j = i;
    for (; j != first && less(value, *std::prev(j)); --j) *j = std::move(*std::prev(j));
    *j = std::move(value);
  }
}

}  // namespace dynamic_gap
