// propagate_gaps into a caller-owned workspace and tubes (issue 14): no allocation once the
// workspace is warm, and exactly the value-returning function's tubes whatever the workspace
// served before. Scenes are seeded random gaps with crossings, ungaps, static points and
// points shared by two gaps (equal bearings: the tie-breaking of the sort).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "gap_factories.hpp"
#include "dynamic_gap/propagation.hpp"
// Last: its malloc replacements must follow the C library's declarations (Eigen's mm_malloc.h).
#include "allocation_counter.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::CountedAllocations;
using dynamic_gap::testing::kAllocationCounterAvailable;

namespace {

struct Scene {
  std::vector<Gap> gaps;
  bool full_circle = true;
  PropagationConfig config;
};

/// n gaps on increasing random bearings. About a third of the points are static, the others
/// move fast enough to cross their neighbours within the horizon; some Left points are the
/// next gap's Right point (same position); some Left / next Right pairs are one ungap.
Scene random_scene(std::mt19937& rng, int n) {
  // From the engine's output, which the standard fixes (the distributions' algorithms it
  // does not), so that the scenes, and the counts pinned below, are the same everywhere.
  auto unit = [&] { return (static_cast<double>(rng()) + 0.5) / 4294967296.0; };
  auto speed = [&] { return -1.2 + 2.4 * unit(); };
  auto range = [&] { return 0.6 + 4.4 * unit(); };
  Scene s;
  s.full_circle = unit() < 0.6;
  const double span = s.full_circle ? kTwoPi : 4.0;
  std::vector<double> bearings(2 * n);
  for (double& b : bearings) b = -0.5 * span + span * unit();
  std::sort(bearings.begin(), bearings.end());
  auto velocity = [&] { return unit() < 0.35 ? Vec2(Vec2::Zero()) : Vec2(speed(), speed()); };
  long track = 0;
  for (int g = 0; g < n; ++g) {
    GapPoint r =
        dynamic_gap::testing::polar_gap_point(range(), bearings[2 * g], velocity(), track++);
    if (g > 0 && unit() < 0.2) {  // shares the previous gap's Left point
      const GapPoint& l = s.gaps.back().left();
      r = dynamic_gap::testing::gap_point_at(l.position, l.velocity, track++);
    }
    if (g > 0 && unit() < 0.25) {  // the previous Left point and this Right point: one ungap
      s.gaps.back().left().ungap_id = g;
      r.ungap_id = g;
    }
    const GapPoint l =
        dynamic_gap::testing::polar_gap_point(range(), bearings[2 * g + 1], velocity(), track++);
    const GapKind kind = unit() < 0.5 ? GapKind::Radial : GapKind::Swept;
    s.gaps.push_back(dynamic_gap::testing::make_gap(r, l, kind));
  }
  const double choice = unit();
  if (choice < 0.15) s.config.truncate_at_first_change = true;
  if (choice > 0.85) {
    s.config.horizon = 3.0;
    s.config.step = 0.25;
    s.config.event_tolerance = 1e-4;
  }
  return s;
}

/// A scene with events in most steps of its first seconds: six gaps whose points cross.
Scene busy_scene() {
  std::mt19937 rng(7);
  Scene s = random_scene(rng, 6);
  s.full_circle = true;
  s.config = PropagationConfig{};
  return s;
}

void expect_same_point(const GapPoint& a, const GapPoint& b) {
  EXPECT_EQ(a.beam, b.beam);
  EXPECT_EQ(a.range, b.range);
  EXPECT_EQ(a.bearing, b.bearing);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.track_id, b.track_id);
  EXPECT_EQ(a.ungap_id, b.ungap_id);
}

/// Bit for bit: every segment's gap, start, lifespan and availability.
void expect_same_tubes(const std::vector<GapTube>& expected, const std::vector<GapTube>& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE("tube " + std::to_string(i));
    EXPECT_EQ(expected[i].source, actual[i].source);
    EXPECT_EQ(expected[i].truncated, actual[i].truncated);
    ASSERT_EQ(expected[i].segments.size(), actual[i].segments.size());
    for (std::size_t k = 0; k < expected[i].segments.size(); ++k) {
      const TubeSegment &e = expected[i].segments[k], &a = actual[i].segments[k];
      EXPECT_EQ(e.start, a.start);
      EXPECT_EQ(e.lifespan, a.lifespan);
      EXPECT_EQ(e.available, a.available);
      EXPECT_EQ(e.gap.kind, a.gap.kind);
      for (Side side : kSides) expect_same_point(e.gap.point(side), a.gap.point(side));
    }
  }
}

}  // namespace

TEST(PropagationWorkspace, WarmWorkspaceAllocatesNothing) {
  if (!kAllocationCounterAvailable) GTEST_SKIP() << "AddressSanitizer owns malloc";
  const Scene busy = busy_scene();
  std::mt19937 rng(3);
  const Scene small = random_scene(rng, 2);
  PropagationWorkspace workspace;
  std::vector<GapTube> tubes;
  propagate_gaps(busy.gaps, busy.full_circle, busy.config, workspace, tubes);
  const std::vector<GapTube> first = tubes;
  ASSERT_GT(first[0].segments.size() + first[1].segments.size() + first[2].segments.size(), 3u)
      << "the scene should have events (bisections) to exercise";
  {
    CountedAllocations counted;
    propagate_gaps(busy.gaps, busy.full_circle, busy.config, workspace, tubes);
    EXPECT_EQ(counted.count(), 0);
  }
  expect_same_tubes(first, tubes);
  // Fewer gaps, then as many again: the tubes beyond the smaller count keep their buffers.
  propagate_gaps(small.gaps, small.full_circle, small.config, workspace, tubes);
  {
    CountedAllocations counted;
    propagate_gaps(busy.gaps, busy.full_circle, busy.config, workspace, tubes);
    EXPECT_EQ(counted.count(), 0);
  }
  expect_same_tubes(first, tubes);
}

// Property: one workspace and one tube vector reused over 400 varied scenes (1 to 12 gaps,
// full and partial fields of view, both modes, two step sizes) give exactly what the
// value-returning function gives on fresh state; the totals over all tubes are pinned to
// those of the implementation before the workspace.
TEST(PropagationWorkspace, ReusedWorkspaceGivesTheFreshResult) {
  std::mt19937 rng(2024);
  PropagationWorkspace workspace;
  std::vector<GapTube> tubes;
  std::size_t segments = 0, closed = 0;
  double starts = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Scene s = random_scene(rng, 1 + trial % 12);
    const std::vector<GapTube> fresh = propagate_gaps(s.gaps, s.full_circle, s.config);
    propagate_gaps(s.gaps, s.full_circle, s.config, workspace, tubes);
    expect_same_tubes(fresh, tubes);
    for (const GapTube& t : fresh) {
      segments += t.segments.size();
      for (const TubeSegment& seg : t.segments) {
        closed += seg.available ? 0 : 1;
        starts += seg.start;
      }
    }
  }
  // What the implementation before the workspace (commit 143b3d2) gave on these scenes, with
  // the bearings of accurate_atan2 instead of std::atan2 (issue 14; 9479, 4022 and
  // 12532.512097168 with std::atan2). The tubes of 46 of the 400 scenes differ, and in each
  // the first difference is the order of a shared point's two copies, which lie an ulp apart
  // (gap_point_at rebuilds the position from its range and bearing): the two functions'
  // bearings of them differ in the last bit, which orders them (equal bearings put the Left
  // point first), and the tubes follow the other order from there on.
  EXPECT_EQ(segments, 9490u);
  EXPECT_EQ(closed, 4027u);
  EXPECT_NEAR(starts, 12539.487780761716, 1e-6);
}

TEST(PropagationWorkspace, EmptyInputEmptiesTheTubes) {
  const Scene busy = busy_scene();
  PropagationWorkspace workspace;
  std::vector<GapTube> tubes;
  propagate_gaps(busy.gaps, busy.full_circle, busy.config, workspace, tubes);
  propagate_gaps({}, true, PropagationConfig{}, workspace, tubes);
  EXPECT_TRUE(tubes.empty());
}
