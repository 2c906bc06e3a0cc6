// GapPerception end to end on exact synthetic scans (the C++ side of
// test/python/test_perception.py). Tolerances: a gap point is the last beam on an edge, so
// tracked velocities jitter by ~0.1 m/s on exact scans; the bugs these tests catch (a
// missing or mis-signed ego-motion term, a filter stuck on its prior) are >= 0.3 m/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/perception.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::Disc;
using dynamic_gap::testing::Scene;
using dynamic_gap::testing::Segment;

namespace {

constexpr double kRate = 25.0;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

struct MovingDisc {
  Vec2 center;  ///< at t = 0, world frame
  double radius;
  Vec2 velocity;  ///< world frame
};

/// Beam layout: a full circle, or a partial field of view symmetric about bearing 0.
struct Beams {
  int n;
  double angle_min, increment;
  static Beams full(int n) { return {n, -kPi, kTwoPi / n}; }
  static Beams symmetric(int n, double fov) { return {n, -0.5 * fov, fov / (n - 1)}; }
};

/// A world of static segments and constant-velocity discs seen by a robot driving a
/// constant body twist from the origin; the pose is integrated exactly.
struct World {
  std::vector<Segment> walls;
  std::vector<MovingDisc> discs;
  Vec2 v = Vec2::Zero();
  double w = 0.0;
  double forward_acceleration = 0.0;  ///< m/s^2: body velocity v + (a t, 0)
  Vec2 start = Vec2::Zero();

  Vec2 velocity_at(double t) const { return v + Vec2(forward_acceleration * t, 0.0); }

  World mirrored() const {
    World m = *this;
    for (Segment& s : m.walls) s = {{s.a.x(), -s.a.y()}, {s.b.x(), -s.b.y()}};
    for (MovingDisc& d : m.discs) {
      d.center.y() = -d.center.y();
      d.velocity.y() = -d.velocity.y();
    }
    m.v.y() = -m.v.y();
    m.w = -w;
    return m;
  }
};

struct Step {
  PerceptionOutput out;
  std::vector<Vec2> disc_centers, disc_velocities;  ///< robot frame at the scan's time
};

std::vector<Step> run(const World& world, const Beams& beams, double duration) {
  GapPerception perception;
  Vec2 pos = world.start;
  double yaw = 0.0;
  std::vector<Step> steps;
  const int frames = static_cast<int>(std::lround(duration * kRate)) + 1;
  for (int k = 0; k < frames; ++k) {
    const double t = k / kRate;
    Scene scene;
    scene.segments = world.walls;
    Step step;
    for (const MovingDisc& d : world.discs) {
      scene.discs.push_back({d.center + t * d.velocity, d.radius});
      step.disc_velocities.push_back(rotation(-yaw) * d.velocity);
    }
    const Scene seen = scene.seen_from(pos, yaw);
    for (const Disc& d : seen.discs) step.disc_centers.push_back(d.center);
    PerceptionInput in;
    in.scan = seen.scan(beams.n, beams.angle_min, beams.increment);
    in.ego.linear_velocity = world.velocity_at(t);
    in.ego.angular_velocity = world.w;
    in.time = t;
    step.out = perception.update(in);
    EXPECT_EQ(step.out.status, Status::Ok) << step.out.reason;
    steps.push_back(step);
    // Each step holds the twist of its midpoint: exact for a constant twist.
    const Displacement dp = integrate_twist(world.velocity_at(t + 0.5 / kRate), world.w, 1.0 / kRate);
    pos += rotation(yaw) * dp.translation;
    yaw += dp.rotation;
  }
  return steps;
}

std::vector<const GapPoint*> points(const PerceptionOutput& out) {
  std::vector<const GapPoint*> p;
  for (const Gap& g : out.gaps) {
    for (Side s : kSides) p.push_back(&g.point(s));
  }
  return p;
}

std::vector<long> ids(const PerceptionOutput& out) {
  std::vector<long> v;
  for (const GapPoint* p : points(out)) v.push_back(p->track_id);
  std::sort(v.begin(), v.end());
  return v;
}

struct TwistCase {
  const char* name;
  Vec2 v;
  double w;
  double forward_acceleration = 0.0;
  Vec2 start = Vec2::Zero();
};

class StaticWorld : public ::testing::TestWithParam<TwistCase> {};

TEST_P(StaticWorld, GapOnlyVelocityStaysNearZero) {
  const TwistCase& c = GetParam();
  World world{dynamic_gap::testing::doorway_room(), {}, c.v, c.w, c.forward_acceleration, c.start};
  for (const Beams& beams : {Beams::full(720), Beams::symmetric(541, 1.5 * kPi)}) {
    const std::vector<Step> steps = run(world, beams, 3.0);
    std::vector<double> speeds;
    for (std::size_t k = 25; k < steps.size(); ++k) {
      for (const GapPoint* p : points(steps[k].out)) {
        if (p->fov_edge) continue;  // the edge of the field of view turns with the robot
        speeds.push_back(p->velocity.norm());
      }
    }
    ASSERT_GE(speeds.size(), 100u) << "the doorways should give gap points in every scan";
    double mean = 0.0;
    for (double s : speeds) mean += s / static_cast<double>(speeds.size());
    // A percentile, not the maximum: a corner that stops being a gap point now and then
    // hands its track to another one within tau_assoc (an association effect, not ego motion).
    std::sort(speeds.begin(), speeds.end());
    const double p98 = speeds[static_cast<std::size_t>(0.98 * static_cast<double>(speeds.size() - 1))];
    EXPECT_LT(mean, 0.08) << "beams " << beams.n;
    EXPECT_LT(p98, 0.3) << "beams " << beams.n;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Twists, StaticWorld,
    ::testing::Values(TwistCase{"forward", {0.3, 0.0}, 0.0}, TwistCase{"turn", {0.0, 0.0}, 0.5},
                      TwistCase{"forward_turn", {0.3, 0.0}, 0.3},
                      TwistCase{"holonomic_turn", {0.2, -0.15}, -0.4},
                      // a_e = dv/dt + omega x v large enough that a wrong one shows
                      TwistCase{"accelerating_turn", {0.0, 0.0}, 0.2, 0.6, {-1.5, 0.0}}),
    [](const ::testing::TestParamInfo<TwistCase>& i) { return std::string(i.param.name); });

TEST(Perception, MovingDiscEdgeVelocityConvergesToTruth) {
  for (const TwistCase& ego : {TwistCase{"still", {0.0, 0.0}, 0.0}, TwistCase{"driving", {0.3, 0.0}, 0.2}}) {
    World world{{}, {{{3.0, 0.5}, 0.3, {0.4, -0.3}}}, ego.v, ego.w};
    const std::vector<Step> steps = run(world, Beams::full(720), 3.0);
    // The prior is a static world, so the disc starts 0.5 m/s off.
    for (const GapPoint* p : points(steps[0].out)) {
      EXPECT_GT((p->velocity - steps[0].disc_velocities[0]).norm(), 0.45);
    }
    double err = 0.0;
    Vec2 bias = Vec2::Zero();
    int count = 0;
    for (std::size_t k = 50; k < steps.size(); ++k) {
      for (const GapPoint* p : points(steps[k].out)) {
        const Vec2 c = steps[k].disc_centers[0];
        ASSERT_NEAR((p->position - c).norm(), 0.3, 0.05) << "every gap point is on the disc";
        err += (p->velocity - steps[k].disc_velocities[0]).norm();
        bias += p->velocity - steps[k].disc_velocities[0];
        ++count;
      }
    }
    ASSERT_EQ(count, 2 * static_cast<int>(steps.size() - 50)) << ego.name;
    EXPECT_LT(err / count, 0.2) << ego.name;
    EXPECT_LT((bias / count).norm(), 0.08) << ego.name;
  }
}

TEST(Perception, TrackIdsPersistInAStaticScene) {
  World world{dynamic_gap::testing::doorway_room(), {}, {0.2, 0.0}, 0.3};
  const std::vector<Step> steps = run(world, Beams::full(720), 2.0);
  const std::vector<long> first = ids(steps[0].out);
  ASSERT_GE(first.size(), 4u);
  EXPECT_EQ(std::adjacent_find(first.begin(), first.end()), first.end()) << "ids are unique";
  for (const Step& s : steps) EXPECT_EQ(ids(s.out), first);
}

/// Asymmetric on purpose: lateral motion, turning, a disc crossing.
World mirror_world() {
  return {{{{-3.0, -2.5}, {4.0, -2.2}}, {{-3.0, 2.0}, {1.0, 2.8}}, {{2.2, 2.5}, {4.0, 2.5}},
           {{-3.0, -2.5}, {-3.0, 2.0}}},
          {{{2.5, -1.0}, 0.3, {-0.3, 0.4}}, {{1.5, 1.2}, 0.25, {0.2, 0.1}}},
          {0.3, 0.1},
          0.25};
}

void expect_mirrored(const PerceptionOutput& a, const PerceptionOutput& b) {
  ASSERT_EQ(a.gaps.size(), b.gaps.size());
  for (const Gap& g : a.gaps) {
    const Gap* image = nullptr;
    for (const Gap& h : b.gaps) {
      if (std::abs(wrap_angle(h.right().bearing + g.left().bearing)) < 1e-9) image = &h;
    }
    ASSERT_NE(image, nullptr) << "no mirror image of the gap at beams " << g.right().beam << ".." << g.left().beam;
    EXPECT_EQ(image->kind, g.kind);
    for (Side s : kSides) {
      const GapPoint& p = g.point(s);
      const GapPoint& q = image->point(opposite(s));
      EXPECT_NEAR(q.range, p.range, 1e-9);
      EXPECT_NEAR(q.velocity.x(), p.velocity.x(), 1e-6);
      EXPECT_NEAR(q.velocity.y(), -p.velocity.y(), 1e-6);
    }
  }
  ASSERT_EQ(a.ungaps.size(), b.ungaps.size());
  const auto receding = [](const PerceptionOutput& o) {
    return std::count_if(o.ungaps.begin(), o.ungaps.end(), [](const Ungap& u) { return u.receding; });
  };
  EXPECT_EQ(receding(a), receding(b));
}

TEST(Perception, MirrorPartialFieldOfView) {
  const Beams beams = Beams::symmetric(541, 1.5 * kPi);
  const std::vector<Step> a = run(mirror_world(), beams, 2.0);
  const std::vector<Step> b = run(mirror_world().mirrored(), beams, 2.0);
  std::size_t ungaps = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    expect_mirrored(a[k].out, b[k].out);
    ungaps += a[k].out.ungaps.size();
  }
  EXPECT_GT(ungaps, 0u) << "the scene should exercise ungaps";
}

TEST(Perception, UngapPointsCarryTheirUngapId) {
  const std::vector<Step> steps = run(mirror_world(), Beams::symmetric(541, 1.5 * kPi), 2.0);
  std::size_t seen = 0;
  for (const Step& st : steps) {
    const PerceptionOutput& o = st.out;
    std::size_t tagged = 0;
    for (const Gap& g : o.gaps) {
      for (Side s : kSides) tagged += g.point(s).ungap_id >= 0;
    }
    EXPECT_EQ(tagged, 2 * o.ungaps.size());  // ungaps never share a point
    for (std::size_t u = 0; u < o.ungaps.size(); ++u) {
      for (Side s : kSides) {
        const GapPointRef& r = o.ungaps[u].point(s);
        EXPECT_EQ(o.gaps[r.gap].point(r.side).ungap_id, static_cast<long>(u));
      }
    }
    seen += o.ungaps.size();
  }
  EXPECT_GT(seen, 0u);
}

// Across the seam at +/-pi too, where detection starts its counter-clockwise order at an
// anchor beam: the result must not depend on where that anchor falls.
TEST(Perception, MirrorFullCircle) {
  const Beams beams = Beams::full(512);
  const std::vector<Step> a = run(mirror_world(), beams, 2.0);
  const std::vector<Step> b = run(mirror_world().mirrored(), beams, 2.0);
  for (std::size_t k = 0; k < a.size(); ++k) expect_mirrored(a[k].out, b[k].out);
}

// --- bad input ---------------------------------------------------------------------------

LaserScan good_scan() {
  LaserScan s;
  s.angle_min = -kPi;
  s.angle_increment = kTwoPi / 64;
  s.range_min = 0.05;
  s.range_max = 5.0;
  s.ranges.assign(64, 2.0);
  for (int i = 5; i < 15; ++i) s.ranges[i] = kInf;
  for (int i = 40; i < 50; ++i) s.ranges[i] = kInf;
  return s;
}

PerceptionInput input(LaserScan scan, double t, EgoMotion ego = {}) { return {std::move(scan), ego, t}; }

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    const PerceptionOutput out = perception.update(input(good_scan(), 1.0));
    ASSERT_EQ(out.status, Status::Ok);
    first_ids = ids(out);
    ASSERT_FALSE(first_ids.empty());
  }
  /// Expects the status and a reason naming the field and the value, then that the next
  /// good scan continues the same tracks.
  void expect_rejected(const PerceptionInput& in, Status status, const std::string& field,
                       const std::string& value) {
    const PerceptionOutput out = perception.update(in);
    EXPECT_EQ(out.status, status) << out.reason;
    EXPECT_NE(out.reason.find(field), std::string::npos) << out.reason;
    EXPECT_NE(out.reason.find(value), std::string::npos) << out.reason;
    EXPECT_TRUE(out.gaps.empty());
    t += 0.04;
    const PerceptionOutput next = perception.update(input(good_scan(), t));
    EXPECT_EQ(next.status, Status::Ok) << next.reason;
    EXPECT_FALSE(next.tracks_reset);
    EXPECT_EQ(ids(next), first_ids);
  }
  GapPerception perception;
  std::vector<long> first_ids;
  double t = 1.0;
};

TEST_F(BadInput, MalformedScans) {
  LaserScan s = good_scan();
  s.ranges.clear();
  expect_rejected(input(s, 1.01), Status::InvalidScan, "scan.ranges.size()", "got 0");
  s = good_scan();
  s.angle_increment = 0.2;  // 63 * 0.2 rad > 2 pi
  expect_rejected(input(s, 1.1), Status::InvalidScan, "field of view", "got 12.6");
  s = good_scan();
  s.angle_increment = -0.01;
  expect_rejected(input(s, 1.2), Status::InvalidScan, "scan.angle_increment", "got -0.01");
  s = good_scan();
  s.range_max = kNaN;
  expect_rejected(input(s, 1.3), Status::InvalidScan, "scan.range_max", "got nan");
  s = good_scan();
  s.angle_min = kInf;
  expect_rejected(input(s, 1.4), Status::InvalidScan, "scan.angle_min", "got inf");
}

TEST_F(BadInput, TimeNotIncreasing) {
  expect_rejected(input(good_scan(), 1.0), Status::InvalidTime, "time", "got 1 after 1");
  expect_rejected(input(good_scan(), 0.5), Status::InvalidTime, "time", "got 0.5 after");
  expect_rejected(input(good_scan(), kNaN), Status::InvalidTime, "time", "got nan");
}

TEST_F(BadInput, NonFiniteOdometry) {
  EgoMotion ego;
  ego.linear_velocity = {kNaN, 0.0};
  expect_rejected(input(good_scan(), 1.02, ego), Status::InvalidEgoMotion, "ego.linear_velocity", "nan");
  ego = {};
  ego.angular_velocity = -kInf;
  expect_rejected(input(good_scan(), 1.1, ego), Status::InvalidEgoMotion, "ego.angular_velocity", "-inf");
  ego = {};
  ego.linear_acceleration = Vec2(0.0, kInf);
  expect_rejected(input(good_scan(), 1.2, ego), Status::InvalidEgoMotion, "ego.linear_acceleration", "inf");
}

// Finite odometry whose derived acceleration overflows (found by test_fuzz_stages.py): the
// scan is refused and the tracks and acceleration estimate stay as they were.
TEST_F(BadInput, OdometryThatOverflowsIsRefusedWithoutHarm) {
  EgoMotion ego;
  ego.linear_velocity = {1e307, 0.0};
  ego.angular_velocity = 1e307;
  expect_rejected(input(good_scan(), 1.02, ego), Status::InvalidEgoMotion, "ego acceleration", "inf");
}

TEST(Perception, ScanADenormalAfterThePreviousIsRefusedWithoutHarm) {
  GapPerception perception;
  ASSERT_EQ(perception.update(input(good_scan(), 0.0)).status, Status::Ok);
  EgoMotion ego;
  ego.linear_velocity = {1.0, 0.0};  // 1 m/s change over 5e-324 s: an infinite acceleration
  const PerceptionOutput out = perception.update(input(good_scan(), 5e-324, ego));
  EXPECT_EQ(out.status, Status::InvalidEgoMotion) << out.reason;
  EXPECT_NE(out.reason.find("dt = 4.94066e-324"), std::string::npos) << out.reason;
  const PerceptionOutput next = perception.update(input(good_scan(), 0.04));
  EXPECT_EQ(next.status, Status::Ok) << next.reason;
  EXPECT_TRUE(next.ego_acceleration.allFinite());
  EXPECT_FALSE(next.tracks_reset);
}

TEST(Perception, NonFiniteRangesEverywhere) {
  GapPerception p;
  double t = 0.0;
  for (double r : {kNaN, kInf, -kInf}) {
    LaserScan s = good_scan();
    s.ranges.assign(64, r);
    const PerceptionOutput out = p.update(input(s, t += 0.04));
    EXPECT_EQ(out.status, Status::Ok) << out.reason;
    EXPECT_EQ(out.gaps.size(), std::isinf(r) && r > 0 ? 1u : 0u) << r;
  }
  EXPECT_EQ(p.update(input(good_scan(), t + 0.04)).status, Status::Ok);
}

TEST(Perception, InvalidConfigThrowsNamingFieldAndValue) {
  auto expect_throw = [](PerceptionConfig c, const std::string& message) {
    try {
      GapPerception p(c);
      ADD_FAILURE() << "no throw for " << message;
    } catch (const InvalidConfig& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  };
  PerceptionConfig c;
  c.max_scan_interval = 0.0;
  expect_throw(c, "perception.max_scan_interval must be finite and > 0 (got 0)");
  c = {};
  c.association.max_distance = -1.0;
  expect_throw(c, "association.max_distance must be finite and > 0 (got -1)");
  c = {};
  c.estimation.range_noise = kNaN;
  expect_throw(c, "estimation.range_noise must be finite and > 0 (got nan)");
  c = {};
  c.ungap.min_speed = -0.1;
  expect_throw(c, "ungap.min_speed must be finite and >= 0 (got -0.1)");
}

TEST(Perception, LongPauseResetsTracks) {
  GapPerception p;  // max_scan_interval 0.5 s
  const std::vector<long> before = ids(p.update(input(good_scan(), 0.0)));
  const PerceptionOutput carried = p.update(input(good_scan(), 0.4));
  EXPECT_FALSE(carried.tracks_reset);
  EXPECT_EQ(ids(carried), before);
  const PerceptionOutput reset = p.update(input(good_scan(), 1.0));
  EXPECT_EQ(reset.status, Status::Ok);
  EXPECT_TRUE(reset.tracks_reset);
  EXPECT_NE(reset.reason.find("perception.max_scan_interval"), std::string::npos) << reset.reason;
  ASSERT_FALSE(ids(reset).empty());
  EXPECT_GT(ids(reset).front(), before.back());
  EXPECT_EQ(p.track_count(), ids(reset).size());
}

// --- shared gap points ---------------------------------------------------------------------

/// A full circle of 360 beams at 3 m with a free run on beams 100-129. In the first scan an
/// object covers beams 130-131 at 2 m (the swept gap's left end is beam 130, a radial gap
/// opens at 131/132); in the second only beam 130 remains at 2 m, so the radial gap is
/// 130/131 and beam 130 ends both gaps. `mirrored` reflects every beam i to (360 - i) % 360.
LaserScan shared_point_scan(int frame, bool mirrored) {
  LaserScan s;
  s.angle_min = -kPi;
  s.angle_increment = kTwoPi / 360;
  s.range_min = 0.05;
  s.range_max = 5.0;
  std::vector<double> r(360, 3.0);
  for (int i = 100; i < 130; ++i) r[i] = kInf;
  r[130] = 2.0;
  if (frame == 0) r[131] = 2.0;
  s.ranges.resize(360);
  for (int i = 0; i < 360; ++i) s.ranges[i] = mirrored ? r[(360 - i) % 360] : r[i];
  return s;
}

// One return is one physical point, whichever gaps it ends: it must be one filter. Two filters
// on one return made the assignment choose, by list order, which of the two gap points
// continued the track of the point seen there before; the other started at rest. The list
// order is not mirror-symmetric, so the mirrored scene tracked the other one, and the two
// runs saw the same point moving and static (test_perception_mirror_replay.py).
TEST(Perception, AReturnEndingTwoGapsIsOneTrack) {
  for (bool mirrored : {false, true}) {
    SCOPED_TRACE(mirrored ? "mirrored" : "original");
    const std::size_t shared = mirrored ? 230 : 130;
    PerceptionConfig keep;  // beam 130 alone in frame 1 would be an isolated return
    keep.scan.isolated_jump = 0.0;
    GapPerception p(keep);
    const PerceptionOutput first = p.update(input(shared_point_scan(0, mirrored), 0.0));
    ASSERT_EQ(first.status, Status::Ok);
    long before = -1;
    for (const GapPoint* q : points(first)) {
      if (q->beam == shared) before = q->track_id;
    }
    ASSERT_GE(before, 0) << "beam " << shared << " ends a gap in the first scan";
    const PerceptionOutput second = p.update(input(shared_point_scan(1, mirrored), 0.1));
    ASSERT_EQ(second.status, Status::Ok);
    std::vector<const GapPoint*> at;
    std::vector<std::size_t> beams;
    for (const GapPoint* q : points(second)) {
      beams.push_back(q->beam);
      if (q->beam == shared) at.push_back(q);
    }
    ASSERT_EQ(at.size(), 2u) << "beam " << shared << " ends two gaps in the second scan";
    for (const GapPoint* q : at) EXPECT_EQ(q->track_id, before);
    EXPECT_EQ(at[0]->velocity, at[1]->velocity);
    EXPECT_EQ(at[0]->velocity_std, at[1]->velocity_std);
    std::sort(beams.begin(), beams.end());
    beams.erase(std::unique(beams.begin(), beams.end()), beams.end());
    EXPECT_EQ(p.track_count(), beams.size());
  }
}

}  // namespace
