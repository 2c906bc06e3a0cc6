// Gap propagation [paper: Gap Propagation, Algorithms 1-2]. Scenes are built by hand from
// points that move along lines x = const, so that two points share a bearing when
// y_a(t) / x_a = y_b(t) / x_b, which is linear in t: every lifespan below is derived in
// closed form in the comment next to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "gap_factories.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/propagation.hpp"

using namespace dynamic_gap;

namespace {
GapPoint pt(const Vec2& p, const Vec2& v, long track, long ungap = -1) {
  return dynamic_gap::testing::gap_point_at(p, v, track, ungap);
}
Gap gap(const GapPoint& right, const GapPoint& left) {
  return dynamic_gap::testing::make_gap(right, left, GapKind::Swept);
}
PropagationConfig fine(double horizon = 5.0) {
  PropagationConfig c;
  c.horizon = horizon;
  c.event_tolerance = 1e-7;
  return c;
}
constexpr double kTol = 1e-6;
const Vec2 kStill = Vec2::Zero();

/// One gap at range 2, bearings -0.3 / +0.3; the right point moves +y (counter-clockwise),
/// the left one -y, each at 0.5 m/s. They share a bearing when both reach y = 0:
/// y_r(t) = -2 sin(0.3) + 0.5 t = 0 -> t_c = 4 sin(0.3).
std::vector<Gap> crossing_pair() {
  return {gap(pt(polar_point(2.0, -0.3), {0.0, 0.5}, 10), pt(polar_point(2.0, 0.3), {0.0, -0.5}, 11))};
}
const double kCrossing = 4.0 * std::sin(0.3);  // 1.18208 s

/// Two agents passing each other in front of the robot, partial field of view.
/// Agent 1 at x = 2, y in [y1 - 0.2, y1 + 0.2], y1 = -1 + 0.5 t (ungap 0);
/// agent 2 at x = 3, y in [y2 - 0.2, y2 + 0.2], y2 = 1.5 - 0.75 t (ungap 1).
/// Gaps: 0 = (static point 4 @ -1.5, agent 1 bottom), A = (agent 1 top, agent 2 bottom),
///       1 = (agent 2 top, static point 4 @ +1.5).
/// Events (equal bearings, 3 y_a = 2 y_b for a point a of agent 1 and b of agent 2):
///   agent 1 top / agent 2 bottom: 3(-0.8 + 0.5t) = 2(1.3 - 0.75t) -> t = 5/3   (A closes)
///   agent 1 top / agent 2 top:    3(-0.8 + 0.5t) = 2(1.7 - 0.75t) -> t = 5.8/3
///   agent 1 bot / agent 2 bottom: 3(-1.2 + 0.5t) = 2(1.3 - 0.75t) -> t = 6.2/3 (A's points change)
///   agent 1 bot / agent 2 top:    3(-1.2 + 0.5t) = 2(1.7 - 0.75t) -> t = 7/3   (A reopens)
std::vector<Gap> passing_agents() {
  const Vec2 v1(0.0, 0.5), v2(0.0, -0.75);
  const GapPoint a1_bottom = pt({2.0, -1.2}, v1, 1, 0), a1_top = pt({2.0, -0.8}, v1, 2, 0);
  const GapPoint a2_bottom = pt({3.0, 1.3}, v2, 3, 1), a2_top = pt({3.0, 1.7}, v2, 4, 1);
  return {gap(pt(polar_point(4.0, -1.5), Vec2::Zero(), 0), a1_bottom), gap(a1_top, a2_bottom),
          gap(a2_top, pt(polar_point(4.0, 1.5), Vec2::Zero(), 5))};
}

void expect_segment(const TubeSegment& s, double start, double lifespan, bool available,
                    long right_track, long left_track, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_NEAR(s.start, start, kTol);
  EXPECT_NEAR(s.lifespan, lifespan, kTol);
  EXPECT_EQ(s.available, available);
  EXPECT_EQ(s.gap.right().track_id, right_track);
  EXPECT_EQ(s.gap.left().track_id, left_track);
}

/// Positions of a segment's points are the t = 0 points moved to the segment start, with
/// their t = 0 (gap-only) velocities.
void expect_state_at_start(const TubeSegment& s, const std::vector<Gap>& input) {
  for (Side side : kSides) {
    const GapPoint& p = s.gap.point(side);
    bool found = false;
    for (const Gap& g : input) {
      for (Side s0 : kSides) {
        const GapPoint& q = g.point(s0);
        if (q.track_id != p.track_id) continue;
        found = true;
        EXPECT_EQ(s0, side);
        EXPECT_NEAR((p.position - (q.position + q.velocity * s.start)).norm(), 0.0, 1e-12);
        EXPECT_EQ(p.velocity, q.velocity);
        EXPECT_NEAR(p.bearing, bearing_of(p.position), 1e-15);
        EXPECT_NEAR(p.range, p.position.norm(), 1e-15);
      }
    }
    EXPECT_TRUE(found);
  }
}
}  // namespace

TEST(PropagationConfig, InvalidFieldsNameFieldAndValue) {
  EXPECT_NO_THROW(PropagationConfig{}.validate());
  auto message = [](const PropagationConfig& c) {
    try {
      c.validate();
    } catch (const InvalidConfig& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  PropagationConfig c;
  c.horizon = -1.0;
  EXPECT_EQ(message(c), "propagation.horizon must be finite and > 0 (got -1)");
  c = {};
  c.step = 0.0;
  EXPECT_NE(message(c).find("propagation.step"), std::string::npos);
  c = {};
  c.step = 6.0;  // longer than the horizon
  EXPECT_NE(message(c).find("propagation.step"), std::string::npos);
  c = {};
  c.event_tolerance = std::nan("");
  EXPECT_NE(message(c).find("propagation.event_tolerance"), std::string::npos);
  EXPECT_THROW(propagate_gaps(crossing_pair(), false, c), InvalidConfig);
}

TEST(Propagation, RejectsNonFiniteInput) {
  std::vector<Gap> g = crossing_pair();
  g[0].left().velocity.x() = std::nan("");
  EXPECT_THROW(propagate_gaps(g, false), InvalidInput);
}

TEST(Propagation, PointMovesWithItsGapOnlyVelocity) {
  const GapPoint p = pt({1.0, 0.0}, {0.0, 1.0}, 7, 3);
  const GapPoint q = propagate_point(p, 1.0);
  EXPECT_NEAR((q.position - Vec2(1.0, 1.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(q.range, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(q.bearing, kPi / 4, 1e-15);
  EXPECT_EQ(q.velocity, p.velocity);
  EXPECT_EQ(q.track_id, 7);
  EXPECT_EQ(q.ungap_id, 3);
}

TEST(Propagation, EmptyInputGivesNoTubes) { EXPECT_TRUE(propagate_gaps({}, true).empty()); }

// Property [STYLE: propagation at t = 0 equals the input]: random non-overlapping gaps.
// Static ones give one available segment over the whole horizon, unchanged; moving ones
// start with the input gap itself and keep every velocity (none is zeroed).
TEST(Propagation, SeededRandomGapsStartAsTheInput) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> bearing(-kPi + 0.01, kPi - 0.01), range(0.8, 5.0),
      speed(-0.8, 0.8);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 5;
    std::vector<double> b(2 * n);
    for (double& x : b) x = bearing(rng);
    std::sort(b.begin(), b.end());
    const bool moving = trial % 2 == 1;
    const bool full = trial % 4 < 2;
    std::vector<Gap> gaps;
    long id = 0;
    for (int g = 0; g < n; ++g) {
      auto v = [&] { return moving ? Vec2(speed(rng), speed(rng)) : Vec2::Zero(); };
      const GapPoint r = pt(polar_point(range(rng), b[2 * g]), v(), id++);
      const GapPoint l = pt(polar_point(range(rng), b[2 * g + 1]), v(), id++);
      gaps.push_back(gap(r, l));
    }
    const std::vector<GapTube> tubes = propagate_gaps(gaps, full);
    ASSERT_EQ(tubes.size(), gaps.size());
    for (std::size_t g = 0; g < tubes.size(); ++g) {
      SCOPED_TRACE("trial " + std::to_string(trial) + " gap " + std::to_string(g));
      const GapTube& t = tubes[g];
      EXPECT_EQ(t.source, g);
      EXPECT_FALSE(t.truncated);
      ASSERT_FALSE(t.segments.empty());
      const TubeSegment& s0 = t.segments.front();
      EXPECT_EQ(s0.start, 0.0);
      EXPECT_TRUE(s0.available);
      for (Side s : kSides) {
        EXPECT_EQ(s0.gap.point(s).position, gaps[g].point(s).position);
        EXPECT_EQ(s0.gap.point(s).velocity, gaps[g].point(s).velocity);
      }
      EXPECT_NEAR(t.horizon(), 5.0, 1e-9);
      double start = 0.0;
      for (const TubeSegment& s : t.segments) {
        EXPECT_NEAR(s.start, start, 1e-9);
        EXPECT_GT(s.lifespan, 0.0);
        start += s.lifespan;
        expect_state_at_start(s, gaps);
      }
      if (!moving) {
        EXPECT_EQ(t.segments.size(), 1u);
        EXPECT_DOUBLE_EQ(s0.lifespan, 5.0);
      }
    }
  }
}

TEST(Propagation, CrossingPointsCloseTheGap) {
  for (bool full : {false, true}) {
    SCOPED_TRACE(full ? "full circle" : "partial field of view");
    const std::vector<GapTube> tubes = propagate_gaps(crossing_pair(), full, fine());
    ASSERT_EQ(tubes.size(), 1u);
    ASSERT_EQ(tubes[0].segments.size(), 2u);
    expect_segment(tubes[0].segments[0], 0.0, kCrossing, true, 10, 11, "open");
    expect_segment(tubes[0].segments[1], kCrossing, 5.0 - kCrossing, false, 10, 11, "closed");
    // The closed gap keeps the points' velocities: they go on moving apart behind each other.
    const TubeSegment& closed = tubes[0].segments[1];
    EXPECT_EQ(closed.gap.right().velocity, Vec2(0.0, 0.5));
    EXPECT_EQ(closed.gap.left().velocity, Vec2(0.0, -0.5));
    EXPECT_NEAR(closed.gap.right().position.y(), 0.0, 1e-6);
    expect_state_at_start(closed, crossing_pair());
  }
}

// Why the obstacle-arc check exists: Algorithm 2 alone reads the two crossed ends of the only
// gap of a full circle as an open gap all the way round behind the robot.
TEST(Propagation, AlgorithmTwoAloneReadsCrossedFullCircleGapAsOpen) {
  const std::vector<PropagatedGap> partial = extract_propagated_gaps(crossing_pair(), 2.0, false);
  ASSERT_EQ(partial.size(), 1u);
  EXPECT_FALSE(partial[0].available);
  const std::vector<PropagatedGap> full = extract_propagated_gaps(crossing_pair(), 2.0, true);
  ASSERT_EQ(full.size(), 1u);
  EXPECT_TRUE(full[0].available);
  EXPECT_EQ(full[0].right, 0u);
  EXPECT_EQ(full[0].left, 1u);
}

TEST(Propagation, ExtractionSkipsUngapsAndBreaksOnSameSide) {
  // R0 L0 | R1 L1 at t = 0; ids 0..3. The obstacle L0 -> R1 is an ungap: never a closed gap.
  std::vector<Gap> g = {gap(pt(polar_point(3, -1.0), kStill, 0), pt(polar_point(3, -0.5), kStill, 1, 0)),
                        gap(pt(polar_point(3, 0.5), kStill, 2, 0), pt(polar_point(3, 1.0), kStill, 3))};
  std::vector<PropagatedGap> e = extract_propagated_gaps(g, 0.0, false);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_TRUE(e[0].available && e[0].right == 0 && e[0].left == 1);
  EXPECT_TRUE(e[1].available && e[1].right == 2 && e[1].left == 3);
  // Nested: R0 R1 L1 L0 -> R0 meets R1 first and gives way; R1 -> L1 is the open gap.
  g = {gap(pt(polar_point(3, -1.0), kStill, 0), pt(polar_point(3, 1.0), kStill, 1)),
       gap(pt(polar_point(2, -0.2), kStill, 2), pt(polar_point(2, 0.2), kStill, 3))};
  e = extract_propagated_gaps(g, 0.0, false);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(e[0].available && e[0].right == 2 && e[0].left == 3);
}

// At 5.8/3 agent 1's top passes agent 2's top: agent 2's bearings then lie inside agent 1's,
// so agent 1 (nearer) hides agent 2 and its top bounds the upper opening; gap 1 changes its
// right point to agent 1's top there. (Algorithm 2 read counter-clockwise from one end kept
// agent 2's top until 6.2/3, and its mirror image changed at 5.8/3: the extraction now pairs
// neighbours, which reads the same both ways.) A stays closed on its own points meanwhile.
TEST(Propagation, PassingAgentsCloseChangeAndReopen) {
  const std::vector<Gap> in = passing_agents();
  const std::vector<GapTube> tubes = propagate_gaps(in, false, fine());
  ASSERT_EQ(tubes.size(), 3u);
  const GapTube& a = tubes[1];
  ASSERT_EQ(a.segments.size(), 4u);
  expect_segment(a.segments[0], 0.0, 5.0 / 3, true, 2, 3, "A open");
  expect_segment(a.segments[1], 5.0 / 3, 6.2 / 3 - 5.0 / 3, false, 2, 3, "A closed");
  // Agent 1's bottom passes agent 2's bottom: A stays closed but is now bounded by agent 1's
  // bottom (Left) and agent 2's top (Right) [paper Fig. closing and reopening, t = k].
  expect_segment(a.segments[2], 6.2 / 3, 7.0 / 3 - 6.2 / 3, false, 4, 1, "A closed, new points");
  // Agent 1 has passed agent 2 completely: the gap between them reopens.
  expect_segment(a.segments[3], 7.0 / 3, 5.0 - 7.0 / 3, true, 4, 1, "A reopened");
  for (const TubeSegment& s : a.segments) expect_state_at_start(s, in);

  // The outer gaps change points at 6.2/3 (agent 2 is now the lower one) but stay open.
  ASSERT_EQ(tubes[0].segments.size(), 2u);
  expect_segment(tubes[0].segments[0], 0.0, 6.2 / 3, true, 0, 1, "0 open");
  expect_segment(tubes[0].segments[1], 6.2 / 3, 5.0 - 6.2 / 3, true, 0, 3, "0 new left");
  ASSERT_EQ(tubes[2].segments.size(), 2u);
  expect_segment(tubes[2].segments[0], 0.0, 5.8 / 3, true, 4, 5, "1 open");
  expect_segment(tubes[2].segments[1], 5.8 / 3, 5.0 - 5.8 / 3, true, 2, 5, "1 new right");
}

TEST(Propagation, EarlierVersionTruncatesAtFirstChange) {
  PropagationConfig c = fine();
  c.truncate_at_first_change = true;
  const std::vector<GapTube> tubes = propagate_gaps(passing_agents(), false, c);
  ASSERT_EQ(tubes.size(), 3u);
  for (const GapTube& t : tubes) {
    EXPECT_TRUE(t.truncated);
    ASSERT_EQ(t.segments.size(), 1u);
    EXPECT_TRUE(t.segments[0].available);
  }
  EXPECT_NEAR(tubes[1].segments[0].lifespan, 5.0 / 3, kTol);
  EXPECT_NEAR(tubes[0].segments[0].lifespan, 6.2 / 3, kTol);
  // A gap that never changes is not truncated.
  std::vector<Gap> one = {gap(pt(polar_point(2, -0.3), kStill, 0), pt(polar_point(2, 0.3), kStill, 1))};
  const std::vector<GapTube> s = propagate_gaps(one, true, c);
  EXPECT_FALSE(s[0].truncated);
  EXPECT_DOUBLE_EQ(s[0].segments[0].lifespan, 5.0);
}

// A third, nearer agent (ungap 0, at range 2, moving +y at 0.5 m/s) passes in front of a
// static opening A = (4 @ -0.4, 4 @ 0.4). Partial field of view, four gaps:
//   X = (4 @ -1.4, agent bottom 2 @ -1.1), Y = (agent top 2 @ -0.9, 4 @ -0.6), A, Z = (4 @ 0.6, 4 @ 1.4).
// The agent's top (x = 2 cos 0.9) reaches bearing b at t = (2 sin 0.9 + 2 cos 0.9 tan b) / 0.5:
//   b = -0.6 (Y's left point): Y closes;  b = -0.4 (A's right point): A is interrupted, its
//   right point becomes the agent's top. The agent's bottom reaches -0.6 only at 2.32 s,
//   after the 2.2 s horizon used here.
namespace {
std::vector<Gap> interrupting_agent() {
  const Vec2 v(0.0, 0.5);
  return {gap(pt(polar_point(4, -1.4), kStill, 0), pt(polar_point(2, -1.1), v, 1, 0)),
          gap(pt(polar_point(2, -0.9), v, 2, 0), pt(polar_point(4, -0.6), kStill, 3)),
          gap(pt(polar_point(4, -0.4), kStill, 4), pt(polar_point(4, 0.4), kStill, 5)),
          gap(pt(polar_point(4, 0.6), kStill, 6), pt(polar_point(4, 1.4), kStill, 7))};
}
}  // namespace

TEST(Propagation, ThirdAgentInterruptsTheGap) {
  const std::vector<Gap> in = interrupting_agent();
  auto reach = [](double b) { return (2 * std::sin(0.9) + 2 * std::cos(0.9) * std::tan(b)) / 0.5; };
  const double t_close = reach(-0.6), t_interrupt = reach(-0.4);  // 1.43224 s, 2.08205 s
  EXPECT_NEAR(t_close, 1.43224, 1e-5);
  EXPECT_NEAR(t_interrupt, 2.08205, 1e-5);
  const double T = 2.2;
  const std::vector<GapTube> tubes = propagate_gaps(in, false, fine(T));
  ASSERT_EQ(tubes.size(), 4u);
  const GapTube& a = tubes[2];
  ASSERT_EQ(a.segments.size(), 2u);
  expect_segment(a.segments[0], 0.0, t_interrupt, true, 4, 5, "A open");
  expect_segment(a.segments[1], t_interrupt, T - t_interrupt, true, 2, 5, "A interrupted");
  expect_state_at_start(a.segments[1], in);
  const GapTube& y = tubes[1];
  ASSERT_EQ(y.segments.size(), 3u);
  expect_segment(y.segments[0], 0.0, t_close, true, 2, 3, "Y open");
  expect_segment(y.segments[1], t_close, t_interrupt - t_close, false, 2, 3, "Y closed");
  expect_segment(y.segments[2], t_interrupt, T - t_interrupt, false, 4, 3, "Y closed, new points");
  EXPECT_EQ(tubes[0].segments.size(), 1u);
  EXPECT_EQ(tubes[3].segments.size(), 1u);
}

// The same two agents on a full circle without the static points: A (in front) and B (the
// rest of the circle, from agent 2's top round behind the robot to agent 1's bottom). Tubes
// follow point identities (the association cost of a gap with itself is ~0). From 5.8/3 to
// 6.2/3 agent 1 covers agent 2's bearings and the only neighbours of other sides are agent
// 1's own two ends (one ungap): no gap is read, and both tubes are closed on their points
// (conservative: the free arc behind is bounded by one agent's ends). From 6.2/3 the pair of
// A's points is the open gap behind the robot and the pair of B's points is the closed one in
// front, which reopens at 7/3.
TEST(Propagation, FullCirclePassingAgentsFollowPointIdentities) {
  const std::vector<Gap> three = passing_agents();
  const std::vector<Gap> in = {three[1], gap(three[2].right(), three[0].left())};
  const std::vector<GapTube> tubes = propagate_gaps(in, true, fine());
  ASSERT_EQ(tubes.size(), 2u);
  const GapTube& a = tubes[0];
  ASSERT_EQ(a.segments.size(), 3u);
  expect_segment(a.segments[0], 0.0, 5.0 / 3, true, 2, 3, "A open");
  expect_segment(a.segments[1], 5.0 / 3, 6.2 / 3 - 5.0 / 3, false, 2, 3, "A closed");
  expect_segment(a.segments[2], 6.2 / 3, 5.0 - 6.2 / 3, true, 2, 3, "A's points open behind");
  EXPECT_GT(a.segments[2].gap.angular_span(), kPi);
  const GapTube& b = tubes[1];
  ASSERT_EQ(b.segments.size(), 3u);
  expect_segment(b.segments[0], 0.0, 5.8 / 3, true, 4, 1, "B open");
  expect_segment(b.segments[1], 5.8 / 3, 7.0 / 3 - 5.8 / 3, false, 4, 1, "B's points closed");
  expect_segment(b.segments[2], 7.0 / 3, 5.0 - 7.0 / 3, true, 4, 1, "B's points reopen in front");
  EXPECT_LT(b.segments[2].gap.angular_span(), kPi);
}

// Mirror [STYLE: write each side once]: reflecting the interrupting scene about the x axis
// swaps Right and Left and gives the same event times (see also the extraction's mirror
// tests below).
TEST(Propagation, MirroredSceneGivesMirroredTubes) {
  auto mirror = [](const GapPoint& p) {
    return pt({p.position.x(), -p.position.y()}, {p.velocity.x(), -p.velocity.y()}, p.track_id,
              p.ungap_id);
  };
  const std::vector<Gap> in = interrupting_agent();
  std::vector<Gap> m;
  for (auto it = in.rbegin(); it != in.rend(); ++it) m.push_back(gap(mirror(it->left()), mirror(it->right())));
  const std::vector<GapTube> a = propagate_gaps(in, false, fine(2.2));
  const std::vector<GapTube> b = propagate_gaps(m, false, fine(2.2));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const GapTube& ta = a[i];
    const GapTube& tb = b[b.size() - 1 - i];
    ASSERT_EQ(ta.segments.size(), tb.segments.size());
    for (std::size_t k = 0; k < ta.segments.size(); ++k) {
      EXPECT_NEAR(ta.segments[k].start, tb.segments[k].start, kTol);
      EXPECT_EQ(ta.segments[k].available, tb.segments[k].available);
      EXPECT_EQ(ta.segments[k].gap.right().track_id, tb.segments[k].gap.left().track_id);
      EXPECT_EQ(ta.segments[k].gap.left().track_id, tb.segments[k].gap.right().track_id);
    }
  }
}

// --- mirror symmetry of the extraction (Algorithm 2) ---------------------------------------

namespace {
GapPoint reflected(const GapPoint& p) {
  return pt({p.position.x(), -p.position.y()}, {p.velocity.x(), -p.velocity.y()}, p.track_id,
            p.ungap_id);
}
/// The scene reflected about the x axis: each gap (right, left) becomes (left', right') and
/// the list is reversed, so that the gap of index g is the image of the gap of index n-1-g.
std::vector<Gap> reflected(const std::vector<Gap>& in) {
  std::vector<Gap> m;
  for (auto it = in.rbegin(); it != in.rend(); ++it) m.push_back(gap(reflected(it->left()), reflected(it->right())));
  return m;
}
/// Point id (2 g + side) of the image of point id in the reflected list of n gaps.
std::size_t reflected_id(std::size_t id, std::size_t n) { return 2 * (n - 1 - id / 2) + (1 - id % 2); }

/// The extracted gaps as (right id, left id, available), sorted, in the original's ids.
std::vector<std::array<std::size_t, 3>> extracted(const std::vector<Gap>& g, double t, bool full,
                                                 bool mirrored) {
  std::vector<std::array<std::size_t, 3>> out;
  for (const PropagatedGap& e : extract_propagated_gaps(g, t, full)) {
    if (mirrored) {
      out.push_back({reflected_id(e.left, g.size()), reflected_id(e.right, g.size()), e.available});
    } else {
      out.push_back({e.right, e.left, e.available});
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

// Seen at 3.1 s in the propagation of the recorded cycle below, reduced to static points:
// counter-clockwise L5 R0 L3 L1 R2 R4 (ids 2 g + side) with L1 -> R2 an ungap (an obstacle).
// The neighbouring pairs are R0 -> L3 (open) and R4 -> L5 (open, across -pi); L1 and R2
// bound the obstacle and form no gap. Algorithm 2 read counter-clockwise from R0 also let L1
// look past R2 and pair with R4 (closed), and then R2 look past the taken R4 and pair with L5
// (open, with R4 inside it); read from the mirrored scan the same points gave the two open
// gaps only. Pairs of neighbours are the same in both directions.
TEST(Propagation, ExtractionPairsNeighboursInEitherDirection) {
  const std::vector<Gap> g = {
      gap(pt(polar_point(3, -0.80), kStill, 0), pt(polar_point(2, -0.29), kStill, 1, 0)),
      gap(pt(polar_point(2, 0.09), kStill, 2, 0), pt(polar_point(3, -0.39), kStill, 3)),
      gap(pt(polar_point(3, 1.59), kStill, 4), pt(polar_point(3, -2.75), kStill, 5))};
  const std::vector<std::array<std::size_t, 3>> expected = {{{0, 3, 1}}, {{4, 5, 1}}};
  EXPECT_EQ(extracted(g, 0.0, true, false), expected);
  EXPECT_EQ(extracted(reflected(g), 0.0, true, true), expected);
}

// Seeded property: any set of points, in any order of sides and with ungaps between
// neighbouring gaps, extracts to the reflection of what its mirror image extracts.
TEST(Propagation, ExtractionOfAMirroredSceneIsMirrored) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> bearing(-kPi + 1e-3, kPi - 1e-3), range(0.5, 5.0);
  int differing = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial % 6);
    std::vector<Gap> g;
    for (std::size_t k = 0; k < n; ++k) {
      g.push_back(gap(pt(polar_point(range(rng), bearing(rng)), kStill, static_cast<long>(2 * k)),
                      pt(polar_point(range(rng), bearing(rng)), kStill, static_cast<long>(2 * k + 1))));
    }
    for (std::size_t k = 0; k + 1 < n; ++k) {  // ungaps between some neighbouring gaps
      if (rng() % 2 == 0) continue;
      g[k].left().ungap_id = g[k + 1].right().ungap_id = static_cast<long>(k);
    }
    for (bool full : {false, true}) {
      if (extracted(g, 0.0, full, false) != extracted(reflected(g), 0.0, full, true)) ++differing;
    }
  }
  EXPECT_EQ(differing, 0) << "of 4000 random extractions";
}

// The manipulated gaps of cycle 60 of test_closed_loop_is_mirror_symmetric (holonomic, with
// the escape ranking of 668ab21 applied), as the planner propagated them: the tubes of the
// mirrored gaps were 1, 2 and 3 segments long against 3, 3 and 4.
TEST(Propagation, RecordedCyclePropagatesMirrorSymmetrically) {
  const std::vector<Gap> in = {
          gap(pt({2.0444340722925687, -2.7554890708141895}, {-0.036098556017074512, 0.24189798517213476}, 14, -1),
              pt({1.5716423897744545, -1.184349550286782}, {-0.036098556017074512, 0.24189798517213476}, 9, 0)),
          gap(pt({1.9542651151342372, -0.20106607492858158}, {0.101493032760963, 0.12860045317669824}, 10, 0),
              pt({0.72323604371058248, 1.5477058308799059}, {-0.16443698520277167, -0.52761590744841835}, 11, -1)),
          gap(pt({-0.22899508772037042, 0.65773531268122798}, {0.066016813313946654, 0.21461310995900265}, 13, -1),
              pt({-0.55249440158844898, -0.27736876578726677}, {-0.034208646330783854, 0.0023862548903663197}, 0, -1))};
  const std::vector<GapTube> a = propagate_gaps(in, true, PropagationConfig{});
  const std::vector<GapTube> b = propagate_gaps(reflected(in), true, PropagationConfig{});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("tube " + std::to_string(i));
    const GapTube& ta = a[i];
    const GapTube& tb = b[b.size() - 1 - i];
    ASSERT_EQ(ta.segments.size(), tb.segments.size());
    for (std::size_t k = 0; k < ta.segments.size(); ++k) {
      EXPECT_NEAR(ta.segments[k].start, tb.segments[k].start, 1e-9);
      EXPECT_NEAR(ta.segments[k].lifespan, tb.segments[k].lifespan, 1e-9);
      EXPECT_EQ(ta.segments[k].available, tb.segments[k].available);
      EXPECT_EQ(ta.segments[k].gap.right().track_id, tb.segments[k].gap.left().track_id);
      EXPECT_EQ(ta.segments[k].gap.left().track_id, tb.segments[k].gap.right().track_id);
    }
  }
}

TEST(Propagation, HorizonNotAMultipleOfTheStep) {
  PropagationConfig c;
  c.horizon = 1.05;
  c.step = 0.1;
  const std::vector<GapTube> t = propagate_gaps(crossing_pair(), false, c);
  ASSERT_EQ(t[0].segments.size(), 1u);  // closes at 1.18 s, after this horizon
  EXPECT_DOUBLE_EQ(t[0].segments[0].lifespan, 1.05);
}
