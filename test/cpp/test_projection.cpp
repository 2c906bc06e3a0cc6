// The projection operator [paper: Projection Operator]: psi(d), the approach-rate law for
// both robot models, and the check that keeps the robot out of r_u.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/projection.hpp"

using namespace dynamic_gap;

namespace {

/// Scan points of the segment a -> b every 0.02 m, in that (beam) order.
std::vector<Vec2> wall(const Vec2& a, const Vec2& b) {
  std::vector<Vec2> pts;
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.02));
  for (int k = 0; k <= n; ++k) pts.push_back(a + (b - a) * (double(k) / n));
  return pts;
}

Command cmd(double vx, double vy, double w = 0.0) {
  Command c;
  c.linear_velocity = {vx, vy};
  c.angular_velocity = w;
  return c;
}

/// The forward-only version of a command for the differential drive.
Command for_model(RobotModel m, const Command& c) {
  Command out = c;
  if (m == RobotModel::DifferentialDrive) out.linear_velocity.y() = 0.0;
  return out;
}

std::string model_name(const testing::TestParamInfo<RobotModel>& info) {
  return info.param == RobotModel::Holonomic ? "Holonomic" : "DifferentialDrive";
}

}  // namespace

TEST(Projection, PotentialIsOneAtRuAndZeroAtRz) {
  const ProjectionConfig c;  // r_u = 0.35, r_z = 1.0
  EXPECT_NEAR(projection_potential(0.35, c), 1.0, 1e-15);
  EXPECT_NEAR(projection_potential(1.0, c), 0.0, 1e-15);
  // (0.35 / 0.5 - 0.35) / (1 - 0.35) = 0.35 / 0.65
  EXPECT_NEAR(projection_potential(0.5, c), 0.35 / 0.65, 1e-15);
  EXPECT_LT(projection_potential(2.0, c), 0.0);
  EXPECT_TRUE(std::isinf(projection_potential(0.0, c)));
}

TEST(Projection, ValidateNamesTheField) {
  ProjectionConfig c;
  c.zero_radius = 0.3;
  try {
    c.validate();
    FAIL() << "expected InvalidConfig";
  } catch (const InvalidConfig& e) {
    EXPECT_NE(std::string(e.what()).find("projection.zero_radius must be > projection.unsafe_radius (got 0.3)"),
              std::string::npos);
  }
}

TEST(Projection, ValidateRejectsANonPositiveMinClearance) {
  ProjectionConfig c;
  c.min_clearance = 0.0;
  EXPECT_THROW(
      try { c.validate(); } catch (const InvalidConfig& e) {
        EXPECT_STREQ(e.what(), "projection.min_clearance must be > 0 (got 0)");
        throw;
      },
      InvalidConfig);
}

TEST(Projection, SurfaceDistanceJoinsConsecutivePoints) {
  ProjectionConfig c;
  // Two points 0.08 m apart at x = 0.3: the segment between them is 0.3 away from the origin.
  const std::vector<Vec2> pts{{0.3, -0.04}, {0.3, 0.04}};
  EXPECT_NEAR(scan_distance(pts, Vec2::Zero(), c), 0.3, 1e-15);
  c.join_distance = 0.05;  // not joined: the nearest is a point
  EXPECT_NEAR(scan_distance(pts, Vec2::Zero(), c), std::hypot(0.3, 0.04), 1e-15);
}

TEST(Projection, HolonomicSoftZoneKeepsTheTangentialPart) {
  // Wall at x = 0.5: lambda = 0.35 / 0.65; (0.4, 0.3) -> (0.4 (1 - lambda), 0.3).
  const auto pts = wall({0.5, -2.0}, {0.5, 2.0});
  const ProjectionResult r = project_command(cmd(0.4, 0.3, 0.2), pts, RobotModel::Holonomic, {});
  const double lambda = 0.35 / 0.65;
  EXPECT_TRUE(r.active);
  EXPECT_NEAR(r.nearest_distance, 0.5, 1e-12);
  EXPECT_NEAR((r.nearest_direction - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.psi, lambda, 1e-12);
  EXPECT_NEAR(r.command.linear_velocity.x(), 0.4 * (1.0 - lambda), 1e-12);
  EXPECT_NEAR(r.command.linear_velocity.y(), 0.3, 1e-12);
  EXPECT_EQ(r.command.angular_velocity, 0.2);
}

TEST(Projection, DifferentialDriveSoftZoneScalesTheForwardSpeed) {
  // Nearest point 45 degrees to the left at 0.5 m: v <- v (1 - lambda n_x^2), n_x^2 = 1/2.
  const Vec2 n(std::sqrt(0.5), std::sqrt(0.5));
  const auto pts = wall(0.5 * n + Vec2(1.0, -1.0), 0.5 * n + Vec2(-1.0, 1.0));
  const ProjectionResult r =
      project_command(cmd(0.4, 0.0), pts, RobotModel::DifferentialDrive, {});
  EXPECT_NEAR(r.nearest_distance, 0.5, 1e-12);
  EXPECT_NEAR(r.command.linear_velocity.x(), 0.4 * (1.0 - 0.5 * 0.35 / 0.65), 1e-12);
  EXPECT_EQ(r.command.linear_velocity.y(), 0.0);
}

TEST(Projection, CornerInsideRuIsNotApproachedThroughTheOtherWall) {
  // An L-shaped corner with both walls 0.3 m away. Removing the approach to the nearest wall
  // alone (the paper's operator) leaves motion along it, into the other wall; the check
  // stops that.
  auto pts = wall({0.3, -1.0}, {0.3, 0.3});
  const auto top = wall({0.3, 0.3}, {-1.0, 0.3});
  pts.insert(pts.end(), top.begin() + 1, top.end());
  const ProjectionConfig c;
  for (const Command& in : {cmd(0.3, 0.3), cmd(0.1, 0.4), cmd(0.4, 0.1)}) {
    const ProjectionResult r = project_command(in, pts, RobotModel::Holonomic, c);
    const Vec2 moved = r.command.linear_velocity * c.check_time;
    EXPECT_GE(scan_distance(pts, moved, c), 0.3 - 1e-9);
    EXPECT_LT(r.command.linear_velocity.x(), 1e-6);
    EXPECT_LT(r.command.linear_velocity.y(), 1e-6);
  }
  // Moving out of the corner is untouched.
  const ProjectionResult out = project_command(cmd(-0.3, -0.2), pts, RobotModel::Holonomic, c);
  EXPECT_FALSE(out.active);
}

TEST(Projection, DisabledNoPointsAndNonFinitePoints) {
  ProjectionConfig off;
  off.enabled = false;
  const auto pts = wall({0.3, -1.0}, {0.3, 1.0});
  EXPECT_FALSE(project_command(cmd(0.4, 0.0), pts, RobotModel::Holonomic, off).active);
  const ProjectionResult none = project_command(cmd(0.4, 0.0), {}, RobotModel::Holonomic, {});
  EXPECT_FALSE(none.active);
  EXPECT_TRUE(std::isinf(none.nearest_distance));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ProjectionResult r =
      project_command(cmd(0.4, 0.0), {Vec2(nan, 0.0), Vec2(0.3, 0.0)}, RobotModel::Holonomic, {});
  EXPECT_NEAR(r.nearest_distance, 0.3, 1e-15);
  EXPECT_NEAR(r.command.linear_velocity.norm(), 0.0, 1e-12);
}

class ProjectionModels : public testing::TestWithParam<RobotModel> {};

TEST_P(ProjectionModels, DrivingStraightAtAWallInsideRuIsStopped) {
  const auto pts = wall({0.3, -2.0}, {0.3, 2.0});  // d = 0.3 < r_u = 0.35
  const ProjectionResult r = project_command(cmd(0.4, 0.0, 0.3), pts, GetParam(), {});
  EXPECT_TRUE(r.active);
  EXPECT_GT(r.psi, 1.0);
  EXPECT_NEAR(r.command.linear_velocity.norm(), 0.0, 1e-12);
  EXPECT_EQ(r.command.angular_velocity, 0.3);  // turning away stays possible
}

TEST_P(ProjectionModels, MovingParallelToAWallInsideRuIsUnaffected) {
  // The wall y = -0.3 on the right, the robot drives along +x (forward for both models).
  const auto pts = wall({-2.0, -0.3}, {2.0, -0.3});
  for (double w : {0.0, 0.5}) {  // straight, or curving away from the wall
    const ProjectionResult r = project_command(cmd(0.4, 0.0, w), pts, GetParam(), {});
    EXPECT_FALSE(r.active) << w;
    EXPECT_EQ(r.command.linear_velocity, Vec2(0.4, 0.0));
  }
}

TEST_P(ProjectionModels, WallBeyondRzIsIgnored) {
  const auto pts = wall({1.2, -2.0}, {1.2, 2.0});
  const ProjectionResult r = project_command(cmd(0.4, 0.0), pts, GetParam(), {});
  EXPECT_FALSE(r.active);
  EXPECT_LT(r.psi, 0.0);
}

TEST_P(ProjectionModels, MovingAwayIsUnaffected) {
  const auto pts = wall({0.3, -2.0}, {0.3, 2.0});
  EXPECT_FALSE(project_command(cmd(-0.2, 0.0), pts, GetParam(), {}).active);
}

TEST(Projection, DifferentialDriveBetweenRcAndRuStillPassesACorner) {
  // The deadlock of bench envs (Factory, 0 agents, diffdrive): a table corner 0.32 m away at
  // 0.42 rad to the left, the table extending ahead and to the left; the gap trajectory
  // leads forward past the corner. r_c = 0.3 < d = 0.32 < r_u = 0.35. With r_u as the
  // check's floor the forward speed was zeroed (any forward motion nears the corner).
  const Vec2 corner = 0.32 * Vec2(std::cos(0.42), std::sin(0.42));
  auto pts = wall(corner + Vec2(0.0, 0.5), corner);
  const auto bottom = wall(corner, corner + Vec2(0.5, 0.0));
  pts.insert(pts.end(), bottom.begin() + 1, bottom.end());
  const ProjectionConfig c;  // r_c = 0.3, r_u = 0.35
  const ProjectionResult r = project_command(cmd(0.4, 0.0), pts, RobotModel::DifferentialDrive, c);
  // Step 1: v (1 - n_x^2) with n toward the corner (lambda = 1 inside r_u).
  const double n_x = std::cos(0.42);
  const double step1 = 0.4 * (1.0 - n_x * n_x);
  EXPECT_GT(r.command.linear_velocity.x(), 0.0);
  EXPECT_LE(r.command.linear_velocity.x(), step1 + 1e-12);
  // Never closer than r_c after check_time.
  EXPECT_GE(scan_distance(pts, r.command.linear_velocity * c.check_time, c), 0.3 - 1e-9);
  // A floor at r_u (r_c = r_u) stops it, as before.
  ProjectionConfig old_floor = c;
  old_floor.min_clearance = old_floor.unsafe_radius;
  EXPECT_NEAR(project_command(cmd(0.4, 0.0), pts, RobotModel::DifferentialDrive, old_floor)
                  .command.linear_velocity.x(),
              0.0, 1e-5);
}

TEST_P(ProjectionModels, NeverEndsCloserThanRcOrThanNowWhenInside) {
  // Seeded property: random clutter and commands; after the filter, driving the command for
  // check_time never ends closer than min(d_min, r_c).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), ang(-kPi, kPi), len(0.1, 1.0);
  const ProjectionConfig c;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec2> pts;
    for (int s = 0; s < 3; ++s) {  // three walls at random
      const Vec2 a(0.8 * u(rng), 0.8 * u(rng));
      const Vec2 b = a + len(rng) * Vec2(std::cos(ang(rng)), std::sin(ang(rng)));
      const auto w = wall(a, b);
      pts.insert(pts.end(), w.begin(), w.end());
    }
    const double d0 = scan_distance(pts, Vec2::Zero(), c);
    if (d0 < 0.05) continue;
    const Command in = for_model(GetParam(), cmd(0.4 * u(rng), 0.4 * u(rng), 0.8 * u(rng)));
    const ProjectionResult r = project_command(in, pts, GetParam(), c);
    const double w = r.command.angular_velocity, t = c.check_time;
    const Vec2& v = r.command.linear_velocity;
    Vec2 moved = v * t;
    if (std::abs(w) > 1e-9) {
      const double s = std::sin(w * t) / w, k = (1.0 - std::cos(w * t)) / w;
      moved = Vec2(s * v.x() - k * v.y(), k * v.x() + s * v.y());
    }
    EXPECT_GE(scan_distance(pts, moved, c), std::min(d0, c.min_clearance) - 1e-9) << trial;
    EXPECT_LE(v.norm(), in.linear_velocity.norm() + 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ProjectionModels,
                         testing::Values(RobotModel::Holonomic, RobotModel::DifferentialDrive),
                         model_name);
