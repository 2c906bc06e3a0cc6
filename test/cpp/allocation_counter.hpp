/// @file allocation_counter.hpp
/// @brief Test utility: counts the heap allocations made while a CountedAllocations is alive.
///
/// Replaces malloc, calloc, realloc and the aligned allocators of the C library for the
/// whole test binary (glibc allows it; each forwards to glibc's own __libc_* function), so
/// it sees operator new, std containers and Eigen's aligned_malloc alike. Include it in ONE
/// source file of a test binary: it defines those functions.
///
/// Under AddressSanitizer, which owns malloc, nothing is replaced and `available` is false:
/// tests skip with that reason there and run in the plain build.
#pragma once

#include <cstddef>
#include <cstdlib>  // the declarations the replacements below must match (noexcept)

namespace dynamic_gap::testing {

namespace allocation_detail {
inline long count = 0;
inline bool counting = false;
}  // namespace allocation_detail

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAllocationCounterAvailable = false;
#else
inline constexpr bool kAllocationCounterAvailable = true;
#endif

/// Counts allocations from construction to destruction (not nestable).
class CountedAllocations {
 public:
  CountedAllocations() {
    allocation_detail::count = 0;
    allocation_detail::counting = true;
  }
  ~CountedAllocations() { allocation_detail::counting = false; }
  CountedAllocations(const CountedAllocations&) = delete;
  CountedAllocations& operator=(const CountedAllocations&) = delete;
  long count() const { return allocation_detail::count; }
};

}  // namespace dynamic_gap::testing

#if !defined(__SANITIZE_ADDRESS__)
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) noexcept {
  if (dynamic_gap::testing::allocation_detail::counting) ++dynamic_gap::testing::allocation_detail::count;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  if (dynamic_gap::testing::allocation_detail::counting) ++dynamic_gap::testing::allocation_detail::count;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  if (dynamic_gap::testing::allocation_detail::counting) ++dynamic_gap::testing::allocation_detail::count;
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  if (dynamic_gap::testing::allocation_detail::counting) ++dynamic_gap::testing::allocation_detail::count;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  if (dynamic_gap::testing::allocation_detail::counting) ++dynamic_gap::testing::allocation_detail::count;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}
#endif
