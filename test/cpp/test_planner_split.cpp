// Planner::perceive() + Planner::plan(): the split the ROS node uses (perception on every
// scan, planning more slowly) must give what update() gives when both run at the same time.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dynamic_gap/planner.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::Disc;
using dynamic_gap::testing::Scene;

namespace {

/// A corridor 3 m wide with a person walking across it, as the robot at `pose` sees it
/// at time t (the person moves at 0.5 m/s along -y).
Scene world_at(double t) {
  Scene s;
  s.segments = {{{-2.0, -1.5}, {9.0, -1.5}}, {{-2.0, 1.5}, {9.0, 1.5}}};
  s.discs = {Disc{{3.0, 1.0 - 0.5 * t}, 0.25}};
  return s;
}

/// The robot drives along +x at 0.3 m/s in this test's world; its odometry pose at t.
Pose2 pose_at(double t) { return Pose2{Vec2(0.3 * t, 0.0), 0.0}; }

PlannerInput input_at(double t) {
  const Pose2 pose = pose_at(t);
  PlannerInput in;
  in.scan = world_at(t).seen_from(pose.position, pose.yaw).full_scan(360);
  in.ego.linear_velocity = Vec2(0.3, 0.0);
  in.odom_pose = pose;
  in.path = {Vec2(7.0, 0.0) - pose.position};
  in.time = t;
  return in;
}

void expect_same(const PlannerOutput& a, const PlannerOutput& b, const std::string& where) {
  EXPECT_EQ(a.status, b.status) << where;
  EXPECT_EQ(a.reason, b.reason) << where;
  // Bit-identical: exact equality, not a tolerance.
  EXPECT_EQ(a.command.linear_velocity, b.command.linear_velocity) << where;
  EXPECT_EQ(a.command.angular_velocity, b.command.angular_velocity) << where;
  EXPECT_EQ(a.switched, b.switched) << where;
  ASSERT_EQ(a.chosen.points.size(), b.chosen.points.size()) << where;
  for (std::size_t i = 0; i < a.chosen.points.size(); ++i) {
    EXPECT_EQ(a.chosen.points[i].position, b.chosen.points[i].position) << where << " point " << i;
  }
  ASSERT_EQ(a.gaps.size(), b.gaps.size()) << where;
  for (std::size_t i = 0; i < a.gaps.size(); ++i) {
    EXPECT_EQ(a.gaps[i].left().track_id, b.gaps[i].left().track_id) << where;
    EXPECT_EQ(a.gaps[i].right().position, b.gaps[i].right().position) << where;
  }
  EXPECT_EQ(a.candidates.size(), b.candidates.size()) << where;
}

}  // namespace

TEST(PlannerSplit, PerceiveThenPlanEqualsUpdate) {
  Planner whole, split;
  int moving = 0;
  for (int k = 0; k < 30; ++k) {
    const PlannerInput in = input_at(0.1 * k);
    const PlannerOutput a = whole.update(in);
    split.perceive(in.scan, in.ego, in.time);
    const PlannerOutput b = split.plan(in.odom_pose, in.path, in.time);
    expect_same(a, b, "cycle " + std::to_string(k));
    if (a.command.linear_velocity.norm() > 0.0) ++moving;
  }
  EXPECT_GT(moving, 20);  // the comparison covered real driving, not only stops
}

TEST(PlannerSplit, PerceptionBetweenPlansKeepsTracking) {
  // Perception at every scan and planning at every third one: the tracks (ids) are those of
  // a planner that perceives every scan, so skipping plans loses no association.
  Planner every, sparse;
  for (int k = 0; k < 12; ++k) {
    const PlannerInput in = input_at(0.1 * k);
    const PlannerOutput a = every.update(in);
    sparse.perceive(in.scan, in.ego, in.time);
    if (k % 3 != 2) continue;
    const PlannerOutput b = sparse.plan(in.odom_pose, in.path, in.time);
    ASSERT_EQ(a.status, Status::Ok) << a.reason;
    ASSERT_EQ(b.status, Status::Ok) << b.reason;
    ASSERT_EQ(a.gaps.size(), b.gaps.size());
    for (std::size_t i = 0; i < a.gaps.size(); ++i) {
      EXPECT_EQ(a.gaps[i].left().track_id, b.gaps[i].left().track_id);
      EXPECT_EQ(a.gaps[i].right().track_id, b.gaps[i].right().track_id);
      EXPECT_EQ(a.gaps[i].left().velocity, b.gaps[i].left().velocity);
    }
  }
}

TEST(PlannerSplit, PlanBeforeAnyScanRefuses) {
  Planner p;
  const PlannerOutput out = p.plan(Pose2{}, {Vec2(3.0, 0.0)}, 0.0);
  EXPECT_EQ(out.status, Status::InvalidScan);
  EXPECT_NE(out.reason.find("no scan perceived yet"), std::string::npos) << out.reason;
  EXPECT_EQ(out.command.linear_velocity, Vec2::Zero());
  EXPECT_FALSE(p.perceived().has_value());
}

TEST(PlannerSplit, PlanEarlierThanTheScanRefusesNamingTheTime) {
  Planner p;
  // Six scans at 10 Hz: after a single one every track is new (sigma_v 0.7-1 m/s) and could
  // reach anything near the robot (scan_propagation.uncertainty_gain); by the sixth the
  // filters have converged (sigma_v below 0.2 m/s).
  for (int k = 5; k < 10; ++k) {
    const PlannerInput before = input_at(0.1 * k);
    ASSERT_EQ(p.perceive(before.scan, before.ego, before.time).status, Status::Ok);
  }
  const PlannerInput in = input_at(1.0);
  EXPECT_EQ(p.perceive(in.scan, in.ego, in.time).status, Status::Ok);
  PlannerOutput out = p.plan(in.odom_pose, in.path, 0.9);
  EXPECT_EQ(out.status, Status::InvalidTime);
  EXPECT_EQ(out.reason, "plan time must be finite and >= the latest scan's time 1 (got 0.9)");
  out = p.plan(in.odom_pose, in.path, std::nan(""));
  EXPECT_EQ(out.status, Status::InvalidTime);
  // A later plan on the same scan is allowed (the node plans between scans).
  out = p.plan(in.odom_pose, in.path, 1.05);
  EXPECT_EQ(out.status, Status::Ok) << out.reason;
  EXPECT_GT(out.command.linear_velocity.x(), 0.0);
}

TEST(PlannerSplit, RefusedScanStopsThePlanWithItsReason) {
  Planner p;
  PlannerInput in = input_at(0.0);
  ASSERT_EQ(p.update(in).status, Status::Ok);
  in = input_at(0.1);
  in.scan.angle_increment = -0.01;
  const PerceptionOutput& seen = p.perceive(in.scan, in.ego, in.time);
  EXPECT_EQ(seen.status, Status::InvalidScan);
  const PlannerOutput out = p.plan(in.odom_pose, in.path, in.time);
  EXPECT_EQ(out.status, Status::InvalidScan);
  EXPECT_EQ(out.reason, seen.reason);
  EXPECT_NE(out.reason.find("angle_increment"), std::string::npos) << out.reason;
  EXPECT_EQ(out.command.linear_velocity, Vec2::Zero());
}

TEST(PlannerSplit, ResetForgetsThePerception) {
  Planner p;
  const PlannerInput in = input_at(0.0);
  p.perceive(in.scan, in.ego, in.time);
  ASSERT_TRUE(p.perceived().has_value());
  EXPECT_FALSE(p.perceived()->raw_gaps.empty());
  p.reset();
  EXPECT_FALSE(p.perceived().has_value());
  EXPECT_EQ(p.plan(in.odom_pose, in.path, in.time).status, Status::InvalidScan);
}
