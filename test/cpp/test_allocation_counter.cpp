// The allocation counter the zero-allocation tests rely on: it must see every way the core
// allocates (operator new, std containers, Eigen's dynamic matrices) and nothing else.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "allocation_counter.hpp"

namespace dynamic_gap::testing {
namespace {

TEST(AllocationCounter, SeesNewContainersAndEigenAndNothingElse) {
  if (!kAllocationCounterAvailable) GTEST_SKIP() << "AddressSanitizer owns malloc: nothing to count";
  std::vector<double> kept;
  kept.reserve(8);
  {
    CountedAllocations counted;
    kept.push_back(1.0);  // within capacity
    kept.clear();
    double sum = 0.0;
    for (int i = 0; i < 100; ++i) sum += i;
    EXPECT_EQ(sum, 4950.0);
    EXPECT_EQ(counted.count(), 0);
  }
  {
    CountedAllocations counted;
    auto one = std::make_unique<int>(3);
    EXPECT_EQ(counted.count(), 1);
    std::vector<double> v(10, 0.0);
    EXPECT_EQ(counted.count(), 2);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(4, 4);
    EXPECT_EQ(counted.count(), 3);
    const std::string longer(100, 'x');  // beyond the small-string buffer
    EXPECT_EQ(counted.count(), 4);
    EXPECT_EQ(m.sum() + v.size() + *one + longer.size(), 113.0);
  }
}

}  // namespace
}  // namespace dynamic_gap::testing
