// CycleSchedule: when the node starts a planning cycle (hand-derived timelines at 10 Hz
// planning, times in s).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "dynamic_gap_ros/cycle_schedule.hpp"

using dynamic_gap_ros::CycleSchedule;

namespace {

// Runs the loop as the node does (a 1 ms poll) over [0, end): scans arrive at `scans`;
// returns the start times of the cycles.
std::vector<double> cycles(CycleSchedule schedule, const std::vector<double>& scans, double end) {
  std::vector<double> starts;
  std::size_t next_scan = 0;
  for (long tick = 0; tick * 1e-3 < end; ++tick) {
    const double now = tick * 1e-3;
    while (next_scan < scans.size() && scans[next_scan] <= now + 1e-12) schedule.scan_arrived(scans[next_scan++]);
    if (schedule.start(now)) starts.push_back(now);
  }
  return starts;
}

std::vector<double> every(double first, double step, double end) {
  std::vector<double> t;
  for (double x = first; x < end; x += step) t.push_back(x);
  return t;
}

}  // namespace

// A 25 Hz laser at 10 Hz planning: after the first cycle, every cycle starts on the tick a scan
// arrives (no scan held for the schedule), at 10 cycles per second on average.
TEST(CycleSchedule, EveryCycleStartsOnAScanOfA25HzLaser) {
  const std::vector<double> scans = every(0.013, 0.04, 10.0);
  const std::vector<double> starts = cycles(CycleSchedule(0.1, 0.5), scans, 10.0);
  ASSERT_GE(starts.size(), 99u);
  EXPECT_LE(starts.size(), 101u);
  for (std::size_t k = 1; k < starts.size(); ++k) {
    bool on_a_scan = false;
    for (double s : scans) on_a_scan = on_a_scan || std::abs(starts[k] - std::ceil(s * 1e3 - 1e-9) * 1e-3) < 1e-9;
    EXPECT_TRUE(on_a_scan) << "cycle " << k << " at " << starts[k];
  }
}

// A 10 Hz laser 10 ms after the nominal starts: each cycle starts on its scan, not at the
// nominal start on the previous one (90 ms old).
TEST(CycleSchedule, ALaserJustAfterTheScheduleIsNotWaitedOutByAPeriod) {
  const std::vector<double> starts = cycles(CycleSchedule(0.1, 0.5), every(0.01, 0.1, 2.0), 2.0);
  ASSERT_GE(starts.size(), 19u);
  for (std::size_t k = 1; k < starts.size(); ++k) {
    EXPECT_NEAR(std::fmod(starts[k], 0.1), 0.01, 1.5e-3) << "cycle " << k << " at " << starts[k];
  }
}

// A silent laser: one cycle per period, half a period after each nominal start.
TEST(CycleSchedule, ASilentLaserStillGetsACyclePerPeriod) {
  const std::vector<double> starts = cycles(CycleSchedule(0.1, 0.5), {}, 1.0);
  ASSERT_EQ(starts.size(), 10u);  // 0, then 0.15, 0.25, ..., 0.95
  EXPECT_EQ(starts[0], 0.0);
  for (std::size_t k = 1; k < starts.size(); ++k) EXPECT_NEAR(starts[k], 0.05 + 0.1 * k, 1.5e-3);
}

// A scan that arrived before its window does not start a cycle early: the cycle waits for a
// scan inside the window (here the next one, 40 ms later).
TEST(CycleSchedule, AScanBeforeTheWindowWaitsForAFresherOne) {
  CycleSchedule s(0.1, 0.5);
  ASSERT_TRUE(s.start(0.0));  // the first cycle at once; the next nominal start is 0.1
  s.scan_arrived(0.045);      // before the window [0.05, 0.15]
  EXPECT_FALSE(s.start(0.06));
  s.scan_arrived(0.085);
  EXPECT_TRUE(s.start(0.085));
}

TEST(CycleSchedule, AClockJumpingBackRestarts) {
  CycleSchedule s(0.1, 0.5);
  ASSERT_TRUE(s.start(100.0));
  EXPECT_FALSE(s.start(100.01));
  EXPECT_TRUE(s.start(1.0));  // a restarted bag
}

TEST(CycleSchedule, RefusesABadPeriodOrMargin) {
  EXPECT_THROW(CycleSchedule(0.0, 0.5), std::invalid_argument);
  EXPECT_THROW(CycleSchedule(0.1, 1.0), std::invalid_argument);
}
