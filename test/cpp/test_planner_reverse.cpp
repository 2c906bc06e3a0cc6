// Reverse escapes of the differential drive (issue 12, item 2: "get out of the way"): a
// person walking head-on at the robot down a corridor too narrow to step aside. The only
// way out is back; turning round first (about 4 s at 0.8 rad/s) wastes the time there is.
// With a scan that sees behind, the planner backs away tail-first at once; with a scan that
// does not (a laser covering only the front half), it never reverses into what it cannot see.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamic_gap/planner.hpp"
#include "planner_loop.hpp"
#include "synthetic_scene.hpp"

namespace dynamic_gap {
namespace {

using testing::PlannerLoop;
using testing::Scene;

/// A corridor 1.2 m wide along x (walls at y = +-0.6 from x = -4 to 6, closed at x = -4):
/// the 0.3 m inflated robot has no room beside a 0.25 m person.
Scene corridor_with(const Vec2& person) {
  Scene s;
  s.segments = {{{-4.0, -0.6}, {6.0, -0.6}}, {{-4.0, 0.6}, {6.0, 0.6}}, {{-4.0, -0.6}, {-4.0, 0.6}}};
  s.discs = {{person, 0.25}};
  return s;
}

/// True when some interval of `t` is driven tail-first: its velocity points more than 120
/// degrees away from the heading.
bool drives_tail_first(const Trajectory& t) {
  for (const TrajectoryPoint& p : t.points) {
    const double speed = p.velocity.norm();
    if (speed > 0.02 && p.velocity.dot(Vec2(std::cos(p.heading), std::sin(p.heading))) < -0.5 * speed)
      return true;
  }
  return false;
}

struct HeadOnRun {
  bool reversed_command = false;  ///< some command had v < -0.05 m/s
  bool chose_reverse = false;     ///< some chosen trajectory drives tail-first
  bool candidate_reverse = false; ///< some candidate (or escape) drives tail-first
  double most_yaw = 0.0;          ///< largest |yaw| of the robot (rad)
  double nearest = 1e9;           ///< closest robot-to-person centre distance (m)
};

/// The person starts 1.5 m ahead and walks at the robot at 0.4 m/s; 10 Hz for `seconds`.
/// `fov` is the scan's field of view, centred on the nose (2 pi: the full circle).
HeadOnRun head_on(const PlannerConfig& config, double fov, double seconds) {
  PlannerLoop loop(config, corridor_with({1.5, 0.0}), Vec2(5.0, 0.0));
  HeadOnRun run;
  const double dt = 0.1;
  const Vec2 start(1.5, 0.0), velocity(-0.4, 0.0);
  for (int k = 0; k * dt < seconds - 1e-9; ++k) {
    const Vec2 person = start + velocity * loop.time;
    loop.world.discs[0].center = person;
    PlannerInput in;
    const Scene seen = loop.world.seen_from(loop.pose.position, loop.pose.yaw);
    in.scan = fov >= kTwoPi ? seen.full_scan(512) : seen.scan(256, -0.5 * fov, fov / 255.0);
    in.ego.linear_velocity = loop.twist.linear_velocity;
    in.ego.angular_velocity = loop.twist.angular_velocity;
    in.odom_pose = loop.pose;
    in.path = {rotation(-loop.pose.yaw) * (loop.goal - loop.pose.position)};
    in.time = loop.time;
    const PlannerOutput out = loop.planner.update(in);
    if (out.command.linear_velocity.x() < -0.05) run.reversed_command = true;
    if (out.status == Status::Ok && drives_tail_first(out.chosen)) run.chose_reverse = true;
    for (const Trajectory& c : out.candidates)
      if (drives_tail_first(c)) run.candidate_reverse = true;
    loop.hold(out.command, dt);
    run.most_yaw = std::max(run.most_yaw, std::abs(loop.pose.yaw));
    run.nearest = std::min(run.nearest, (loop.pose.position - (start + velocity * loop.time)).norm());
  }
  return run;
}

PlannerConfig differential_drive() {
  PlannerConfig c;
  c.robot.model = RobotModel::DifferentialDrive;
  return c;  // 0.4 m/s forward, control.max_reverse_velocity 0.2 m/s backward
}

TEST(PlannerReverse, BacksAwayTailFirstFromAPersonHeadOnInANarrowCorridor) {
  const HeadOnRun run = head_on(differential_drive(), kTwoPi, 2.0);
  EXPECT_TRUE(run.chose_reverse);
  EXPECT_TRUE(run.reversed_command);
  // It backs away instead of turning round: within 2 s a turn in place at up to 0.8 rad/s
  // would have turned it by more than a radian.
  EXPECT_LT(run.most_yaw, 0.5);
}

TEST(PlannerReverse, NeverReversesIntoWhatTheScanDoesNotSee) {
  // The front 180 degrees only: every direction more than 90 degrees off the nose is unseen.
  const HeadOnRun run = head_on(differential_drive(), kPi, 2.0);
  EXPECT_FALSE(run.candidate_reverse);
  EXPECT_FALSE(run.chose_reverse);
  EXPECT_FALSE(run.reversed_command);
}

}  // namespace
}  // namespace dynamic_gap

namespace dynamic_gap {
namespace {

TEST(PlannerReverse, AZeroReverseSpeedNeverReverses) {
  PlannerConfig c = differential_drive();
  c.control.max_reverse_velocity = 0.0;
  const HeadOnRun run = head_on(c, kTwoPi, 2.0);
  EXPECT_FALSE(run.candidate_reverse);
  EXPECT_FALSE(run.reversed_command);
}

}  // namespace
}  // namespace dynamic_gap
