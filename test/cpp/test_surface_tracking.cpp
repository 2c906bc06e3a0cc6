// SurfaceTracker on exact and noisy synthetic scans: static structure stays static while the
// robot drives and turns, a walking disc gets its velocity, wheel slip is not motion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/surface_tracking.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::Disc;
using dynamic_gap::testing::Scene;
using dynamic_gap::testing::Segment;

namespace {

constexpr double kRate = 25.0;

struct Walker {
  Vec2 start;  ///< world frame at t = 0
  double radius;
  Vec2 velocity;  ///< world frame
};

/// A closed 7 x 5 m room with an inner wall: long walls, short ones seen at
/// grazing angles, and surfaces that occlude each other as the robot moves.
std::vector<Segment> room() {
  const std::vector<Vec2> c{{-3.0, -2.5}, {4.0, -2.5}, {4.0, 2.5}, {-3.0, 2.5}};
  std::vector<Segment> w;
  for (std::size_t i = 0; i < c.size(); ++i) w.push_back({c[i], c[(i + 1) % c.size()]});
  w.push_back({{1.5, 0.8}, {2.5, 1.4}});
  return w;
}

struct Frame {
  std::vector<TrackedSurface> surfaces;
  std::vector<SurfaceMotion> motion;
  std::vector<Vec2> walker_velocity;  ///< robot frame
  std::vector<Vec2> walker_center;    ///< robot frame
  std::vector<Vec2> points;           ///< per beam, its return (robot frame)
  double range_noise = 0.0;           ///< what the tracker assumed (m)
};

/// Scans of the world seen by a robot holding the body twist (v, w), with Gaussian range
/// noise of `noise` m (seeded); `slip` shifts the robot once, at frame `slip_frame`, without
/// the odometry knowing.
std::vector<Frame> run(const std::vector<Segment>& walls, const std::vector<Walker>& walkers,
                       const Vec2& v, double w, double duration, double noise, unsigned seed,
                       const Vec2& slip = Vec2::Zero(), int slip_frame = -1,
                       const SurfaceTrackingConfig& config = {}) {
  SurfaceTracker tracker(config);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Vec2 pos(-0.5, -0.3);
  double yaw = 0.0;
  std::vector<Frame> frames;
  const int count = static_cast<int>(std::lround(duration * kRate)) + 1;
  for (int k = 0; k < count; ++k) {
    const double t = k / kRate;
    if (k == slip_frame) pos += rotation(yaw) * slip;
    Scene scene;
    scene.segments = walls;
    Frame f;
    for (const Walker& a : walkers) scene.discs.push_back({a.start + t * a.velocity, a.radius});
    const Scene seen = scene.seen_from(pos, yaw);
    for (std::size_t i = 0; i < walkers.size(); ++i) {
      f.walker_center.push_back(seen.discs[i].center);
      f.walker_velocity.push_back(rotation(-yaw) * walkers[i].velocity);
    }
    LaserScan ls = seen.full_scan(512, 8.0);
    for (double& r : ls.ranges) {
      if (std::isfinite(r)) r += noise * gauss(rng);
    }
    const PolarScan scan(ls);
    for (std::size_t i = 0; i < scan.size(); ++i) f.points.push_back(scan.point(i));
    const Displacement step = integrate_twist(v, w, 1.0 / kRate);
    tracker.track(scan, step, 1.0 / kRate, k > 0, f.motion);
    tracker.commit();
    f.surfaces = tracker.surfaces();
    f.range_noise = tracker.range_noise();
    frames.push_back(f);
    pos += rotation(yaw) * step.translation;
    yaw += step.rotation;
  }
  return frames;
}

struct Twist {
  Vec2 v;
  double w;
};

TEST(SurfaceTracking, StaticRoomStaysStaticWhileTheRobotDrivesAndTurns) {
  // Issue 12's test: surface speeds below 0.05 m/s, and no surface judged moving. Exact scans:
  // every estimate. With 1 cm range noise (the simulator's lidar), three seeds: 98 % of the
  // estimates, and none above 0.08 m/s (measured: 8 of ~5,000 between 0.05 and 0.06, all on
  // the pillars and the short inner wall, 14-18 returns).
  for (const Twist& tw : {Twist{{0.0, 0.0}, 0.0}, Twist{{0.4, 0.0}, 0.0}, Twist{{0.3, 0.0}, 0.6},
                          Twist{{0.0, 0.0}, 0.8}, Twist{{0.2, 0.15}, -0.5}}) {
    for (const double noise : {0.0, 0.01}) {
      for (unsigned seed = 0; seed < (noise > 0.0 ? 3u : 1u); ++seed) {
        const std::vector<Walker> pillars{{{1.0, 1.2}, 0.2, Vec2::Zero()}, {{0.8, -1.5}, 0.3, Vec2::Zero()}};
        const std::vector<Frame> frames = run(room(), pillars, tw.v, tw.w, 3.0, noise, seed);
        std::size_t tracked = 0, slow = 0;
        double fastest = 0.0;
        // After 0.4 s: a new surface starts at sigma_v = 1 m/s about the static prior.
        for (std::size_t k = 10; k < frames.size(); ++k) {
          for (const TrackedSurface& s : frames[k].surfaces) {
            EXPECT_FALSE(s.moving) << "frame " << k << ", surface of " << s.beams << " beams at "
                                   << s.centroid.transpose() << ": v = " << s.velocity.transpose()
                                   << " (twist " << tw.v.transpose() << ", " << tw.w << "; noise " << noise << ")";
            ++tracked;
            slow += s.velocity.norm() < 0.05;
            fastest = std::max(fastest, s.velocity.norm());
          }
        }
        ASSERT_GE(tracked, 3u * (frames.size() - 10)) << "the room, the inner wall, the pillars";
        // Every surface estimate in exact scans; with noise, all but a percent of them.
        const double share = static_cast<double>(slow) / static_cast<double>(tracked);
        EXPECT_GE(share, noise > 0.0 ? 0.98 : 1.0)
            << "twist " << tw.v.transpose() << ", " << tw.w << "; noise " << noise << " seed " << seed;
        EXPECT_LT(fastest, noise > 0.0 ? 0.08 : 0.05)
            << "twist " << tw.v.transpose() << ", " << tw.w << "; noise " << noise << " seed " << seed;
      }
    }
  }
}

TEST(SurfaceTracking, ANoisierSensorThanConfiguredDoesNotMoveWalls) {
  // The filters are told 3 cm (the default); the sensor has 5 or 8 cm. Told too little, the
  // filters read the extra noise as velocity (bench faults' 5 cm row lost a quarter of its
  // trials to walls that moved). The tracker must measure the noise from the scans (within
  // 15 % of the truth after a second) and keep every surface static.
  const std::vector<Walker> pillars{{{1.0, 1.2}, 0.2, Vec2::Zero()}, {{0.8, -1.5}, 0.3, Vec2::Zero()}};
  for (const Twist& tw : {Twist{{0.0, 0.0}, 0.0}, Twist{{0.4, 0.0}, 0.0}, Twist{{0.3, 0.0}, 0.6}}) {
    for (const double noise : {0.05, 0.08}) {
      for (unsigned seed = 0; seed < 3u; ++seed) {
        const std::vector<Frame> frames = run(room(), pillars, tw.v, tw.w, 3.0, noise, seed);
        std::size_t moving = 0, estimates = 0;
        for (std::size_t k = 25; k < frames.size(); ++k) {
          EXPECT_NEAR(frames[k].range_noise, noise, 0.15 * noise) << "frame " << k << " seed " << seed;
          for (const TrackedSurface& s : frames[k].surfaces) {
            moving += s.moving;
            ++estimates;
          }
        }
        EXPECT_EQ(moving, 0u) << "of " << estimates << " estimates; twist " << tw.v.transpose() << ", "
                              << tw.w << "; noise " << noise << " seed " << seed;
      }
    }
  }
}

/// The tracked surface nearest to a point (its centroid), or nullptr.
const TrackedSurface* nearest(const std::vector<TrackedSurface>& surfaces, const Vec2& p) {
  const TrackedSurface* best = nullptr;
  for (const TrackedSurface& s : surfaces) {
    if (!best || (s.centroid - p).norm() < (best->centroid - p).norm()) best = &s;
  }
  return best;
}

TEST(SurfaceTracking, AWalkingPersonGetsItsVelocity) {
  // Walking across the room and straight at the robot, with the robot still and driving.
  for (const Vec2& walk : {Vec2(0.0, 0.8), Vec2(-1.0, 0.0), Vec2(0.5, -0.5)}) {
    for (const Twist& tw : {Twist{{0.0, 0.0}, 0.0}, Twist{{0.3, 0.0}, 0.3}}) {
      const Walker person{Vec2(2.2, -0.3) - 1.0 * walk, 0.25, walk};
      const std::vector<Frame> frames = run(room(), {person}, tw.v, tw.w, 2.0, 0.01, 7);
      double error = 0.0;
      int count = 0, moving = 0;
      for (std::size_t k = 13; k < frames.size(); ++k) {  // after half a second
        const Frame& f = frames[k];
        const TrackedSurface* s = nearest(f.surfaces, f.walker_center[0]);
        ASSERT_NE(s, nullptr);
        ASSERT_LT((s->centroid - f.walker_center[0]).norm(), person.radius) << "frame " << k;
        error += (s->velocity - f.walker_velocity[0]).norm();
        moving += s->moving;
        ++count;
      }
      EXPECT_LT(error / count, 0.15) << "walk " << walk.transpose() << ", twist " << tw.v.transpose();
      EXPECT_EQ(moving, count) << "walk " << walk.transpose() << ", twist " << tw.v.transpose();
    }
  }
}

/// Mean velocity of the beams whose returns lie on walker i (robot frame); false when none does.
bool walker_beams_velocity(const Frame& f, std::size_t i, double radius, Vec2& mean) {
  Vec2 sum = Vec2::Zero();
  int count = 0;
  for (std::size_t b = 0; b < f.points.size(); ++b) {
    if (f.motion[b].surface < 0 || !((f.points[b] - f.walker_center[i]).norm() < radius + 0.02)) continue;
    sum += f.motion[b].velocity;
    ++count;
  }
  if (count == 0) return false;
  mean = sum / count;
  return true;
}

TEST(SurfaceTracking, TwoPeoplePassingShoulderToShoulderKeepTheirOwnVelocities) {
  // One walks away from the robot at 0.5 m/s, the other at it at 0.9 m/s, 0.52 m apart
  // side by side: for about half a second around their passing they are at one range and
  // the scan shows them as one surface. Hospital, holonomic (issue 12): a person walking at
  // the robot merged so with one walking away, took the other's velocity and read as walking
  // away for a second, and the robot stopped in their path.
  for (const Twist& tw : {Twist{{0.0, 0.0}, 0.0}, Twist{{0.3, 0.0}, 0.2}}) {
    const Walker away{{0.5, -0.3}, 0.25, {0.5, 0.0}};
    const Walker toward{{3.2, 0.22}, 0.25, {-0.9, 0.0}};
    const std::vector<Frame> frames = run(room(), {away, toward}, tw.v, tw.w, 3.0, 0.01, 7);
    int checked = 0;
    // From 1.2 s: the one walking at the robot is first seen 3.7 m away and its sideways
    // velocity, seen over 14 returns, takes that long to settle (0.3-0.5 m/s off before).
    for (std::size_t k = 30; k < frames.size(); ++k) {
      const Frame& f = frames[k];
      Vec2 va, vt;
      if (!walker_beams_velocity(f, 0, away.radius, va) || !walker_beams_velocity(f, 1, toward.radius, vt)) continue;
      // Each person's returns move with that person: within 0.35 m/s of their velocity.
      EXPECT_LT((va - f.walker_velocity[0]).norm(), 0.35)
          << "frame " << k << ": walking away at " << f.walker_velocity[0].transpose() << ", read " << va.transpose();
      EXPECT_LT((vt - f.walker_velocity[1]).norm(), 0.35)
          << "frame " << k << ": walking at the robot at " << f.walker_velocity[1].transpose() << ", read "
          << vt.transpose();
      ++checked;
    }
    EXPECT_GE(checked, 40) << "both people in view";
  }
}

TEST(SurfaceTracking, WheelSlipIsNotMotion) {
  // The robot is shifted 3 cm sideways at one scan without the odometry knowing: every
  // return moves at once, 0.75 m/s over that scan's 0.04 s.
  const std::vector<Frame> frames = run(room(), {}, {0.3, 0.0}, 0.2, 2.0, 0.01, 3, {0.0, 0.03}, 25);
  for (std::size_t k = 20; k < frames.size(); ++k) {
    for (const TrackedSurface& s : frames[k].surfaces) {
      EXPECT_FALSE(s.moving) << "frame " << k << ": v = " << s.velocity.transpose();
      EXPECT_LT(s.velocity.norm(), 0.1) << "frame " << k;
    }
  }
}

TEST(SurfaceTracking, ADoorwayFilledByAPersonMovesInThePropagatedScans) {
  // A wall 2 m ahead with a 0.7 m door that a person (r = 0.3 m) fills while walking at the
  // robot: there is no gap, so no gap point, and the paper's model plans the person as static.
  const std::vector<Segment> walls{{{2.0, -3.0}, {2.0, -0.35}}, {{2.0, 0.35}, {2.0, 3.0}}};
  const Walker person{{2.8, 0.0}, 0.3, {-0.6, 0.0}};
  SurfaceTracker tracker;
  std::vector<SurfaceMotion> motion;
  PolarScan scan(Scene{}.full_scan(512));
  for (int k = 0; k <= 12; ++k) {
    const double t = k / kRate;
    Scene scene;
    scene.segments = walls;
    scene.discs.push_back({person.start + t * person.velocity, person.radius});
    scan = PolarScan(scene.full_scan(512, 8.0));
    tracker.track(scan, Displacement{}, 1.0 / kRate, k > 0, motion);
    tracker.commit();
  }
  const long ahead = scan.beam_at(0.0);
  ASSERT_GE(ahead, 0);
  ASSERT_TRUE(motion[static_cast<std::size_t>(ahead)].moving);
  ScanPropagationConfig config;
  ScanPropagationWorkspace workspace;
  std::vector<BeamDynamics> without, with;
  assign_scan_dynamics(scan, {}, config, workspace, without);
  assign_scan_dynamics(scan, {}, config, workspace, with, &motion);
  EXPECT_FALSE(without[static_cast<std::size_t>(ahead)].dynamic);
  const BeamDynamics& d = with[static_cast<std::size_t>(ahead)];
  ASSERT_TRUE(d.dynamic);
  EXPECT_NEAR(d.velocity.x(), -0.6, 0.15);
  EXPECT_NEAR(d.velocity.y(), 0.0, 0.15);
  EXPECT_NEAR(d.range_rate, d.velocity.x(), 1e-9) << "straight ahead, r-dot is v_x";
  // The wall beside the door stays static.
  const long wall = scan.beam_at(std::atan2(-1.0, 2.0));
  EXPECT_FALSE(with[static_cast<std::size_t>(wall)].dynamic);
  EXPECT_FALSE(motion[static_cast<std::size_t>(wall)].moving);
}

TEST(SurfaceTracking, SurfaceMotionOfAnotherScanSizeIsRefused) {
  const PolarScan scan(Scene{{{{1.0, 0.0}, 0.3}}, {}}.full_scan(64));
  std::vector<SurfaceMotion> motion(10);
  ScanPropagationWorkspace workspace;
  std::vector<BeamDynamics> out;
  EXPECT_THROW(assign_scan_dynamics(scan, {}, ScanPropagationConfig{}, workspace, out, &motion), InvalidInput);
}

TEST(SurfaceTracking, InvalidConfigNamesTheParameter) {
  SurfaceTrackingConfig c;
  c.gate = 0.0;
  try {
    SurfaceTracker t(c);
    FAIL() << "accepted gate = 0";
  } catch (const InvalidConfig& e) {
    EXPECT_NE(std::string(e.what()).find("perception.surfaces.gate"), std::string::npos) << e.what();
  }
  c = SurfaceTrackingConfig{};
  c.min_beams = 1;
  EXPECT_THROW(SurfaceTracker{c}, InvalidConfig);
}

}  // namespace
