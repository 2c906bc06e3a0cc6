// propagate_scan into a caller-owned output and workspace (issue 14): the same scans bit for
// bit as the value-returning function, and no heap allocation once both are warm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "gap_factories.hpp"
#include "synthetic_scene.hpp"
// Last: it declares the C allocators, which the headers above declare first (mm_malloc.h).
#include "allocation_counter.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::at_beam;
using dynamic_gap::testing::CountedAllocations;
using dynamic_gap::testing::Disc;
using dynamic_gap::testing::kAllocationCounterAvailable;
using dynamic_gap::testing::Scene;

namespace {

/// A random scene: a few walls and discs; gap points at the discs' edge beams and at random
/// wall beams, with random velocities and velocity sigmas (some unconverged).
struct Case {
  PolarScan scan;
  std::vector<GapPoint> points;
};

Case random_case(std::mt19937& rng, int beams) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), r01(0.0, 1.0);
  Scene scene;
  for (int w = 0, walls = 1 + static_cast<int>(3 * r01(rng)); w < walls; ++w) {
    const Vec2 a(3.0 * u(rng), 3.0 * u(rng)), d(2.0 * u(rng), 2.0 * u(rng));
    if (a.norm() < 0.5) continue;
    scene.segments.push_back({a, a + d});
  }
  for (int k = 0, discs = 1 + static_cast<int>(4 * r01(rng)); k < discs; ++k) {
    const Vec2 c(2.5 * u(rng), 2.5 * u(rng));
    if (c.norm() < 0.6) continue;
    scene.discs.push_back({c, 0.1 + 0.25 * r01(rng)});
  }
  Case out{PolarScan(scene.full_scan(beams)), {}};
  const PolarScan& s = out.scan;
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (s.is_free(i)) continue;
    const bool edge = s.is_free((i + n - 1) % n) || s.is_free((i + 1) % n) ||
                      std::abs(s.range(i) - s.range((i + 1) % n)) > 0.3;
    if (!edge && r01(rng) > 0.02) continue;
    const Vec2 v = r01(rng) < 0.2 ? Vec2::Zero() : Vec2(1.2 * u(rng), 1.2 * u(rng));
    GapPoint p = at_beam(s, i, v);
    p.velocity_std = Vec2(0.6 * r01(rng), 0.6 * r01(rng));
    out.points.push_back(p);
  }
  return out;
}

void expect_same(const PropagatedScans& a, const PropagatedScans& b) {
  ASSERT_EQ(a.steps(), b.steps());
  ASSERT_EQ(a.beams(), b.beams());
  EXPECT_EQ(a.times(), b.times());
  for (std::size_t k = 0; k < a.steps(); ++k) {
    EXPECT_EQ(a.max_reach(k), b.max_reach(k));
    for (std::size_t i = 0; i < a.beams(); ++i) {
      ASSERT_EQ(a.range(k, i), b.range(k, i)) << "k " << k << " beam " << i;
      ASSERT_EQ(a.point(k, i), b.point(k, i)) << "k " << k << " beam " << i;
      ASSERT_EQ(a.source(k, i), b.source(k, i)) << "k " << k << " beam " << i;
      ASSERT_EQ(a.reach(k, i), b.reach(k, i)) << "k " << k << " beam " << i;
    }
    ASSERT_EQ(a.hidden_count(k), b.hidden_count(k)) << "k " << k;
    for (std::size_t j = 0; j < a.hidden_count(k); ++j) ASSERT_EQ(a.hidden(k)[j], b.hidden(k)[j]);
  }
  ASSERT_EQ(a.dynamics().size(), b.dynamics().size());
  for (std::size_t i = 0; i < a.dynamics().size(); ++i) {
    const BeamDynamics &x = a.dynamics()[i], &y = b.dynamics()[i];
    ASSERT_EQ(x.dynamic, y.dynamic) << i;
    ASSERT_EQ(x.velocity, y.velocity) << i;
    ASSERT_EQ(x.range_rate, y.range_rate) << i;
    ASSERT_EQ(x.bearing_rate, y.bearing_rate) << i;
    ASSERT_EQ(x.right_neighbour, y.right_neighbour) << i;
    ASSERT_EQ(x.left_neighbour, y.left_neighbour) << i;
    ASSERT_EQ(x.model_point, y.model_point) << i;
    ASSERT_EQ(x.velocity_std, y.velocity_std) << i;
  }
}

}  // namespace

TEST(ScanPropagationWorkspace, ReusedWorkspaceGivesTheValueFunctionsScans) {
  // Seeded property: one workspace and one output across scenes, beam counts and horizons.
  std::mt19937 rng(14);
  ScanPropagationWorkspace workspace;
  PropagatedScans reused;
  const int beam_counts[] = {512, 128, 512, 1024, 360};
  for (int trial = 0; trial < 60; ++trial) {
    const Case c = random_case(rng, beam_counts[trial % 5]);
    ScanPropagationConfig config;
    config.horizon = trial % 7 == 3 ? 2.0 : 5.0;
    config.unknown_depth = trial % 3 == 1 ? 0.5 : 0.0;
    const PropagatedScans fresh = propagate_scan(c.scan, c.points, config);
    propagate_scan(c.scan, c.points, config, workspace, reused);
    SCOPED_TRACE(trial);
    expect_same(reused, fresh);
    EXPECT_EQ(assign_scan_dynamics(c.scan, c.points, config).size(), c.scan.size());
  }
}

TEST(ScanPropagationWorkspace, MovedBeamsAreTheBeamsHoldingAMovingPoint) {
  // Seeded property: moved(k) (what MovingObstacles::gather reads instead of every beam's
  // source) flags exactly the beams of L_k whose point came from a dynamic beam of L_0; with
  // a reused workspace, across beam counts.
  std::mt19937 rng(41);
  ScanPropagationWorkspace workspace;
  PropagatedScans scans;
  const int beam_counts[] = {512, 360, 1024};
  std::size_t moved_total = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Case c = random_case(rng, beam_counts[trial % 3]);
    propagate_scan(c.scan, c.points, ScanPropagationConfig{}, workspace, scans);
    SCOPED_TRACE(trial);
    for (std::size_t k = 0; k < scans.steps(); ++k) {
      std::vector<std::int32_t> expected;
      for (std::size_t b = 0; b < scans.beams(); ++b) {
        const long src = scans.source(k, b);
        if (src >= 0 && scans.dynamics()[static_cast<std::size_t>(src)].dynamic) {
          expected.push_back(static_cast<std::int32_t>(b));
        }
      }
      std::vector<std::int32_t> listed;
      for (std::size_t b = 0; b < scans.beams(); ++b) {
        const std::uint8_t flag = scans.moved(k)[b];
        ASSERT_LE(flag, 1) << "k " << k << " beam " << b;
        if (flag) listed.push_back(static_cast<std::int32_t>(b));
      }
      ASSERT_EQ(listed, expected) << "k " << k;
      moved_total += listed.size();
    }
  }
  EXPECT_GT(moved_total, 1000u);  // the scenes move: the property is not vacuous
}

TEST(ScanPropagationWorkspace, WarmWorkspaceAllocatesNothing) {
  if (!kAllocationCounterAvailable) GTEST_SKIP() << "AddressSanitizer owns malloc";
  // Two cycles of one scene, the disc moved a little: the second call reuses every buffer.
  auto make = [](double shift) {
    const Scene scene{{Disc{{1.5 + shift, 0.4}, 0.3}}, {{{-3.0, 2.0}, {3.0, 2.0}}}};
    Case c{PolarScan(scene.full_scan(512)), {}};
    for (std::size_t i = 0; i < c.scan.size(); ++i) {
      const std::size_t n = c.scan.size();
      if (c.scan.is_free(i)) continue;
      if (std::abs(c.scan.range(i) - c.scan.range((i + 1) % n)) > 0.3 ||
          std::abs(c.scan.range(i) - c.scan.range((i + n - 1) % n)) > 0.3) {
        GapPoint p = at_beam(c.scan, i, {-0.8, 0.3});
        p.velocity_std = {0.5, 0.4};  // unconverged: scans carry a reach
        c.points.push_back(p);
      }
    }
    return c;
  };
  const Case first = make(0.0), second = make(0.05);
  const ScanPropagationConfig config;
  ScanPropagationWorkspace workspace;
  PropagatedScans out;
  propagate_scan(first.scan, first.points, config, workspace, out);
  propagate_scan(second.scan, second.points, config, workspace, out);  // warm-up of both
  long count = 0;
  {
    CountedAllocations counted;
    propagate_scan(first.scan, first.points, config, workspace, out);
    count = counted.count();
  }
  EXPECT_EQ(count, 0);
  EXPECT_GT(out.dynamic_beams(), 0u);
  expect_same(out, propagate_scan(first.scan, first.points, config));
}

TEST(ScanPropagationWorkspace, BeamOfIsBeamAtOfTheBearing) {
  // Seeded property: random points, points within 1e-12 .. 1e-6 rad of a bisector (some
  // tiny or huge); full circles (also one whose last beam overlaps the first) and
  // a partial field of view (always the atan2).
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0), r01(0.0, 1.0);
  const Scene scene{{}, {{{-3.0, 2.0}, {3.0, 2.0}}}};
  const PolarScan scans[] = {PolarScan(scene.full_scan(512)), PolarScan(scene.full_scan(360)),
                             PolarScan(scene.scan(180, -1.0, 0.01)),
                             PolarScan(scene.scan(400, -kPi, kTwoPi / 399.5))};
  for (const PolarScan& scan : scans) {
    const PropagatedScans s = propagate_scan(scan, {}, ScanPropagationConfig{});
    const long n = static_cast<long>(s.beams());
    for (int trial = 0; trial < 20000; ++trial) {
      Vec2 p(4.0 * u(rng), 4.0 * u(rng));
      if (trial % 2 == 1) {  // near a bisector
        const double j = std::floor(r01(rng) * n) + 0.5;
        const double off = std::pow(10.0, -12.0 + 6.0 * r01(rng)) * (u(rng) > 0 ? 1 : -1);
        p = (trial % 10 == 1 ? 1e-6 : trial % 10 == 3 ? 1e6 : 0.2 + 4.0 * r01(rng)) *
            Vec2(std::cos(s.angle_min() + j * s.angle_increment() + off),
                 std::sin(s.angle_min() + j * s.angle_increment() + off));
      }
      const long want = s.beam_at(bearing_of(p));
      ASSERT_EQ(s.beam_of(p), want) << "trial " << trial;
    }
  }
}
