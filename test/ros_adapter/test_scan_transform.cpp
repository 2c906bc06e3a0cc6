// scan_in_base_frame: a laser mounted with an offset, a yaw or upside down must give the
// scan the base frame would see. Expected ranges are derived by hand from walls in the base
// frame; the tolerance is the documented bound |dr/dbearing| * increment / 2.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap_ros/scan_transform.hpp"

using dynamic_gap::kPi;
using dynamic_gap_ros::scan_in_base_frame;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Isometry3d mounting(double x, double y, double yaw, double roll = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, 0.1);
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

/// A laser scan of n beams over the full circle from -pi; range(theta) gives each reading.
template <typename Range>
sensor_msgs::LaserScan laser(int n, Range range, double range_max = 10.0) {
  sensor_msgs::LaserScan s;
  s.angle_min = -kPi;
  s.angle_increment = 2.0 * kPi / n;
  s.angle_max = s.angle_min + (n - 1) * s.angle_increment;
  s.range_min = 0.05;
  s.range_max = range_max;
  for (int i = 0; i < n; ++i) {
    const double r = range(s.angle_min + i * s.angle_increment);
    s.ranges.push_back(r > range_max ? kInf : r);
  }
  return s;
}

/// Range of the output beam nearest to a bearing.
double range_at(const dynamic_gap::LaserScan& s, double bearing) {
  const double rel = dynamic_gap::wrap_angle(bearing - s.angle_min);
  const long i = std::lround((rel < 0 ? rel + 2 * kPi : rel) / s.angle_increment) % static_cast<long>(s.ranges.size());
  return s.ranges[static_cast<std::size_t>(i)];
}

}  // namespace

TEST(ScanTransform, PureYawIsExactAndOnlyShiftsTheBearings) {
  const sensor_msgs::LaserScan msg = laser(360, [](double th) { return 1.0 + 0.1 * std::cos(th); });
  const dynamic_gap::LaserScan out = scan_in_base_frame(msg, mounting(0.0, 0.0, kPi / 2));
  ASSERT_EQ(out.ranges.size(), msg.ranges.size());
  for (std::size_t i = 0; i < out.ranges.size(); ++i) EXPECT_EQ(out.ranges[i], static_cast<double>(msg.ranges[i]));
  EXPECT_NEAR(out.angle_min, -kPi / 2, 1e-6);  // -pi + pi/2 (the message holds float32)
  EXPECT_FLOAT_EQ(out.angle_increment, msg.angle_increment);
}

TEST(ScanTransform, OffsetAndRotatedLaserSeesTheBaseFramesWall) {
  // Laser at (0.2, 0.1) in the base, turned +90 degrees. Wall x = 2 in the base frame.
  // In the laser frame p_l = R(-90)(p - (0.2, 0.1)): the wall is the line y_l = -1.8, so the
  // laser reads r(theta) = -1.8 / sin(theta) for sin(theta) < 0, nothing otherwise. The base
  // must see r(phi) = 2 / cos(phi) for cos(phi) > 0.
  const int n = 720;
  const sensor_msgs::LaserScan msg = laser(n, [](double th) { return std::sin(th) < -1e-9 ? -1.8 / std::sin(th) : kInf; });
  const dynamic_gap::LaserScan out = scan_in_base_frame(msg, mounting(0.2, 0.1, kPi / 2));
  ASSERT_EQ(out.ranges.size(), static_cast<std::size_t>(n));
  EXPECT_NEAR(out.angle_min, -kPi, 1e-12);
  EXPECT_NEAR(out.range_max, 10.0 + std::hypot(0.2, 0.1), 1e-12);
  const double inc = 2.0 * kPi / n;
  for (double deg : {0.0, 20.0, -20.0, 40.0, -40.0, 60.0}) {
    const double phi = deg * kPi / 180.0;
    const double expected = 2.0 / std::cos(phi);
    const double bound = 2.0 * std::abs(std::sin(phi)) / std::pow(std::cos(phi), 2) * inc / 2 + 1e-4;
    EXPECT_NEAR(range_at(out, phi), expected, bound) << deg << " deg";
  }
  // Behind the base there is nothing: free (+inf), not an obstacle.
  EXPECT_EQ(range_at(out, kPi), kInf);
  EXPECT_EQ(range_at(out, 0.75 * kPi), kInf);
  // Without the transform the wall would be read 1.8 m away at bearing -90 degrees.
  EXPECT_NEAR(msg.ranges[n / 4], 1.8, 1e-6);
}

TEST(ScanTransform, UpsideDownLaserMirrorsTheBearings) {
  // Rolled by pi at the base origin: the laser's y axis is the base's -y. A wall y = +1 in
  // the base is y_l = -1 for the laser, r = -1 / sin(theta). The base sees r = 1 / sin(phi).
  const int n = 720;
  const sensor_msgs::LaserScan msg = laser(n, [](double th) { return std::sin(th) < -1e-9 ? -1.0 / std::sin(th) : kInf; });
  const dynamic_gap::LaserScan out = scan_in_base_frame(msg, mounting(0.0, 0.0, 0.0, kPi));
  EXPECT_FALSE(dynamic_gap_ros::is_pure_yaw(mounting(0.0, 0.0, 0.0, kPi)));
  EXPECT_NEAR(range_at(out, kPi / 2), 1.0, 1e-4);
  EXPECT_NEAR(range_at(out, kPi / 3), 1.0 / std::sin(kPi / 3), 0.5 / 0.75 * kPi / n + 1e-4);
  EXPECT_EQ(range_at(out, -kPi / 2), kInf);
}

TEST(ScanTransform, ForwardMountedPartialFieldOfViewKeepsItsExtent) {
  // 181 beams over -90..+90 degrees, laser 0.3 m ahead of the base. Wall x = 2 (base):
  // the laser reads 1.7 / cos(theta). From the base, bearing 0 must read 2.0, and
  // atan2(1.7 tan 30, 2) must read the distance to (2, 1.7 tan 30).
  sensor_msgs::LaserScan msg;
  msg.angle_min = -kPi / 2;
  msg.angle_increment = kPi / 180;
  msg.range_min = 0.05;
  msg.range_max = 10.0;
  for (int i = 0; i <= 180; ++i) {
    const double th = msg.angle_min + i * msg.angle_increment;
    msg.ranges.push_back(std::cos(th) > 1e-9 && 1.7 / std::cos(th) <= 10.0 ? 1.7 / std::cos(th) : kInf);
  }
  const dynamic_gap::LaserScan out = scan_in_base_frame(msg, mounting(0.3, 0.0, 0.0));
  ASSERT_EQ(out.ranges.size(), 181u);
  EXPECT_NEAR(out.angle_min, -kPi / 2, 1e-6);  // float32 in the message
  EXPECT_NEAR(range_at(out, 0.0), 2.0, 1e-4);
  const Eigen::Vector2d p(2.0, 1.7 * std::tan(kPi / 6));
  const double phi = std::atan2(p.y(), p.x());
  EXPECT_NEAR(range_at(out, phi), p.norm(), 2.0 * std::sin(phi) / std::pow(std::cos(phi), 2) * kPi / 360 + 1e-4);
}

TEST(ScanTransform, InvalidReadingsStayInvalidAndTooCloseStaysBlocked) {
  sensor_msgs::LaserScan msg = laser(360, [](double) { return 3.0; });
  msg.ranges[10] = std::numeric_limits<float>::quiet_NaN();
  msg.ranges[200] = -std::numeric_limits<float>::infinity();
  const dynamic_gap::LaserScan out = scan_in_base_frame(msg, mounting(0.05, 0.0, 0.0));
  // The NaN beam left its output beam (or a neighbour) without a point: it is NaN, for the
  // core's own invalid-reading rule; the -inf beam stays -inf (obstacle closer than range_min).
  std::size_t nan = 0, too_close = 0;
  for (double r : out.ranges) {
    nan += std::isnan(r);
    too_close += r == -kInf;
  }
  EXPECT_GE(nan, 1u);
  EXPECT_EQ(too_close, 1u);
}

TEST(ScanTransform, MalformedGeometryPassesThroughForTheCoresCheck) {
  sensor_msgs::LaserScan msg = laser(10, [](double) { return 1.0; });
  msg.angle_increment = 0.0;
  const dynamic_gap::LaserScan out = scan_in_base_frame(msg, mounting(0.2, 0.0, 1.0));
  EXPECT_EQ(out.angle_increment, 0.0);
  EXPECT_EQ(out.ranges.size(), 10u);
}
