// RefusalPatience: the plugin keeps control through a short refusal, then hands over.
#include <gtest/gtest.h>

#include <string>

#include "dynamic_gap_ros/refusal_patience.hpp"

using namespace dynamic_gap_ros;

namespace {
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(RefusalPatience, HoldsWithinPatienceThenHandsOver) {
  RefusalPatience p(1.5);
  PatienceVerdict v = p.refuse(10.0, "no_safe_trajectory: 0 candidate trajectories");
  EXPECT_TRUE(v.hold);
  EXPECT_TRUE(contains(v.status, "stopping, 0.0 of 1.5 s of refusal_patience"));
  EXPECT_TRUE(contains(v.status, "no_safe_trajectory: 0 candidate trajectories"));
  EXPECT_TRUE(p.refuse(11.4, "x").hold);  // 1.4 s < 1.5 s
  v = p.refuse(11.5, "no_safe_trajectory");  // 1.5 s: patience used up
  EXPECT_FALSE(v.hold);
  EXPECT_TRUE(contains(v.status, "refused for 1.5 s (refusal_patience 1.5 s), handed to move_base"));
  EXPECT_FALSE(p.refuse(20.0, "x").hold);  // and stays handed over while refusals go on
}

TEST(RefusalPatience, ASuccessStartsANewRun) {
  RefusalPatience p(1.0);
  p.refuse(0.0, "x");
  EXPECT_FALSE(p.refuse(1.2, "x").hold);
  p.succeed();
  EXPECT_TRUE(p.refuse(1.25, "x").hold);  // (binary-exact times: 2.25 - 1.25 is exactly 1)
  EXPECT_TRUE(p.refuse(2.0, "x").hold);
  EXPECT_FALSE(p.refuse(2.25, "x").hold);
}

TEST(RefusalPatience, ZeroPatienceHandsOverAtOnce) {
  RefusalPatience p(0.0);
  EXPECT_FALSE(p.refuse(5.0, "x").hold);
}

TEST(RefusalPatience, AClockGoingBackStartsANewRun) {
  RefusalPatience p(1.0);
  p.refuse(100.0, "x");
  EXPECT_FALSE(p.refuse(101.0, "x").hold);
  EXPECT_TRUE(p.refuse(3.0, "x").hold);  // sim time restarted
}
