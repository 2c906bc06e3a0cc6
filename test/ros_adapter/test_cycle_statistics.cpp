// CycleStatistics: windowed median and max of the cycle's stage times (hand-derived values).
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <vector>

#include "dynamic_gap_ros/cycle_statistics.hpp"

using namespace dynamic_gap_ros;

namespace {
const StageSummary* find(const WindowSummary& w, const std::string& name) {
  for (const StageSummary& s : w.stages) {
    if (s.name == name) return &s;
  }
  return nullptr;
}
}  // namespace

TEST(Median, OddAndEvenCounts) {
  std::vector<double> odd{5.0, 1.0, 3.0};  // sorted 1 3 5
  EXPECT_EQ(median(odd), 3.0);
  std::vector<double> even{4.0, 1.0, 10.0, 2.0};  // sorted 1 2 4 10: (2 + 4) / 2
  EXPECT_EQ(median(even), 3.0);
  std::vector<double> one{7.5};
  EXPECT_EQ(median(one), 7.5);
  std::vector<double> none;
  EXPECT_THROW(median(none), std::invalid_argument);
}

// Cycles at 0.0, 0.4, 0.8 and 1.0 s with a 1 s period: the fourth completes the window.
TEST(CycleStatistics, SummarisesAWindowOfCycles) {
  CycleStatistics stats(1.0);
  EXPECT_FALSE(stats.record(0.0, {{"cycle", 2.0}, {"total", 1.5}}, "ok"));
  EXPECT_FALSE(stats.record(0.4, {{"cycle", 8.0}, {"total", 7.0}}, "ok"));
  EXPECT_FALSE(stats.record(0.8, {{"cycle", 0.5}}, "refused: no goal"));  // refused: no core stages
  const std::optional<WindowSummary> w = stats.record(1.0, {{"cycle", 3.0}, {"total", 2.0}}, "no_safe_trajectory: x");
  ASSERT_TRUE(w);
  EXPECT_EQ(w->start, 0.0);
  EXPECT_EQ(w->end, 1.0);
  EXPECT_EQ(w->cycles, 4u);
  EXPECT_EQ(w->last_status, "no_safe_trajectory: x");
  ASSERT_EQ(w->stages.size(), 2u);
  EXPECT_EQ(w->stages[0].name, "cycle");  // first-recorded order
  EXPECT_EQ(w->stages[1].name, "total");
  const StageSummary* cycle = find(*w, "cycle");
  EXPECT_EQ(cycle->count, 4u);
  EXPECT_EQ(cycle->median, 2.5);  // 0.5 2 3 8: (2 + 3) / 2
  EXPECT_EQ(cycle->max, 8.0);
  const StageSummary* total = find(*w, "total");
  EXPECT_EQ(total->count, 3u);
  EXPECT_EQ(total->median, 2.0);  // 1.5 2 7
  EXPECT_EQ(total->max, 7.0);
}

// The next window starts at the end of the last one and holds only its own samples.
TEST(CycleStatistics, WindowsDoNotShareSamples) {
  CycleStatistics stats(0.5);
  stats.record(0.0, {{"cycle", 100.0}, {"total", 90.0}}, "ok");
  ASSERT_TRUE(stats.record(0.5, {{"cycle", 100.0}, {"total", 90.0}}, "ok"));
  EXPECT_FALSE(stats.record(0.7, {{"cycle", 1.0}}, "refused: a"));
  const std::optional<WindowSummary> w = stats.record(1.0, {{"cycle", 3.0}}, "refused: b");
  ASSERT_TRUE(w);
  EXPECT_EQ(w->start, 0.5);
  EXPECT_EQ(w->cycles, 2u);
  ASSERT_EQ(w->stages.size(), 1u);  // no "total" in this window: nothing planned
  EXPECT_EQ(w->stages[0].median, 2.0);
  EXPECT_EQ(w->stages[0].max, 3.0);
}

// A clock that jumps back (a bag restarted under use_sim_time) restarts the window.
TEST(CycleStatistics, ClockJumpingBackRestartsTheWindow) {
  CycleStatistics stats(1.0);
  stats.record(100.0, {{"cycle", 50.0}}, "ok");
  EXPECT_FALSE(stats.record(5.0, {{"cycle", 1.0}}, "ok"));  // 100 -> 5: a new window from 5 s
  const std::optional<WindowSummary> w = stats.record(6.0, {{"cycle", 3.0}}, "ok");
  ASSERT_TRUE(w);
  EXPECT_EQ(w->start, 5.0);
  EXPECT_EQ(w->cycles, 2u);
  EXPECT_EQ(w->stages[0].max, 3.0);  // the 50 ms of the old clock is gone
}

TEST(CycleStatistics, RefusesANonPositivePeriod) {
  EXPECT_THROW(CycleStatistics(0.0), std::invalid_argument);
  EXPECT_THROW(CycleStatistics(-1.0), std::invalid_argument);
}

// A long window (diagnostics_period of an hour at 25 Hz) keeps at most kMaxSamplesPerStage
// samples per stage: the count and the max stay exact, the median is that of an unbiased
// sample (here within 3 % of the range of a uniform ramp's true median).
TEST(CycleStatistics, MemoryStaysBoundedOverALongWindow) {
  CycleStatistics stats(3600.0);
  const std::size_t cycles = 90000;
  std::optional<WindowSummary> w;
  for (std::size_t k = 0; k < cycles; ++k) {
    // A ramp 0 .. cycles-1 visited in a scrambled order (the multiplier is coprime to cycles).
    const double v = static_cast<double>((k * 7919) % cycles);
    w = stats.record(0.04 * static_cast<double>(k), {{"cycle", v}, {"total", 2.0 * v}}, "ok");
    ASSERT_LE(stats.stored_samples(), 2 * CycleStatistics::kMaxSamplesPerStage);
  }
  w = stats.record(3600.0, {{"cycle", 0.0}, {"total", 0.0}}, "ok");
  ASSERT_TRUE(w);
  const StageSummary* cycle = find(*w, "cycle");
  EXPECT_EQ(cycle->count, cycles + 1);
  EXPECT_EQ(cycle->max, static_cast<double>(cycles - 1));
  EXPECT_NEAR(cycle->median, 0.5 * cycles, 0.03 * cycles);
  EXPECT_EQ(find(*w, "total")->max, 2.0 * static_cast<double>(cycles - 1));
}

// Within kMaxSamplesPerStage samples the median is exact, as in the hand-derived test above.
TEST(CycleStatistics, ShortWindowsKeepEverySample) {
  CycleStatistics stats(100.0);
  for (std::size_t k = 0; k < CycleStatistics::kMaxSamplesPerStage - 1; ++k) {
    stats.record(0.01 * static_cast<double>(k), {{"cycle", static_cast<double>(k)}}, "ok");
  }
  const std::optional<WindowSummary> w = stats.record(100.0, {{"cycle", 1e6}}, "ok");
  ASSERT_TRUE(w);
  // 0 .. n-2 and 1e6: n values, the middle ones (n/2 - 1) and n/2 (n even).
  const double n = static_cast<double>(CycleStatistics::kMaxSamplesPerStage);
  EXPECT_EQ(find(*w, "cycle")->median, 0.5 * ((n / 2 - 1) + n / 2));
}
