// Parallel navigation [paper: Pursuit Guidance Analysis] and Theorem 1 [paper: Proof of
// Collision-Free Passage] as a seeded property test through manipulation and goals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/goals.hpp"
#include "dynamic_gap/manipulation.hpp"
#include "dynamic_gap/pursuit_guidance.hpp"

using namespace dynamic_gap;

namespace {
Vec2 mirror(const Vec2& v) { return {v.x(), -v.y()}; }
GapPoint pt(const Vec2& p, const Vec2& v) {
  GapPoint q;
  q.position = p;
  q.range = p.norm();
  q.bearing = bearing_of(p);
  q.velocity = v;
  return q;
}
}  // namespace

TEST(ParallelNavigation, StaticGoalHeadsStraightForIt) {
  const Interception i = parallel_navigation(polar_point(2.0, 0.7), Vec2::Zero(), 0.5);
  ASSERT_TRUE(i.feasible);
  EXPECT_NEAR(i.heading, 0.7, 1e-15);
  EXPECT_NEAR(i.time, 2.0 / 0.5, 1e-15);
  EXPECT_NEAR((i.point - polar_point(2.0, 0.7)).norm(), 0.0, 1e-15);
}

TEST(ParallelNavigation, CrossingGoalHandDerived) {
  // v_g = 0.6 perpendicular to the line of sight, v_e = 1: sin(theta_e) = 0.6,
  // t = r / (v_e cos(theta_e)) = 3 / 0.8.
  const Interception i = parallel_navigation({3.0, 0.0}, {0.0, 0.6}, 1.0);
  ASSERT_TRUE(i.feasible);
  EXPECT_NEAR(std::sin(i.theta_e), 0.6, 1e-15);
  EXPECT_NEAR(i.theta_g, kPi / 2, 1e-15);
  EXPECT_NEAR(i.heading, std::asin(0.6), 1e-15);
  EXPECT_NEAR(i.time, 3.75, 1e-14);
  EXPECT_NEAR((i.point - Vec2(3.0, 2.25)).norm(), 0.0, 1e-14);
}

TEST(ParallelNavigation, ApproachingGoalClosesAtSumOfSpeeds) {
  const Interception i = parallel_navigation({2.0, 0.0}, {-1.0, 0.0}, 1.0);
  ASSERT_TRUE(i.feasible);
  EXPECT_NEAR(i.time, 1.0, 1e-15);
  EXPECT_NEAR(i.heading, 0.0, 1e-15);
}

TEST(ParallelNavigation, ImpossibleGoalsAreInfeasible) {
  // Moving away faster than the robot.
  Interception i = parallel_navigation({2.0, 0.0}, {1.5, 0.0}, 1.0);
  EXPECT_FALSE(i.feasible);
  EXPECT_NE(i.reason.find("recedes"), std::string::npos);
  // Moving away exactly as fast: never closes.
  EXPECT_FALSE(parallel_navigation({2.0, 0.0}, {1.0, 0.0}, 1.0).feasible);
  // Crossing the line of sight faster than the robot can follow.
  i = parallel_navigation({2.0, 0.0}, {0.0, 1.2}, 1.0);
  EXPECT_FALSE(i.feasible);
  EXPECT_NE(i.reason.find("crosses"), std::string::npos);
  // Faster than the robot but approaching: still interceptable (PN needs no speed advantage).
  EXPECT_TRUE(parallel_navigation({2.0, 0.0}, {-1.5, 0.8}, 1.0).feasible);
}

TEST(ParallelNavigation, MirroredGoalMirrorsHeading) {
  const Vec2 p(1.5, 0.8), v(-0.3, 0.6);
  const Interception a = parallel_navigation(p, v, 1.0);
  const Interception b = parallel_navigation(mirror(p), mirror(v), 1.0);
  ASSERT_TRUE(a.feasible && b.feasible);
  EXPECT_NEAR(b.heading, -a.heading, 1e-15);
  EXPECT_NEAR(b.time, a.time, 1e-15);
}

TEST(ParallelNavigation, InvalidInputThrows) {
  EXPECT_THROW(parallel_navigation({1.0, 0.0}, Vec2::Zero(), 0.0), InvalidInput);
  EXPECT_THROW(parallel_navigation({NAN, 0.0}, Vec2::Zero(), 1.0), InvalidInput);
}

TEST(ParallelNavigation, SeededRobotMeetsGoalAtInterceptTime) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int feasible = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p(u(rng), u(rng)), v(0.5 * u(rng), 0.5 * u(rng));
    const Interception i = parallel_navigation(p, v, 1.0);
    if (!i.feasible) continue;
    ++feasible;
    const Vec2 robot = polar_point(i.time, i.heading);
    ASSERT_NEAR((robot - (p + v * i.time)).norm(), 0.0, 1e-9);
    ASSERT_NEAR((robot - i.point).norm(), 0.0, 1e-9);
  }
  EXPECT_GT(feasible, 1000);
}

TEST(PassesBetween, ChordTurningPastLineOfSightIsCaught) {
  // Goal straight ahead between (2,-0.5) and (2,0.5); the left point races to the right:
  // by the intercept the chord has turned past the line of sight.
  const Vec2 r(2.0, -0.5), l(2.0, 0.5), vr(0.0, 0.0), vl(0.0, -1.0);
  const Vec2 g = 0.5 * (r + l), vg = 0.5 * (vr + vl);
  const Interception i = parallel_navigation(g, vg, 1.0);
  ASSERT_TRUE(i.feasible);
  // At t the chord is w = (0, 1 - t): it flips once t > 1; here t = 2/cos(asin(.5)) = 2.31.
  EXPECT_FALSE(passes_between(g, r, vr, l, vl, i.time));
  EXPECT_TRUE(passes_between(g, r, vr, l, vl, 0.9));
}

// Theorem 1: an isolated feasible manipulated gap with constant-velocity points, a first-order
// holonomic robot running PN toward a convex-combination goal: the robot reaches the segment
// between the two points at the goal, never crossing that line elsewhere before, and never
// touching an inflated point. The implicit assumption the proof needs (the chord does not
// turn past the line of sight before the intercept, see passes_between) is part of "feasible".
TEST(Theorem1, SeededPropertyCollisionFreePassage) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * unit(rng); };
  const ManipulationConfig config;
  int checked = 0, rejected_by_assumption = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double br = uni(-1.4, -0.05), bl = uni(0.05, 1.4);
    auto velocity = [&] { return polar_point(uni(0.0, 0.6), uni(-kPi, kPi)); };
    Gap g;
    g.kind = GapKind::Swept;
    g.right() = pt(polar_point(uni(0.8, 3.0), br), velocity());
    g.left() = pt(polar_point(uni(0.8, 3.0), bl), velocity());
    const ManipulationResult m = manipulate_gaps({g}, {}, config);
    if (m.gaps.empty()) continue;
    const Gap& mg = m.gaps[0].gap;
    const GapGoal goal = place_gap_goal(mg, polar_point(5.0, uni(-kPi, kPi)));
    const Interception pn = parallel_navigation(goal.position, goal.velocity, 1.0);
    if (!pn.feasible || pn.time > 20.0) continue;
    const Vec2 pr = mg.right().position, vr = mg.right().velocity;
    const Vec2 pl = mg.left().position, vl = mg.left().velocity;
    // Isolated and open: the gap's points do not cross in bearing before the intercept.
    bool open = true;
    double prev = 0.0, span = mg.angular_span();
    for (double t = 0.0; t <= pn.time; t += 1e-3) {
      const double s = wrap_angle(bearing_of(pl + vl * t) - bearing_of(pr + vr * t));
      if (t > 0.0) span += wrap_angle(s - prev);
      prev = s;
      if (span <= 0.0) open = false;
    }
    if (!open) continue;
    if (!passes_between(goal.position, pr, vr, pl, vl, pn.time)) {
      ++rejected_by_assumption;
      continue;
    }
    ++checked;
    // First-order holonomic robot, explicit Euler at 1 ms along the PN heading.
    const Vec2 u = polar_point(1.0, pn.heading);
    Vec2 robot = Vec2::Zero();
    const double dt = 1e-3;
    const int steps = static_cast<int>(pn.time / dt);
    for (int k = 1; k <= steps; ++k) {
      robot += u * dt;
      const double t = k * dt;
      const Vec2 r = pr + vr * t, l = pl + vl * t;
      ASSERT_GT(cross(l - r, robot - r), 0.0) << "trial " << trial << " crossed early at " << t;
      ASSERT_GT((robot - r).norm(), 0.0);
      ASSERT_GT((robot - l).norm(), 0.0);
    }
    robot += u * (pn.time - steps * dt);
    const Vec2 r = pr + vr * pn.time, l = pl + vl * pn.time;
    // At the intercept the robot is on the segment, at fraction kappa from the right point.
    ASSERT_NEAR(std::abs(cross(l - r, robot - r)) / (l - r).norm(), 0.0, 1e-9) << trial;
    const double lambda = (robot - r).dot(l - r) / (l - r).squaredNorm();
    ASSERT_NEAR(lambda, goal.kappa, 1e-9) << trial;
    ASSERT_GE(lambda, -1e-9);
    ASSERT_LE(lambda, 1.0 + 1e-9);
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(rejected_by_assumption, checked / 10);
}

TEST(Theorem1, MirroredScenarioGivesMirroredCourse) {
  Gap g;
  g.right() = pt({1.8, -0.9}, {0.1, 0.3});
  g.left() = pt({1.1, 1.4}, {-0.2, -0.1});
  Gap m;
  m.right() = pt(mirror(g.left().position), mirror(g.left().velocity));
  m.left() = pt(mirror(g.right().position), mirror(g.right().velocity));
  const ManipulationConfig c;
  const auto a = manipulate_gaps({g}, {}, c, nullptr, Vec2(3.0, 0.5));
  const auto b = manipulate_gaps({m}, {}, c, nullptr, Vec2(3.0, -0.5));
  ASSERT_EQ(a.gaps.size(), 1u);
  ASSERT_EQ(b.gaps.size(), 1u);
  const GapGoal ga = place_gap_goal(a.gaps[0].gap, Vec2(3.0, 0.5));
  const GapGoal gb = place_gap_goal(b.gaps[0].gap, Vec2(3.0, -0.5));
  const Interception ia = parallel_navigation(ga.position, ga.velocity, 1.0);
  const Interception ib = parallel_navigation(gb.position, gb.velocity, 1.0);
  ASSERT_TRUE(ia.feasible && ib.feasible);
  EXPECT_NEAR(ib.heading, -ia.heading, 1e-12);
  EXPECT_NEAR(ib.time, ia.time, 1e-12);
}
