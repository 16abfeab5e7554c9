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

// Innovations `excess` times too large in variance, as a filter whose S
// grows with both factors sees them, for `n` fixes of one fix class.
void feed(GpsConsistency& c, double excess, bool rtk, int n, std::mt19937& rng) {
  std::chi_squared_distribution<double> chi(3.0);
  for (int i = 0; i < n; ++i) {
    const double x = excess * chi(rng) / (c.variance_scale() * c.noise_scale());
    c.observe(x, 3, kGate, x <= kGate, rtk);
  }
}

// An RTK receiver is not a metre off: over windows of RTK (fixed or float)
// fixes its sigmas take at most sigma_scale_max_rtk, and what the
// innovations show beyond it goes to the IMU's white noise (the motion the
// model misses), up to noise_scale_max. Other fixes take up to sigma_scale_max first.
TEST(GpsConsistency, ExcessBeyondTheReceiversCapGoesToTheImuNoise) {
  std::mt19937 rng(11);
  GpsConsistency rtk(GpsConsistencyConfig{});
  feed(rtk, 25.0, true, 5000, rng);  // 5 times in sigma
  EXPECT_NEAR(std::sqrt(rtk.variance_scale()), 3.0, 1e-12);
  EXPECT_NEAR(std::sqrt(rtk.noise_scale()), 5.0 / 3.0, 0.15);

  GpsConsistency single(GpsConsistencyConfig{});
  feed(single, 25.0, false, 5000, rng);
  EXPECT_NEAR(std::sqrt(single.variance_scale()), 5.0, 0.5);
  EXPECT_EQ(single.noise_scale(), 1.0);
  feed(single, 900.0, false, 5000, rng);  // 30 times: 10 on the receiver, 3 on the IMU
  EXPECT_NEAR(std::sqrt(single.variance_scale()), 10.0, 1e-12);
  EXPECT_NEAR(std::sqrt(single.noise_scale()), 3.0, 0.45);

  GpsConsistencyConfig capped;
  capped.max_noise_scale = 2.0;
  GpsConsistency bounded(capped);
  feed(bounded, 400.0, true, 5000, rng);
  EXPECT_NEAR(std::sqrt(bounded.noise_scale()), 2.0, 1e-12);
  capped.max_noise_scale = 1.0;  // off: the receiver's cap is all there is
  GpsConsistency off(capped);
  feed(off, 400.0, true, 5000, rng);
  EXPECT_EQ(off.noise_scale(), 1.0);
  EXPECT_NEAR(std::sqrt(off.variance_scale()), 3.0, 1e-12);
}

// One fix of another class in a window lifts the RTK cap for that window.
TEST(GpsConsistency, AWindowWithAnyOtherFixTakesTheFullCap) {
  GpsConsistencyConfig cfg;
  cfg.window = 10;
  GpsConsistency c(cfg);
  for (int w = 0; w < 20; ++w)
    for (int i = 0; i < 10; ++i) c.observe(300.0, 3, 0.0, true, i != 0);
  EXPECT_NEAR(std::sqrt(c.variance_scale()), 10.0, 1e-12);
}

// When the motion calms down, both factors come back to 1: the IMU's noise
// first, then the receiver's sigmas.
TEST(GpsConsistency, BothFactorsFollowTheInnovationsDown) {
  std::mt19937 rng(5);
  GpsConsistency c(GpsConsistencyConfig{});
  feed(c, 100.0, true, 5000, rng);
  ASSERT_GT(c.noise_scale(), 4.0);
  feed(c, 4.0, true, 5000, rng);  // 2 in sigma: within the receiver's cap
  EXPECT_EQ(c.noise_scale(), 1.0);
  EXPECT_NEAR(std::sqrt(c.variance_scale()), 2.0, 0.2);
  feed(c, 1.0, true, 10000, rng);
  EXPECT_EQ(c.noise_scale(), 1.0);
  EXPECT_LT(std::sqrt(c.variance_scale()), 1.2);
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
