// The projection operator's step 2 over the near points only (issue 14): the same command
// bit for bit as checking every point, and no heap allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dynamic_gap/projection.hpp"
// Last: it declares the C allocators, which the headers above declare first (mm_malloc.h).
#include "allocation_counter.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::CountedAllocations;
using dynamic_gap::testing::kAllocationCounterAvailable;

namespace {

/// project_command as first written: step 2 measures scan_distance to every point.
Vec2 reference_velocity(const Command& command, const std::vector<Vec2>& pts, RobotModel model,
                        const ProjectionConfig& config) {
  const ProjectionResult r = project_command(command, {}, model, config);  // validation only
  (void)r;
  const double d_min = scan_distance(pts, Vec2::Zero(), config);
  if (!std::isfinite(d_min)) return command.linear_velocity;
  // Direction and psi as project_command computes them (its result reports both).
  const ProjectionResult full = project_command(command, pts, model, config);
  const double lambda = std::clamp(full.psi, 0.0, 1.0);
  const Vec2& n = full.nearest_direction;
  Vec2 v = command.linear_velocity;
  if (model == RobotModel::Holonomic) {
    const double c = v.dot(n);
    if (c > 0.0) v -= lambda * c * n;
  } else if (v.x() * n.x() > 0.0) {
    v.x() *= 1.0 - lambda * n.x() * n.x();
  }
  const double floor = std::min(full.nearest_distance, config.min_clearance) - 1e-9;
  const double w = command.angular_velocity, t = config.check_time;
  auto safe = [&](double scale) {
    const Vec2 u = scale * v;
    Vec2 d = u * t;
    if (std::abs(w) >= 1e-9) {
      const double s = std::sin(w * t) / w, c = (1.0 - std::cos(w * t)) / w;
      d = {s * u.x() - c * u.y(), c * u.x() + s * u.y()};
    }
    return scan_distance(pts, d, config) >= floor;
  };
  if (t > 0.0 && v.norm() > 0.0 && !safe(1.0)) {
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < 20; ++k) {
      const double mid = 0.5 * (lo + hi);
      (safe(mid) ? lo : hi) = mid;
    }
    v *= lo;
  }
  return v;
}

/// Points of a few walls and a corner around the robot, in beam order, with gaps.
std::vector<Vec2> random_points(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), r01(0.0, 1.0);
  std::vector<Vec2> pts;
  const int beams = 512;
  const double wall = 0.32 + 0.6 * r01(rng), phase = kPi * u(rng);
  for (int i = 0; i < beams; ++i) {
    const double a = -kPi + kTwoPi * i / beams;
    if (std::cos(a - phase) > 0.2) {
      pts.push_back(wall / std::cos(a - phase) * Vec2(std::cos(a), std::sin(a)));
    } else if (r01(rng) < 0.7) {
      pts.push_back((2.0 + r01(rng)) * Vec2(std::cos(a), std::sin(a)));
    }
  }
  return pts;
}

}  // namespace

TEST(ProjectionCheck, NearPointsGiveTheFullChecksCommand) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ProjectionConfig config;
  int changed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::vector<Vec2> pts = random_points(rng);
    Command c;
    c.linear_velocity = {1.2 * u(rng), 1.2 * u(rng)};
    c.angular_velocity = trial % 4 == 0 ? 0.0 : 2.0 * u(rng);
    config.check_time = trial % 5 == 0 ? 0.5 : 0.2;
    const RobotModel model = trial % 2 ? RobotModel::Holonomic : RobotModel::DifferentialDrive;
    if (model == RobotModel::DifferentialDrive) c.linear_velocity.y() = 0.0;
    const ProjectionResult got = project_command(c, pts, model, config);
    ASSERT_EQ(got.command.linear_velocity, reference_velocity(c, pts, model, config))
        << "trial " << trial;
    changed += got.active ? 1 : 0;
  }
  EXPECT_GT(changed, 50);  // the check is exercised, not vacuous
}

TEST(ProjectionCheck, AllocatesNothing) {
  if (!kAllocationCounterAvailable) GTEST_SKIP() << "AddressSanitizer owns malloc";
  std::mt19937 rng(3);
  const std::vector<Vec2> pts = random_points(rng);
  Command c;
  c.linear_velocity = {0.8, 0.3};
  c.angular_velocity = 0.5;
  const ProjectionConfig config;
  long count = 0;
  ProjectionResult r;
  {
    CountedAllocations counted;
    r = project_command(c, pts, RobotModel::Holonomic, config);
    count = counted.count();
  }
  EXPECT_EQ(count, 0);
  EXPECT_TRUE(std::isfinite(r.nearest_distance));
}
