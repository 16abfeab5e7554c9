// The GPS consistency rule (filter/gps_consistency.h): receiver sigmas
// scaled by what the innovations show, and the covariance inflated after a
// run of rejections instead of coasting until a reset.
#include "filter/gps_consistency.h"

#include <gtest/gtest.h>

#include <random>

#include "filter/chi_square.h"

namespace navd {
namespace {

constexpr double kGate = 21.1;  // chi-square 3 dof at 0.9999

TEST(GpsConsistency, HonestSigmasAreLeftExactlyAlone) {
  GpsConsistency c(GpsConsistencyConfig{});
  std::mt19937 rng(7);
  std::chi_squared_distribution<double> nis(3.0);
  for (int i = 0; i < 20000; ++i) {
    const double x = nis(rng);
    EXPECT_EQ(c.observe(x, 3, kGate, x <= kGate), 1.0);
  }
  EXPECT_EQ(c.variance_scale(), 1.0);
}

// A receiver reporting 1 cm whose errors are 3 cm: its NIS is 9 times too
// large; the scale follows to 3 in sigma, bounded by sigma_scale_max.
TEST(GpsConsistency, OverconfidentReceiverIsScaledByItsInnovations) {
  for (double max_scale : {10.0, 2.0}) {
    GpsConsistencyConfig cfg;
    cfg.max_scale = max_scale;
    GpsConsistency c(cfg);
    std::mt19937 rng(3);
    std::chi_squared_distribution<double> chi(3.0);
    for (int i = 0; i < 5000; ++i) {
      const double x = 9.0 * chi(rng) / c.variance_scale();
      c.observe(x, 3, kGate, x <= kGate);
    }
    EXPECT_NEAR(std::sqrt(c.variance_scale()), std::min(3.0, max_scale), 0.15 * std::min(3.0, max_scale));
  }
}

TEST(GpsConsistency, RunOfRejectionsInflatesIsolatedOneDoesNot) {
  GpsConsistency c(GpsConsistencyConfig{});
  EXPECT_EQ(c.observe(400.0, 3, kGate, false), 1.0);  // an outlier
  EXPECT_EQ(c.observe(2.0, 3, kGate, true), 1.0);
  EXPECT_EQ(c.observe(400.0, 3, kGate, false), 1.0);
  EXPECT_EQ(c.observe(300.0, 3, kGate, false), 1.0);
  EXPECT_EQ(c.observe(600.0, 3, kGate, false), 200.0);  // third in a row: NIS / dim
  EXPECT_EQ(c.inflations(), 1);
  EXPECT_EQ(c.observe(600.0, 3, kGate, false), 1.0);  // the run starts again
  GpsConsistencyConfig off;
  off.inflate_after = 0;
  GpsConsistency never(off);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(never.observe(600.0, 3, kGate, false), 1.0);
}

TEST(GpsConsistency, FloorByFixClass) {
  GpsConfig g;
  g.min_sigma_m = 0.005;
  g.min_sigma_rtk_float_m = 0.1;
  g.min_sigma_differential_m = 0.5;
  g.min_sigma_single_m = 1.5;
  EXPECT_EQ(gps_sigma_floor_m(g, GpsFix::RtkFixed), 0.005);
  EXPECT_EQ(gps_sigma_floor_m(g, GpsFix::RtkFloat), 0.1);
  EXPECT_EQ(gps_sigma_floor_m(g, GpsFix::Differential), 0.5);
  EXPECT_EQ(gps_sigma_floor_m(g, GpsFix::Single), 1.5);
  EXPECT_EQ(gps_sigma_floor_m(g, GpsFix::DeadReckoning), 1.5);
}

}  // namespace
}  // namespace navd
