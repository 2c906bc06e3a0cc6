// Tests of gap-point association: gating by tau_assoc, permutation recovery, and ego-motion
// compensation between scans (points of a static world computed from integrated poses).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "dynamic_gap/association.hpp"
#include "dynamic_gap/errors.hpp"

using namespace dynamic_gap;

namespace {

const double kInf = std::numeric_limits<double>::infinity();

/// World pose (x, y, heading) after holding a body twist for dt, by fine Euler steps
/// (independent of integrate_twist).
struct Pose {
  Vec2 p = Vec2::Zero();
  double th = 0.0;
};
Pose drive(Pose s, const Vec2& v, double w, double dt, int steps = 200000) {
  const double h = dt / steps;
  for (int k = 0; k < steps; ++k) {
    const double mid = s.th + 0.5 * w * h;  // midpoint heading: second order in h
    s.p += Vec2(std::cos(mid) * v.x() - std::sin(mid) * v.y(),
                std::sin(mid) * v.x() + std::cos(mid) * v.y()) * h;
    s.th += w * h;
  }
  return s;
}

/// A world point seen from a robot at pose s.
Vec2 seen(const Pose& s, const Vec2& world) {
  const Vec2 d = world - s.p;
  const double c = std::cos(s.th), sn = std::sin(s.th);
  return {c * d.x() + sn * d.y(), -sn * d.x() + c * d.y()};
}

bool all_correct(const PointAssociation& a) {
  for (std::size_t j = 0; j < a.previous_of_current.size(); ++j)
    if (a.previous_of_current[j] != static_cast<long>(j)) return false;
  return true;
}

}  // namespace

TEST(Association, IdenticalPointsMatchThemselves) {
  const std::vector<Vec2> pts{{1, 0}, {0, 2}, {-3, 1}};
  const PointAssociation a = associate_points(pts, pts, {});
  EXPECT_EQ(a.previous_of_current, (std::vector<long>{0, 1, 2}));
  for (double d : a.distance) EXPECT_EQ(d, 0.0);
}

TEST(Association, RecoversAPermutation) {
  const std::vector<Vec2> prev{{1, 0}, {0, 2}, {-3, 1}, {2, -2}};
  // current[j] = prev[perm[j]] + a small shift
  const std::vector<long> perm{2, 0, 3, 1};
  std::vector<Vec2> cur;
  for (long i : perm) cur.push_back(prev[i] + Vec2(0.1, -0.05));
  const PointAssociation a = associate_points(prev, cur, {});
  EXPECT_EQ(a.previous_of_current, perm);
  for (double d : a.distance) EXPECT_NEAR(d, std::hypot(0.1, 0.05), 1e-12);
}

TEST(Association, GatingByTauDiscardsFarMatches) {
  const std::vector<Vec2> prev{{0, 0}, {5, 0}};
  const std::vector<Vec2> cur{{0.2, 0}, {5, 1.5}};
  AssociationConfig cfg;
  cfg.max_distance = 1.0;
  PointAssociation a = associate_points(prev, cur, cfg);
  EXPECT_EQ(a.previous_of_current, (std::vector<long>{0, -1}));
  EXPECT_NEAR(a.distance[0], 0.2, 1e-12);
  EXPECT_EQ(a.distance[1], kInf);
  // Raising tau above 1.5 m admits the second match; at exactly 1.5 it is kept (<= tau).
  cfg.max_distance = 1.5;
  a = associate_points(prev, cur, cfg);
  EXPECT_EQ(a.previous_of_current, (std::vector<long>{0, 1}));
  EXPECT_NEAR(a.distance[1], 1.5, 1e-12);
}

TEST(Association, MoreOrFewerCurrentPoints) {
  const std::vector<Vec2> prev{{0, 0}, {3, 0}};
  const std::vector<Vec2> cur{{3.1, 0}, {10, 10}, {0, 0.1}};
  const PointAssociation a = associate_points(prev, cur, {});
  EXPECT_EQ(a.previous_of_current, (std::vector<long>{1, -1, 0}));
  const PointAssociation b = associate_points(cur, prev, {});
  EXPECT_EQ(b.previous_of_current, (std::vector<long>{2, 0}));
  EXPECT_TRUE(associate_points({}, cur, {}).previous_of_current ==
              (std::vector<long>{-1, -1, -1}));
  EXPECT_TRUE(associate_points(prev, {}, {}).previous_of_current.empty());
}

TEST(Association, FarUnrelatedPointsDoNotBreakAValidMatch) {
  // A point that stays put (A -> a, 0.5 m) while one point vanishes 50 m to one side and
  // a new one appears 50 m to the other. Minimum total *raw* distance pairs A with b and
  // B with a (50 + 50.0025 < 0.5 + 100), and both would then be gated away; the valid
  // 0.5 m match must survive.
  const std::vector<Vec2> prev{{0, 0}, {0, 50}};
  const std::vector<Vec2> cur{{0.5, 0}, {0, -50}};
  const PointAssociation a = associate_points(prev, cur, {});
  EXPECT_EQ(a.previous_of_current, (std::vector<long>{0, -1}));
  EXPECT_NEAR(a.distance[0], 0.5, 1e-12);
}

TEST(Association, PrefersMoreGatedMatches) {
  // Inside the gate: A-a 0.9, B-b 0.9, A-b 0.1, B-a far. Two matches (1.8 m) are kept
  // rather than one shorter match that leaves B and a unmatched.
  const std::vector<Vec2> prev{{0, 0}, {1.0, 0.0}};
  const std::vector<Vec2> cur{{-0.9, 0}, {0.1, 0.0}};
  // A=(0,0) a=(-0.9,0): 0.9; B=(1,0) b=(0.1,0): 0.9; A-b 0.1; B-a 1.9 > tau.
  const PointAssociation a = associate_points(prev, cur, {});
  EXPECT_EQ(a.previous_of_current, (std::vector<long>{0, 1}));
}

TEST(Association, InvalidConfigNamesField) {
  AssociationConfig cfg;
  cfg.max_distance = -1.0;
  try {
    associate_points({{0, 0}}, {{0, 0}}, cfg);
    FAIL();
  } catch (const InvalidConfig& e) {
    EXPECT_STREQ(e.what(), "association.max_distance must be finite and > 0 (got -1)");
  }
  cfg.max_distance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(cfg.validate(), InvalidConfig);
  cfg.max_distance = 0.0;
  EXPECT_THROW(cfg.validate(), InvalidConfig);
}

TEST(Association, NonFinitePointIsInvalidInput) {
  const std::vector<Vec2> prev{{0, 0}, {std::numeric_limits<double>::quiet_NaN(), 0}};
  EXPECT_THROW(associate_points(prev, {{0, 0}}, {}), InvalidInput);
}

TEST(Association, CompensationUndoesPureRotation) {
  // Five points 6 m away, 0.25 rad apart; the robot turns exactly 0.25 rad in place. Seen
  // from the new frame every point sits where its right-hand neighbour was, and
  // 2*6*sin(0.125) = 1.50 m from where it was itself: raw matching pairs current point j
  // with previous point j-1 at distance 0 (a mismatch); compensated matching is right.
  std::vector<Vec2> world;
  for (int k = -2; k <= 2; ++k) world.push_back(6.0 * Vec2(std::cos(0.25 * k), std::sin(0.25 * k)));
  const double w = 1.25, dt = 0.2;
  const Pose after = drive({}, Vec2::Zero(), w, dt);
  std::vector<Vec2> cur;
  for (const Vec2& p : world) cur.push_back(seen(after, p));
  const PointAssociation raw = associate_points(world, cur, {});
  for (long j = 1; j < 5; ++j) {
    EXPECT_EQ(raw.previous_of_current[j], j - 1);  // the mismatch
    EXPECT_NEAR(raw.distance[j], 0.0, 1e-9);
  }
  EXPECT_EQ(raw.previous_of_current[0], -1);  // its only partner left is 2.9 m away: gated
  const PointAssociation comp =
      associate_points(compensate_ego_motion(world, Vec2::Zero(), w, dt), cur, {});
  EXPECT_TRUE(all_correct(comp));
  for (double d : comp.distance) EXPECT_LT(d, 1e-9);
}

TEST(Association, CompensationUndoesTranslationAndRotationBeyondTau) {
  // A robot turning and driving (holonomic, lateral component) over a long gap between
  // scans: every point moves more than tau in the robot frame.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> range(2.0, 5.0), bearing(-kPi, kPi);
  std::vector<Vec2> world;
  for (int k = 0; k < 8; ++k) world.push_back(polar_point(range(rng), bearing(rng)));
  const Vec2 v(1.2, 0.3);
  const double w = 0.9, dt = 0.8;
  const Pose after = drive({}, v, w, dt);
  std::vector<Vec2> cur;
  for (const Vec2& p : world) cur.push_back(seen(after, p));
  for (std::size_t k = 0; k < world.size(); ++k)
    ASSERT_GT((cur[k] - world[k]).norm(), 1.0) << "setup: point " << k << " must move > tau";
  const PointAssociation raw = associate_points(world, cur, {});
  EXPECT_FALSE(all_correct(raw));
  const PointAssociation comp = associate_points(compensate_ego_motion(world, v, w, dt), cur, {});
  EXPECT_TRUE(all_correct(comp));
  for (double d : comp.distance) EXPECT_LT(d, 1e-8);
}

TEST(Association, CompensationOfAMovingPointLeavesOnlyItsOwnMotion) {
  // A point moving at world velocity u: after compensation, its displacement is u*dt
  // expressed in the new robot frame.
  const Vec2 world0(3.0, 1.0), u(-0.6, 0.4);
  const Vec2 v(0.8, 0.0);
  const double w = -0.7, dt = 0.5;
  const Pose after = drive({}, v, w, dt);
  const Vec2 cur = seen(after, world0 + u * dt);
  const Vec2 comp = compensate_ego_motion({world0}, v, w, dt)[0];
  const Vec2 expected = rotation(-after.th) * u * dt;
  EXPECT_NEAR((cur - comp - expected).norm(), 0.0, 1e-9);
}

TEST(Association, SpeedGateTightensTauToWhatAPointCanTravel) {
  AssociationConfig c;  // tau 1.0 m, 3 m/s, margin 0.15 m
  EXPECT_NEAR(gate_distance(c, 0.04), 0.15 + 3.0 * 0.04, 1e-12);  // 25 Hz: 0.27 m
  EXPECT_NEAR(gate_distance(c, 1.0), 1.0, 1e-12);                 // capped by tau
  c.max_point_speed = 0.0;                                        // gate off: tau alone
  EXPECT_NEAR(gate_distance(c, 0.04), 1.0, 1e-12);
  c.max_point_speed = -1.0;
  EXPECT_THROW(c.validate(), InvalidConfig);
  c.max_point_speed = 3.0;
  c.gate_margin = std::numeric_limits<double>::quiet_NaN();
  try {
    c.validate();
    FAIL();
  } catch (const InvalidConfig& e) {
    EXPECT_NE(std::string(e.what()).find("association.gate_margin must be finite and >= 0"),
              std::string::npos);
  }
}
