// continued_to: a trajectory continued past its end at its final velocity (what the switching
// re-score judges when little of the tracked trajectory is left).
#include <gtest/gtest.h>

#include "dynamic_gap/trajectory.hpp"

using namespace dynamic_gap;

namespace {

TrajectoryPoint point(double t, double x, double y, double vx, double vy) {
  TrajectoryPoint p;
  p.time = t;
  p.position = {x, y};
  p.velocity = {vx, vy};
  return p;
}

}  // namespace

TEST(ContinuedTo, ExtendsAtTheFinalVelocityOnTheStepGrid) {
  // Ends at 0.3 s at (0.3, 0) moving (1, 0.5) m/s; continued to 1.2 s with 0.5 s steps:
  // points at 0.5, 1.0 and 1.2 s.
  Trajectory t;
  t.source = TrajectorySource::Ungap;
  t.index = 4;
  t.points = {point(0.0, 0.0, 0.0, 1.0, 0.0), point(0.3, 0.3, 0.0, 1.0, 0.5)};
  const Trajectory c = continued_to(t, 1.2, 0.5);
  ASSERT_EQ(c.points.size(), 5u);
  EXPECT_EQ(c.source, TrajectorySource::Ungap);
  EXPECT_EQ(c.index, 4);
  const double times[] = {0.0, 0.3, 0.5, 1.0, 1.2};
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(c.points[k].time, times[k], 1e-12) << k;
  EXPECT_NEAR(c.points[2].position.x(), 0.3 + 0.2, 1e-12);
  EXPECT_NEAR(c.points[2].position.y(), 0.1, 1e-12);
  EXPECT_NEAR(c.points[4].position.x(), 0.3 + 0.9, 1e-12);
  EXPECT_NEAR(c.points[4].position.y(), 0.45, 1e-12);
  EXPECT_EQ(c.points[4].velocity, Vec2(1.0, 0.5));
}

TEST(ContinuedTo, LongEnoughEmptyOrAtRestIsUnchangedOrStands) {
  Trajectory t;
  EXPECT_TRUE(continued_to(t, 1.0, 0.5).empty());
  t.points = {point(0.0, 0.0, 0.0, 1.0, 0.0), point(1.5, 1.5, 0.0, 1.0, 0.0)};
  EXPECT_EQ(continued_to(t, 1.0, 0.5).points.size(), 2u);
  // An end on the grid (1.5 s) continues from the next grid time; at rest it stays put.
  t.points.back().velocity = Vec2::Zero();
  const Trajectory c = continued_to(t, 2.2, 0.5);
  ASSERT_EQ(c.points.size(), 4u);
  EXPECT_NEAR(c.points[2].time, 2.0, 1e-12);
  EXPECT_NEAR(c.points[3].time, 2.2, 1e-12);
  EXPECT_EQ(c.points[3].position, Vec2(1.5, 0.0));
}
