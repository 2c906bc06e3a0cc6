// RangeNoiseEstimate: a sensor's range noise measured from its scans' roughness.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dynamic_gap/range_noise.hpp"
#include "dynamic_gap/scan.hpp"

using namespace dynamic_gap;

namespace {

/// A full 512-beam scan of a round room of radius `radius` centred on the sensor (every range
/// the same: no geometry in the second differences) with Gaussian noise of `sigma`.
LaserScan round_room(double radius, double sigma, std::mt19937& rng) {
  LaserScan s;
  s.angle_min = -kPi;
  s.angle_increment = 2.0 * kPi / 512.0;
  s.range_min = 0.05;
  s.range_max = 8.0;
  std::normal_distribution<double> gauss(0.0, sigma);
  s.ranges.assign(512, radius);
  for (double& r : s.ranges) r += gauss(rng);
  return s;
}

double estimate(const std::vector<LaserScan>& scans, const ScanConfig& config = {}) {
  RangeNoiseEstimate e;
  for (const LaserScan& ls : scans) {
    const PolarScan scan(ls, config);
    const std::vector<long> surface_of(scan.size(), 0);  // one surface
    e.include(e.scan_variance(scan, surface_of, 0.3));
  }
  return e.std();
}

}  // namespace

TEST(RangeNoise, MeasuresTheNoiseOfARoundRoom) {
  // sigma = 1.4826 median|d| / sqrt(6) is unbiased for Gaussian noise; 20 scans of ~510
  // triples each leave a sampling error of a few percent.
  for (const double sigma : {0.01, 0.03, 0.05, 0.1}) {
    std::mt19937 rng(7);
    std::vector<LaserScan> scans;
    for (int k = 0; k < 20; ++k) scans.push_back(round_room(3.0, sigma, rng));
    EXPECT_NEAR(estimate(scans), sigma, 0.06 * sigma) << "sigma " << sigma;
  }
}

TEST(RangeNoise, MeasuresTheSensorNotTheSmoothedScan) {
  // Smoothing averages the returns of a surface (scan.smoothing_beams), so their second
  // differences say a fraction of the noise; the returns it leaves as measured (a surface's
  // edges, the gap points) still have all of it, and so do the filters' measurements.
  for (const int beams : {1, 2}) {
    std::mt19937 rng(7);
    std::vector<LaserScan> scans;
    for (int k = 0; k < 20; ++k) scans.push_back(round_room(3.0, 0.05, rng));
    ScanConfig smoothing;
    smoothing.smoothing_beams = beams;
    EXPECT_NEAR(estimate(scans, smoothing), 0.05, 0.003) << "smoothing_beams " << beams;
  }
}

TEST(RangeNoise, OutliersAndMissingReturnsBarelyMoveIt) {
  // 5 % of the beams spurious (anywhere in range), 5 % without a return: the median ignores
  // the triples they spoil. Measured against the same scans without them.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<LaserScan> clean, spoiled;
  for (int k = 0; k < 20; ++k) {
    clean.push_back(round_room(3.0, 0.05, rng));
    LaserScan s = clean.back();
    for (double& r : s.ranges) {
      const double u = uniform(rng);
      if (u < 0.05) r = 0.1 + 7.0 * uniform(rng);
      else if (u < 0.10) r = std::numeric_limits<double>::infinity();
    }
    spoiled.push_back(s);
  }
  EXPECT_NEAR(estimate(spoiled), estimate(clean), 0.1 * 0.05);
}

TEST(RangeNoise, ReturnsOutsideSurfacesAndTooFewTriplesAreNotMeasured) {
  std::mt19937 rng(3);
  const PolarScan scan(round_room(3.0, 0.05, rng));
  RangeNoiseEstimate e;
  std::vector<long> surface_of(scan.size(), -1);
  EXPECT_TRUE(std::isnan(e.scan_variance(scan, surface_of, 0.3))) << "no surface";
  for (std::size_t b = 0; b < RangeNoiseEstimate::kMinimumSamples + 1; ++b) surface_of[b] = 0;
  EXPECT_TRUE(std::isnan(e.scan_variance(scan, surface_of, 0.3))) << "29 triples";
  surface_of[RangeNoiseEstimate::kMinimumSamples + 1] = 0;
  EXPECT_FALSE(std::isnan(e.scan_variance(scan, surface_of, 0.3))) << "30 triples";
  EXPECT_EQ(e.std(), 0.0) << "nothing included yet";
  e.include(RangeNoiseEstimate::kNone);
  EXPECT_EQ(e.std(), 0.0);
  e.include(0.04 * 0.04);
  EXPECT_DOUBLE_EQ(e.std(), 0.04) << "the first scan is the estimate";
  e.include(0.09 * 0.09);
  EXPECT_DOUBLE_EQ(e.std(), std::sqrt(0.8 * 0.04 * 0.04 + 0.2 * 0.09 * 0.09)) << "then the variance's average";
  e.reset();
  EXPECT_EQ(e.std(), 0.0);
}
