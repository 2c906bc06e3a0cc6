// Scan propagation keeps static structure where moving people are [issue 11, item 1].
//
// Scenes are ray-cast exactly (synthetic_scene.hpp); the gap points are those the planner
// would get: detect_gaps + simplify_gaps on the scan, each with the velocity of the object it
// lies on (the people's, zero on walls). Algorithm 3 gives every return between two
// similarly-moving gap points their mean velocity: between two people walking side by side
// that is the wall behind them, which then walks off with them and leaves free space.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "dynamic_gap/detection.hpp"
#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/scoring.hpp"
#include "gap_factories.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::Disc;
using dynamic_gap::testing::Scene;
using dynamic_gap::testing::Segment;

namespace {

constexpr int kBeams = 512;

struct Person {
  Disc disc;
  Vec2 velocity;
};

/// The index of the person whose disc the point lies on (1 mm), -1 for the static scene.
long person_at(const std::vector<Person>& people, const Vec2& p) {
  for (std::size_t j = 0; j < people.size(); ++j) {
    if (std::abs((p - people[j].disc.center).norm() - people[j].disc.radius) < 1e-3) {
      return static_cast<long>(j);
    }
  }
  return -1;
}

Scene with_people(const std::vector<Segment>& walls, const std::vector<Person>& people,
                  double t) {
  Scene s{{}, walls};
  for (const Person& q : people) s.discs.push_back({q.disc.center + q.velocity * t, q.disc.radius});
  return s;
}

/// The end points of the simplified gaps, each with the velocity of what it lies on.
std::vector<GapPoint> detected_points(const PolarScan& scan, const std::vector<Person>& people) {
  const DetectionConfig dc;
  std::vector<GapPoint> out;
  for (const Gap& g : simplify_gaps(scan, detect_gaps(scan, dc), dc)) {
    for (Side s : kSides) {
      GapPoint p = g.point(s);
      const long who = scan.is_free(p.beam) ? -1 : person_at(people, scan.point(p.beam));
      p.velocity = who >= 0 ? people[static_cast<std::size_t>(who)].velocity : Vec2::Zero();
      out.push_back(p);
    }
  }
  return out;
}

/// Every beam whose L_0 point lies on a wall, or that a person covers at t = 0 with a wall
/// behind it, holds in every L_k an obstacle no farther than the wall (1 cm): the wall never
/// becomes free nor recedes. Returns the number of beams checked.
int expect_walls_kept(const PropagatedScans& s, const PolarScan& scan,
                      const std::vector<Segment>& walls, const std::vector<Person>& people) {
  const Scene static_scene{{}, walls};
  int checked = 0;
  for (std::size_t b = 0; b < scan.size(); ++b) {
    const double wall = static_scene.cast(scan.axis(b));
    if (!(wall < scan.range_max())) continue;  // no wall within range in this beam
    ++checked;
    for (std::size_t k = 0; k < s.steps(); ++k) {
      EXPECT_TRUE(s.occupied(k, b)) << "wall beam " << b << " free at t = " << s.time(k);
      EXPECT_LE(s.range(k, b), wall + 0.01) << "wall beam " << b << " at t = " << s.time(k);
    }
  }
  return checked;
}

/// d(pose; walls as scanned without the people): what the static scan says at every t_k.
double static_distance(const std::vector<Segment>& walls, const Vec2& pose) {
  const PropagatedScans walls_only =
      propagate_scan(PolarScan(Scene{{}, walls}.full_scan(kBeams)), {}, {});
  return scan_distance(walls_only, 0, pose, 0.5);
}

/// The number of beams whose L_0 point is on a wall and whose model is dynamic.
int moving_wall_beams(const PropagatedScans& s, const PolarScan& scan,
                      const std::vector<Person>& people) {
  int moving = 0;
  for (std::size_t b = 0; b < scan.size(); ++b) {
    if (scan.is_free(b) || person_at(people, scan.point(b)) >= 0) continue;
    moving += s.dynamics()[b].dynamic;
  }
  return moving;
}

/// The beam of the person's centre at t = 0 moves with the person's velocity.
void expect_person_moves(const PropagatedScans& s, const PolarScan& scan, const Person& q) {
  const long c = scan.beam_at(bearing_of(q.disc.center));
  ASSERT_GE(c, 0);
  const BeamDynamics& d = s.dynamics()[static_cast<std::size_t>(c)];
  EXPECT_TRUE(d.dynamic) << "centre beam " << c;
  EXPECT_NEAR((d.velocity - q.velocity).norm(), 0.0, 1e-9) << "centre beam " << c;
}

}  // namespace

TEST(ScanPropagationStatic, TwoPeopleSideBySideInFrontOfAWall) {
  // A wall 4 m ahead; two people 1 m apart at 2 m walking sideways together at 0.5 m/s.
  // Simplification merges the gap between them into one whose ends are the two people's
  // inner edges: Algorithm 3 moves the wall between them (and, round the circle, all of it).
  const std::vector<Segment> walls{{{4.0, -4.0}, {4.0, 4.0}}};
  const Vec2 v(0.0, 0.5);
  const std::vector<Person> people{{{{2.0, -0.5}, 0.25}, v}, {{{2.0, 0.5}, 0.25}, v}};
  const PolarScan scan(with_people(walls, people, 0.0).full_scan(kBeams));
  const PropagatedScans s = propagate_scan(scan, detected_points(scan, people), {});
  EXPECT_EQ(moving_wall_beams(s, scan, people), 0);
  for (const Person& q : people) expect_person_moves(s, scan, q);
  EXPECT_GT(expect_walls_kept(s, scan, walls, people), 100);
  // A pose 0.2 m from the wall, straight ahead between the two people's start positions:
  // at every t_k the wall is as near to it as in the static scan (0.2 m: beam 256 is on the
  // axis through it).
  const Vec2 pose(3.8, 0.0);
  const double wall = static_distance(walls, pose);
  EXPECT_NEAR(wall, 0.2, 1e-9);
  for (std::size_t k = 0; k < s.steps(); ++k) {
    EXPECT_LE(scan_distance(s, k, pose, 0.5), wall + 1e-9) << "t = " << s.time(k);
  }
}

TEST(ScanPropagationStatic, PersonWalkingAlongAWall) {
  // A wall 1 m to the left; a person touching it (centre 0.3 m from it) 3 m ahead, walking
  // along it toward the robot's side. The person's left edge joins the wall without a range
  // jump (one surface); its right edge looks past it at the far wall or free space.
  const std::vector<Segment> walls{{{-4.0, 1.0}, {6.0, 1.0}}};
  const Person person{{{3.0, 0.7}, 0.25}, {-0.5, 0.0}};
  const std::vector<Person> people{person};
  const PolarScan scan(with_people(walls, people, 0.0).full_scan(kBeams));
  const PropagatedScans s = propagate_scan(scan, detected_points(scan, people), {});
  expect_person_moves(s, scan, person);
  // Wall beams farther than 1 m from the person do not move with it (they are one surface
  // with it, but no tracked point there says they move).
  for (std::size_t b = 0; b < scan.size(); ++b) {
    if (scan.is_free(b) || person_at(people, scan.point(b)) >= 0) continue;
    const double from_person = (scan.point(b) - person.disc.center).norm() - person.disc.radius;
    if (from_person > 1.0) EXPECT_FALSE(s.dynamics()[b].dynamic) << "wall beam " << b;
  }
  EXPECT_GT(expect_walls_kept(s, scan, walls, people), 100);
  // A pose 0.2 m from the wall beside the person's start (the wall meets the scan at grazing
  // incidence there: its beams are 12 cm apart along it): the wall stays as near as in the
  // static scan at every t_k (while the person covers the wall there, it is nearer still).
  const Vec2 pose(3.0, 0.8);
  const double wall = static_distance(walls, pose);
  EXPECT_LT(wall, 0.21);
  for (std::size_t k = 0; k < s.steps(); ++k) {
    EXPECT_LE(scan_distance(s, k, pose, 0.5), wall + 1e-9) << "t = " << s.time(k);
  }
}

TEST(ScanPropagationStatic, PersonCrossingInFrontOfADoorway) {
  // A wall 4 m ahead with a 1.2 m doorway (y in [0, 1.2]) and nothing within range behind
  // it; a person at 2.5 m crossing in front of it at 0.5 m/s. The wall the person covers at
  // t = 0 must not become free once it has left; the doorway's free beams must not be
  // closed: in L_k a beam free in L_0 holds only the moved person.
  const std::vector<Segment> walls{{{4.0, -4.0}, {4.0, 0.0}}, {{4.0, 1.2}, {4.0, 4.0}}};
  const Person person{{{2.5, -0.6}, 0.25}, {0.0, 0.5}};
  const std::vector<Person> people{person};
  const PolarScan scan(with_people(walls, people, 0.0).full_scan(kBeams));
  const PropagatedScans s = propagate_scan(scan, detected_points(scan, people), {});
  expect_person_moves(s, scan, person);
  EXPECT_EQ(moving_wall_beams(s, scan, people), 0);
  // The wall is within the 5 m range for |y| < 3 m: 2 atan(3/4) less the doorway's
  // atan(1.2/4), 57 degrees or 81 beams.
  EXPECT_GE(expect_walls_kept(s, scan, walls, people), 80);
  int door_beams = 0;
  for (std::size_t b = 0; b < scan.size(); ++b) {
    if (!scan.is_free(b)) continue;
    const double bearing = scan.bearing(b);
    door_beams += bearing > 0.0 && bearing < std::atan2(1.2, 4.0);
    for (std::size_t k = 1; k < s.steps(); ++k) {
      if (!s.occupied(k, b)) continue;
      const Disc moved{person.disc.center + person.velocity * s.time(k), person.disc.radius};
      EXPECT_NEAR((s.point(k, b) - moved.center).norm(), moved.radius, 0.01)
          << "free beam " << b << " closed at t = " << s.time(k);
    }
  }
  EXPECT_GT(door_beams, 20);
}

TEST(ScanPropagationStatic, WallBetweenTwoPeopleTrackedOnlyAtTheirEdgesStaysStatic) {
  // As above, but the tracker gives only the people's edge beams (a gap between their inner
  // edges, as merged gaps have): areSimilar moved every wall beam between two of them.
  const std::vector<Segment> walls{{{4.0, -4.0}, {4.0, 4.0}}};
  const Vec2 v(0.0, 0.5);
  const std::vector<Person> people{{{{2.0, -0.5}, 0.25}, v}, {{{2.0, 0.5}, 0.25}, v}};
  const PolarScan scan(with_people(walls, people, 0.0).full_scan(kBeams));
  std::vector<GapPoint> edges;
  for (std::size_t b = 0; b < scan.size(); ++b) {
    if (scan.is_free(b) || person_at(people, scan.point(b)) < 0) continue;
    const bool first = person_at(people, scan.point(b - 1)) < 0;
    const bool last = person_at(people, scan.point(b + 1)) < 0;
    if (first || last) edges.push_back(dynamic_gap::testing::at_beam(scan, b, v));
  }
  ASSERT_EQ(edges.size(), 4u);
  const PropagatedScans s = propagate_scan(scan, edges, {});
  EXPECT_EQ(moving_wall_beams(s, scan, people), 0);
  for (const Person& q : people) expect_person_moves(s, scan, q);
  EXPECT_GT(expect_walls_kept(s, scan, walls, people), 100);
}
