// kth_smallest (the range-noise median) against std::nth_element, the call it replaces, on
// seeded random arrays: the same value, bit for bit, for every k of small arrays and the
// median of large ones, with many ties, with values in a few narrow clusters, sorted, reversed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dynamic_gap/order_statistic.hpp"

using dynamic_gap::kth_smallest;

namespace {
double reference(std::vector<double> v, std::size_t k) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

/// n values of one of several shapes (`shape` in 0..4).
std::vector<double> random_values(std::mt19937_64& rng, std::size_t n, int shape) {
  std::normal_distribution<double> noise(0.0, 0.01);
  std::uniform_int_distribution<int> few(0, 5);
  std::vector<double> v(n);
  for (double& x : v) {
    switch (shape) {
      case 0: x = std::abs(noise(rng)); break;            // |second differences| of a scan
      case 1: x = 0.001 * few(rng); break;               // many ties (mm-rounded ranges)
      case 2: x = few(rng) + 1e-12 * noise(rng); break;  // narrow clusters
      default: x = noise(rng); break;                    // signed
    }
  }
  if (shape == 3) std::sort(v.begin(), v.end());
  if (shape == 4) std::sort(v.rbegin(), v.rend());
  return v;
}
}  // namespace

TEST(KthSmallest, EveryKOfSmallArraysAsNthElement) {
  std::mt19937_64 rng(14);
  std::vector<double> scratch;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial % 90);
    const std::vector<double> values = random_values(rng, n, trial % 5);
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<double> v = values;
      ASSERT_EQ(kth_smallest(v, k, scratch), reference(values, k)) << "n " << n << ", k " << k;
    }
  }
}

TEST(KthSmallest, MedianOfScanSizedArraysAsNthElement) {
  std::mt19937_64 rng(512);
  std::vector<double> scratch;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t n = 30 + static_cast<std::size_t>(trial % 2000);
    std::vector<double> v = random_values(rng, n, trial % 5);
    const double expected = reference(v, n / 2);
    ASSERT_EQ(kth_smallest(v, n / 2, scratch), expected) << "trial " << trial;
  }
}

TEST(KthSmallest, AllEqualAndTwoValues) {
  std::vector<double> scratch;
  std::vector<double> same(500, 0.25);
  EXPECT_EQ(kth_smallest(same, 250, scratch), 0.25);
  std::vector<double> two(501);
  for (std::size_t i = 0; i < two.size(); ++i) two[i] = i % 2 ? 1.0 : 2.0;  // 250 ones
  std::vector<double> copy = two;
  EXPECT_EQ(kth_smallest(copy, 249, scratch), 1.0);
  copy = two;
  EXPECT_EQ(kth_smallest(copy, 250, scratch), 2.0);
}
