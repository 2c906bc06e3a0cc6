// The first-order holonomic rollout, which flies a PN course solved once per phase (and
// trails an ungap goal at one command), against a straightforward reference kept here: PN
// re-solved from where the robot is at every 0.05 s tick with parallel_navigation (the
// heading by asin and atan2), pure pursuit where PN has no solution, the robot moved along
// unit(heading) each tick, then pass_distance further along the last heading (or the
// trailing command re-computed every tick). On seeded random tubes and goals both
// trajectories must be the same curve, met at the same time. Also the acceleration-limited
// robot from rest toward a static goal, against its speed raised by a dt a tick (a
// hand-written 1-D model of the same ticks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <vector>

#include "random_tubes.hpp"
#include "dynamic_gap/pursuit_guidance.hpp"
#include "dynamic_gap/rollout.hpp"

using namespace dynamic_gap;

namespace {

constexpr double kEps = 1e-9;  // the rollout's own time tolerance (s)

/// Positions at every tick (the velocity is constant within a tick, so linear interpolation
/// between them is the reference curve), and when and where a goal was met.
struct Reference {
  std::vector<double> times;
  std::vector<Vec2> positions;
  std::optional<double> arrival;
  long segment = -1;
};

class ReferenceRoller {
 public:
  explicit ReferenceRoller(const RolloutConfig& c) : c_(c) { note(); }

  bool approach(const GapGoal& g, double t0, double t_end, long segment) {
    t_end = std::min(t_end, c_.horizon);
    while (t_ < t_end - kEps) {
      const Vec2 rel = g.position + g.velocity * (t_ - t0) - p_;
      if (rel.norm() < 1e-9) return met(segment);
      const double dt = tick(t_end);
      const Interception pn = parallel_navigation(rel, g.velocity, c_.max_speed);
      heading_ = pn.feasible ? Vec2(std::cos(pn.heading), std::sin(pn.heading))
                             : Vec2(rel.normalized());
      if (pn.feasible && pn.time <= dt + kEps) {
        move(pn.time);
        return met(segment);
      }
      move(dt);
    }
    return false;
  }

  void hold(double t_end) {
    t_end = std::min(t_end, c_.horizon);
    while (t_ < t_end - kEps) {
      t_ += tick(t_end);
      note();
    }
  }

  void pass() {
    const double end = std::min(c_.horizon, t_ + c_.pass_distance / c_.max_speed);
    while (t_ < end - kEps) move(tick(end));
  }

  /// Shadows the goal: velocity v_g + trail_gain (goal - robot), at most max_speed.
  void trail(const GapGoal& g, double t0) {
    while (t_ < c_.horizon - kEps) {
      const Vec2 desired = g.velocity + c_.trail_gain * (g.position + g.velocity * (t_ - t0) - p_);
      const double speed = std::min(desired.norm(), c_.max_speed);
      const double dt = tick(c_.horizon);
      p_ += speed * dt * desired.normalized();
      t_ += dt;
      note();
    }
  }

  double time() const { return t_; }
  Reference result() const { return out_; }

 private:
  /// Ticks of integration_step that end on the sample grid and at t_end, as the rollout's.
  double tick(double t_end) const {
    double next = (std::floor(t_ / c_.step + kEps) + 1.0) * c_.step;
    if (next - t_ < kEps) next += c_.step;
    return std::min({c_.integration_step, next - t_, t_end - t_});
  }
  void move(double dt) {
    p_ += c_.max_speed * dt * heading_;
    t_ += dt;
    note();
  }
  bool met(long segment) {
    out_.arrival = t_;
    out_.segment = segment;
    return true;
  }
  void note() {
    out_.times.push_back(t_);
    out_.positions.push_back(p_);
  }

  RolloutConfig c_;
  double t_ = 0.0;
  Vec2 p_ = Vec2::Zero();
  Vec2 heading_ = Vec2(1.0, 0.0);
  Reference out_;
};

Reference reference_tube(const GapTube& tube, const std::vector<GapGoal>& goals,
                         const RolloutConfig& c) {
  ReferenceRoller r(c);
  for (std::size_t i = 0; i < tube.segments.size() && r.time() < c.horizon - kEps; ++i) {
    const TubeSegment& seg = tube.segments[i];
    const double end = seg.start + seg.lifespan;
    if (end <= r.time() + kEps) continue;
    if (r.time() < seg.start - kEps) r.hold(seg.start);
    if (!seg.available) {
      r.hold(end);
      continue;
    }
    if (r.approach(goals[i], seg.start, end, static_cast<long>(i))) {
      r.pass();
      break;
    }
  }
  return r.result();
}

/// Piecewise-linear position of a curve sampled at increasing times (clamped at its ends).
Vec2 position_at(const std::vector<double>& times, const std::vector<Vec2>& positions, double t) {
  if (t <= times.front()) return positions.front();
  for (std::size_t k = 1; k < times.size(); ++k) {
    if (t <= times[k]) {
      const double dt = times[k] - times[k - 1];
      if (dt <= 0.0) return positions[k];
      return positions[k - 1] + (t - times[k - 1]) / dt * (positions[k] - positions[k - 1]);
    }
  }
  return positions.back();
}

/// The largest distance of the trajectory's points from the reference curve at their times.
/// (Not the other way round: where the velocity changes every tick, pure pursuit, the
/// trajectory's points are samples of the curve and the chords between them cut its bends.)
double distance_from(const Trajectory& t, const Reference& ref) {
  double worst = 0.0;
  for (const TrajectoryPoint& p : t.points)
    worst = std::max(worst, (p.position - position_at(ref.times, ref.positions, p.time)).norm());
  return worst;
}

// Tolerance 1e-9 m and s: the rollout resolves events (an intercept within a tick, the end
// of a segment) only to its time tolerance of 1e-9 s, i.e. to 1e-9 m at up to 1 m/s.
// Re-solving PN from a rounded position every tick drifts by about 1e-15 m a tick (3e-14 m
// at most over these trials, the test's worst_distance_m property).
constexpr double kTolerance = 1e-9;

/// The same curve (within kTolerance at the trajectory's points), of the same length, met
/// (or not) at the same time; returns the distance.
double expect_same_curve(const Trajectory& t, const Reference& ref) {
  const double d = distance_from(t, ref);
  EXPECT_LE(d, kTolerance);
  EXPECT_NEAR(t.duration(), ref.times.back(), kTolerance);
  EXPECT_EQ(t.arrival_time.has_value(), ref.arrival.has_value());
  if (t.arrival_time && ref.arrival) EXPECT_NEAR(*t.arrival_time, *ref.arrival, kTolerance);
  return d;
}

}  // namespace

TEST(RolloutReference, FirstOrderHolonomicTubeMatchesPnResolvedEveryTick) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<GapGoal> goals;
  int compared = 0, met = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    const GapTube tube = dynamic_gap::testing::random_tube(rng);
    RolloutConfig c;
    c.max_speed = 0.3 + 0.7 * u(rng);
    const std::optional<Vec2> waypoint =
        trial % 2 ? std::optional<Vec2>(Vec2(3.0, 4.0 * u(rng) - 2.0)) : std::nullopt;
    if (!place_tube_goals(tube, waypoint, goals)) continue;
    SCOPED_TRACE(trial);
    const Trajectory t = rollout_tube(tube, goals, c);
    const Reference ref = reference_tube(tube, goals, c);
    ++compared;
    worst = std::max(worst, expect_same_curve(t, ref));
    if (!ref.arrival) continue;
    ++met;
    EXPECT_EQ(t.arrival_segment, ref.segment);
  }
  // The seeded tubes exercise both outcomes (and the comparison is not vacuous).
  EXPECT_GT(compared, 300);
  EXPECT_GT(met, 100);
  EXPECT_LT(met, compared);
  char worst_text[32];
  std::snprintf(worst_text, sizeof worst_text, "%.3g", worst);
  RecordProperty("worst_distance_m", worst_text);
}

TEST(RolloutReference, FirstOrderHolonomicGoalMatchesPnResolvedEveryTick) {
  // Single goals anywhere around the robot, static or moving up to the robot's speed (many
  // without a PN solution at first: pure pursuit until one appears).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 400; ++trial) {
    RolloutConfig c;
    c.max_speed = 0.3 + 0.7 * u(rng);
    GapGoal g;
    const double range = 0.2 + 3.5 * u(rng), bearing = kTwoPi * u(rng);
    g.position = range * Vec2(std::cos(bearing), std::sin(bearing));
    if (u(rng) < 0.7) {
      const double speed = c.max_speed * u(rng), heading = kTwoPi * u(rng);
      g.velocity = speed * Vec2(std::cos(heading), std::sin(heading));
    }
    SCOPED_TRACE(trial);
    const Trajectory t = rollout_goal(g, c);
    ReferenceRoller r(c);
    if (r.approach(g, 0.0, c.horizon, 0)) r.pass();
    expect_same_curve(t, r.result());
  }
}

TEST(RolloutReference, FirstOrderHolonomicUngapMatchesTrailingEveryTick) {
  // Receding goals up to 1.3 times the robot's speed: most are trailed at their own velocity,
  // the faster ones fall behind along it.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int trailed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    RolloutConfig c;
    c.max_speed = 0.3 + 0.7 * u(rng);
    GapGoal g;
    const double bearing = 2.0 * u(rng) - 1.0;
    g.position = (0.5 + 3.0 * u(rng)) * Vec2(std::cos(bearing), std::sin(bearing));
    const double heading = bearing + u(rng) - 0.5;
    g.velocity = 1.3 * c.max_speed * u(rng) * Vec2(std::cos(heading), std::sin(heading));
    SCOPED_TRACE(trial);
    const Trajectory t = rollout_ungap(g, c);
    ReferenceRoller r(c);
    if (r.approach(g, 0.0, c.horizon, 0)) {
      ++trailed;
      r.trail(g, 0.0);
    }
    expect_same_curve(t, r.result());
  }
  EXPECT_GT(trailed, 100);
}

TEST(RolloutReference, FromRestTowardAStaticGoalMatchesAcceleratingEveryTick) {
  // The robot from rest on the line to a static goal: the speed grows by a dt a tick up to
  // max_speed (the position by the tick's mean speed), the goal met within the tick where
  // the remaining distance is covered; some goals are met while still accelerating.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int at_full_speed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    RolloutConfig c;
    c.max_speed = 0.3 + 0.7 * u(rng);
    c.max_linear_acceleration = 0.5 + 1.5 * u(rng);
    const double bearing = kTwoPi * u(rng);
    const Vec2 along(std::cos(bearing), std::sin(bearing));
    const double range = 0.1 + 3.9 * u(rng);
    GapGoal g;
    g.position = range * along;
    SCOPED_TRACE(trial);
    const Trajectory t = rollout_goal(g, c, StartMotion{});
    const GapTube tube{{{Gap{}, 0.0, c.horizon, true}}, 0, false};
    const RolloutArrival probe = tube_arrival(tube, {g}, c, StartMotion{});

    Reference ref;
    double time = 0.0, s = 0.0, v = 0.0;
    ref.times.push_back(0.0);
    ref.positions.push_back(Vec2::Zero());
    while (time < c.horizon - kEps) {
      double next = (std::floor(time / c.step + kEps) + 1.0) * c.step;
      if (next - time < kEps) next += c.step;
      double dt = std::min({c.integration_step, next - time, c.horizon - time});
      const double v1 = std::min(c.max_speed, v + c.max_linear_acceleration * dt);
      const double mean = 0.5 * (v + v1);
      const bool met = range - s <= mean * dt;
      if (met) dt = (range - s) / mean;
      s += mean * dt;
      time += dt;
      if (met) at_full_speed += v == c.max_speed;
      v = v1;
      ref.times.push_back(time);
      ref.positions.push_back(s * along);
      if (met) {
        ref.arrival = time;
        break;
      }
    }
    ASSERT_EQ(t.arrival_time.has_value(), ref.arrival.has_value());
    ASSERT_EQ(probe.time.has_value(), ref.arrival.has_value());
    if (!ref.arrival) continue;
    EXPECT_NEAR(*t.arrival_time, *ref.arrival, kTolerance);
    EXPECT_NEAR(*probe.time, *ref.arrival, kTolerance);
    Trajectory approach = t;  // the points up to the arrival (the pass beyond is not modelled)
    while (approach.points.back().time > *ref.arrival + kEps) approach.points.pop_back();
    EXPECT_LE(distance_from(approach, ref), kTolerance);
  }
  EXPECT_GT(at_full_speed, 100);
}
