// SnapshotBuffer: staleness, out-of-order stamps, odometry at a scan's stamp.
#include <gtest/gtest.h>

#include <string>

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap_ros/snapshot_buffer.hpp"

using namespace dynamic_gap_ros;

namespace {

StampedScan scan_at(double t) {
  StampedScan s;
  s.scan.angle_min = -1.0;
  s.scan.angle_increment = 0.1;
  s.scan.range_min = 0.1;
  s.scan.range_max = 5.0;
  s.scan.ranges.assign(21, 2.0);
  s.stamp = t;
  return s;
}

StampedOdometry odom_at(double t, double x, double yaw = 0.0) {
  StampedOdometry o;
  o.odom.pose.position = dynamic_gap::Vec2(x, 0.0);
  o.odom.pose.yaw = yaw;
  o.odom.ego.linear_velocity = dynamic_gap::Vec2(x, 0.0);
  o.stamp = t;
  return o;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(SnapshotBuffer, MissingDataIsNamed) {
  SnapshotBuffer b(0.5, 0.5);
  EXPECT_EQ(b.staleness(0.0), "no scan received yet");
  b.offer_scan(scan_at(1.0));
  EXPECT_EQ(b.staleness(1.0), "no odometry received yet");
  EXPECT_EQ(b.odometry_at(1.0).refusal, "no odometry received yet");
  EXPECT_EQ(b.path().refusal, "no goal or path received yet");
}

TEST(SnapshotBuffer, StaleScanOrOdometryIsRefusedWithAgeAndTimeout) {
  SnapshotBuffer b(0.5, 0.3);
  b.offer_scan(scan_at(1.0));
  b.offer_odometry(odom_at(1.0, 0.0));
  EXPECT_EQ(b.staleness(1.29), "");
  const std::string odom_stale = b.staleness(1.4);  // odometry 0.4 s > 0.3 s, scan 0.4 s < 0.5 s
  EXPECT_TRUE(contains(odom_stale, "newest odometry 0.4")) << odom_stale;
  EXPECT_TRUE(contains(odom_stale, "odom_timeout = 0.3 s")) << odom_stale;
  b.offer_odometry(odom_at(1.5, 0.0));
  const std::string scan_stale = b.staleness(1.6);
  EXPECT_TRUE(contains(scan_stale, "newest scan 0.6")) << scan_stale;
  EXPECT_TRUE(contains(scan_stale, "scan_timeout = 0.5 s")) << scan_stale;
  b.set_timeouts(1.0, 1.0);
  EXPECT_EQ(b.staleness(1.6), "");
}

TEST(SnapshotBuffer, StampsThatDoNotAdvanceAreDroppedAndCounted) {
  SnapshotBuffer b(0.5, 0.5);
  EXPECT_TRUE(b.offer_scan(scan_at(2.0)));
  EXPECT_FALSE(b.offer_scan(scan_at(1.5)));  // older
  EXPECT_FALSE(b.offer_scan(scan_at(2.0)));  // same stamp twice
  EXPECT_TRUE(b.offer_scan(scan_at(2.1)));
  EXPECT_TRUE(b.offer_odometry(odom_at(2.0, 0.0)));
  EXPECT_FALSE(b.offer_odometry(odom_at(1.0, 0.0)));
  EXPECT_EQ(b.dropped_out_of_order(), 3u);
  const std::vector<StampedScan> scans = b.take_scans();
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_EQ(scans[0].stamp, 2.0);
  EXPECT_EQ(scans[1].stamp, 2.1);
  EXPECT_TRUE(b.take_scans().empty());  // taken once
  EXPECT_EQ(*b.latest_scan_stamp(), 2.1);
}

TEST(SnapshotBuffer, TooManyWaitingScansDropTheOldest) {
  SnapshotBuffer b(0.5, 0.5);
  const std::size_t n = SnapshotBuffer::kMaxPendingScans + 5;
  for (std::size_t i = 0; i < n; ++i) b.offer_scan(scan_at(0.1 * static_cast<double>(i)));
  const std::vector<StampedScan> scans = b.take_scans();
  ASSERT_EQ(scans.size(), SnapshotBuffer::kMaxPendingScans);
  EXPECT_DOUBLE_EQ(scans.front().stamp, 0.5);
  EXPECT_EQ(b.dropped_overflow(), 5u);
}

TEST(SnapshotBuffer, OdometryAtAScanStampIsInterpolated) {
  SnapshotBuffer b(0.5, 0.2);
  b.offer_odometry(odom_at(1.0, 0.0, 3.0));
  b.offer_odometry(odom_at(2.0, 1.0, -3.0));  // yaw crosses +-pi: the short way round
  const OrRefusal<OdometrySample> mid = b.odometry_at(1.25);
  ASSERT_TRUE(mid.value) << mid.refusal;
  EXPECT_DOUBLE_EQ(mid.value->pose.position.x(), 0.25);
  EXPECT_DOUBLE_EQ(mid.value->ego.linear_velocity.x(), 0.25);
  // 3.0 -> -3.0 is +0.283 rad the short way; a quarter of it past 3.0.
  const double step = dynamic_gap::wrap_angle(-3.0 - 3.0);
  EXPECT_NEAR(mid.value->pose.yaw, dynamic_gap::wrap_angle(3.0 + 0.25 * step), 1e-12);
  EXPECT_GT(std::abs(mid.value->pose.yaw), 3.0);
  // Slightly newer than the newest sample: the newest is used.
  EXPECT_DOUBLE_EQ(b.odometry_at(2.1).value->pose.position.x(), 1.0);
  // Far newer: refused, with the timeout named.
  const OrRefusal<OdometrySample> late = b.odometry_at(2.5);
  EXPECT_FALSE(late.value);
  EXPECT_TRUE(contains(late.refusal, "odom_timeout = 0.2 s")) << late.refusal;
  // Far older than the history: refused too.
  EXPECT_FALSE(b.odometry_at(0.5).value);
}

TEST(SnapshotBuffer, PathIsKeptUntilCleared) {
  SnapshotBuffer b(0.5, 0.5);
  b.set_path({{dynamic_gap::Vec2(1.0, 2.0)}, 3.0});
  ASSERT_TRUE(b.path().value);
  EXPECT_EQ(b.path().value->points.front(), dynamic_gap::Vec2(1.0, 2.0));
  b.clear_path();
  EXPECT_FALSE(b.path().value);
}

// Scans dropped before the buffer (a missing transform) are named in the staleness, not
// hidden behind "no scan received yet".
TEST(SnapshotBuffer, DroppedScansAreNamedWithTheirReason) {
  SnapshotBuffer b(0.5, 0.5);
  b.note_dropped_scan("no transform base_link <- laser");
  b.note_dropped_scan("no transform base_link <- laser_2");
  EXPECT_EQ(b.staleness(0.0), "no scan accepted yet; 2 scan(s) dropped since, the last because no transform "
                              "base_link <- laser_2");
  b.offer_scan(scan_at(1.0));
  b.offer_odometry(odom_at(1.0, 0.0));
  EXPECT_EQ(b.staleness(1.1), "");  // accepted: the drops are history
  b.note_dropped_scan("newest transform base_link <- laser is 0.5 s older than the data");
  const std::string s = b.staleness(2.0);
  EXPECT_TRUE(contains(s, "newest scan 1 s old (scan_timeout = 0.5 s)")) << s;
  EXPECT_TRUE(contains(s, "1 scan(s) dropped since the last accepted one, the last because newest transform")) << s;
}

// A scan 0.3 s past the newest odometry was paired with it under odom_timeout (0.5 s); with
// the pairing tolerance (the node's and plugin's transform_tolerance, 0.2 s) it is refused
// and the refusal says which bound and that nothing is extrapolated.
TEST(SnapshotBuffer, PairingToleranceRefusesOdometryTooFarFromTheScan) {
  SnapshotBuffer b(0.5, 0.5);
  b.offer_odometry(odom_at(1.0, 0.0));
  b.offer_odometry(odom_at(1.1, 0.1));
  EXPECT_TRUE(b.odometry_at(1.4).value);  // 0.3 s <= odom_timeout
  b.set_pairing_tolerance(0.2);
  const OrRefusal<OdometrySample> late = b.odometry_at(1.4);
  EXPECT_FALSE(late.value);
  EXPECT_TRUE(contains(late.refusal, "transform_tolerance = 0.2 s")) << late.refusal;
  EXPECT_TRUE(contains(late.refusal, "not extrapolated")) << late.refusal;
  EXPECT_TRUE(b.odometry_at(1.25).value);  // 0.15 s: held
  EXPECT_FALSE(b.odometry_at(0.75).value);  // 0.25 s before the oldest
  b.set_pairing_tolerance(0.8);  // looser than odom_timeout: odom_timeout still bounds
  EXPECT_TRUE(contains(b.odometry_at(1.7).refusal, "odom_timeout = 0.5 s"));
}
