/// @file spare_pool.hpp
/// @brief Spare elements of output vectors whose elements own heap buffers (trajectories and
///        their points): a cycle reuses the buffers of the previous cycle's elements instead
///        of allocating new ones.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace dynamic_gap {

/// Shrinking a std::vector<T> destroys the dropped elements with their buffers, so a list whose
/// length varies from cycle to cycle would allocate whenever it grows back; the pool keeps them.
template <typename T>
class SparePool {
 public:
  /// Moves every element of `v` into the pool; `v` is left empty, its own capacity kept.
  void reclaim(std::vector<T>& v) {
    for (T& x : v) spare_.push_back(std::move(x));
    v.clear();
  }
  /// `v` resized to `n`: its first elements stay in place, extras go to the pool, missing ones
  /// come from it (contents unspecified, buffers kept) or are default-constructed.
  void resize(std::vector<T>& v, std::size_t n) {
    while (v.size() > n) {
      spare_.push_back(std::move(v.back()));
      v.pop_back();
    }
    while (v.size() < n) append(v);
  }
  /// Appends an element to `v` (a spare one when there is one: its contents are the caller's to
  /// overwrite, its buffers' capacity is kept) and returns it.
  T& append(std::vector<T>& v) {
    if (spare_.empty()) return v.emplace_back();
    v.push_back(std::move(spare_.back()));
    spare_.pop_back();
    return v.back();
  }

 private:
  std::vector<T> spare_;
};

}  // namespace dynamic_gap
