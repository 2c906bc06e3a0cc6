// MarkerArray building: one namespace per kind, exact geometry, switches honoured.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "dynamic_gap_ros/markers.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap_ros;
using dynamic_gap::Vec2;
using visualization_msgs::Marker;

namespace {

std::map<std::string, std::vector<const Marker*>> by_namespace(const visualization_msgs::MarkerArray& a) {
  std::map<std::string, std::vector<const Marker*>> out;
  for (const Marker& m : a.markers) out[m.ns].push_back(&m);
  return out;
}

dynamic_gap::Gap gap(const Vec2& right, const Vec2& left) {
  dynamic_gap::Gap g;
  g.right().position = right;
  g.left().position = left;
  return g;
}

/// A real cycle: the planner in a room with an opening ahead, after 1 s of scans at 10 Hz
/// (the first cycles see only unconverged tracks, whose reach makes the doorway unsafe, as
/// at a robot's start-up).
dynamic_gap::PlannerOutput planned() {
  dynamic_gap::testing::Scene s;
  s.segments = {{{-1.5, -2.5}, {6.5, -2.5}}, {{6.5, -2.5}, {6.5, 2.5}}, {{6.5, 2.5}, {-1.5, 2.5}},
                {{-1.5, 2.5}, {-1.5, -2.5}}, {{2.0, -2.5}, {2.0, -0.5}}, {{2.0, 0.5}, {2.0, 2.5}}};
  dynamic_gap::Planner p;
  dynamic_gap::PlannerInput in;
  in.scan = s.full_scan(512);
  in.path = {Vec2(4.0, 0.0)};
  dynamic_gap::PlannerOutput out;
  for (int k = 0; k <= 10; ++k) {
    in.time = 0.1 * k;
    out = p.update(in);
  }
  return out;
}

}  // namespace

TEST(Markers, HandBuiltOutputGivesExactGeometry) {
  dynamic_gap::PlannerOutput out;
  out.raw_gaps = {gap(Vec2(1.0, 0.0), Vec2(0.0, 1.0))};
  out.gaps = out.raw_gaps;
  out.gaps[0].right().velocity = Vec2(0.5, 0.0);
  dynamic_gap::GapTube tube;
  tube.segments.push_back({gap(Vec2(1, 0), Vec2(0, 1)), 0.0, 1.0, true});
  tube.segments.push_back({gap(Vec2(2, 0), Vec2(0, 2)), 1.0, 4.0, true});
  out.tubes = {tube};
  out.feasibility.resize(1);
  out.feasibility[0].feasible = true;
  out.feasibility[0].goal.position = Vec2(0.5, 0.5);
  out.chosen.points = {{0.0, Vec2(0, 0), 0.0, Vec2::Zero()}, {1.0, Vec2(0.4, 0.4), 0.0, Vec2::Zero()}};
  out.waypoint = Vec2(3.0, 0.0);

  const visualization_msgs::MarkerArray a = build_markers(out, MarkerSwitches{}, "base_link", ros::Time(12.5));
  ASSERT_FALSE(a.markers.empty());
  EXPECT_EQ(a.markers.front().action, Marker::DELETEALL);
  auto ns = by_namespace(a);
  ASSERT_EQ(ns["raw_gaps"].size(), 1u);
  const Marker& raw = *ns["raw_gaps"][0];
  EXPECT_EQ(raw.type, Marker::LINE_LIST);
  EXPECT_EQ(raw.header.frame_id, "base_link");
  EXPECT_EQ(raw.header.stamp, ros::Time(12.5));
  ASSERT_EQ(raw.points.size(), 2u);
  EXPECT_EQ(raw.points[0].x, 1.0);  // right end first
  EXPECT_EQ(raw.points[1].y, 1.0);
  // The right point's velocity: a line to where it is in one second.
  const Marker& vel = *ns["gap_velocities"][0];
  EXPECT_EQ(vel.points[1].x, 1.5);
  // The tube's second gap, predicted at t = 1 s, drawn kTubeTimeScale higher.
  const Marker& t = *ns["tubes"][0];
  ASSERT_EQ(t.points.size(), 4u);
  EXPECT_EQ(t.points[2].x, 2.0);
  EXPECT_DOUBLE_EQ(t.points[2].z, 1.0 * kTubeTimeScale);
  EXPECT_EQ(ns["goals"][0]->points.at(0).x, 0.5);
  EXPECT_EQ(ns["waypoint"][0]->pose.position.x, 3.0);
  EXPECT_EQ(ns["chosen"][0]->points.size(), 2u);
}

TEST(Markers, EveryKindOfARealCycleAndTheSwitches) {
  const dynamic_gap::PlannerOutput out = planned();
  ASSERT_EQ(out.status, dynamic_gap::Status::Ok) << out.reason;
  ASSERT_FALSE(out.candidates.empty());
  auto ns = by_namespace(build_markers(out, MarkerSwitches{}, "base_link", ros::Time(1.0)));
  for (const char* kind : {"raw_gaps", "simplified_gaps", "manipulated_gaps", "tubes", "goals", "candidates", "chosen"}) {
    EXPECT_FALSE(ns[kind].empty()) << kind;
  }
  EXPECT_EQ(ns["raw_gaps"][0]->points.size(), 2 * out.raw_gaps.size());
  EXPECT_EQ(ns["candidates"].size(), out.candidates.size());

  MarkerSwitches some;
  some.candidates = false;
  some.raw_gaps = false;
  ns = by_namespace(build_markers(out, some, "base_link", ros::Time(1.0)));
  EXPECT_EQ(ns.count("candidates"), 0u);
  EXPECT_EQ(ns.count("raw_gaps"), 0u);
  EXPECT_EQ(ns.count("chosen"), 1u);

  MarkerSwitches off;
  off.enabled = false;
  const visualization_msgs::MarkerArray none = build_markers(out, off, "base_link", ros::Time(1.0));
  ASSERT_EQ(none.markers.size(), 1u);  // only the DELETEALL that clears RViz
  EXPECT_EQ(none.markers[0].action, Marker::DELETEALL);
}
