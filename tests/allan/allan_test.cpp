// navtool allan's analysis: the overlapping Allan deviation of known noise,
// and the recovery of the simulated ARW, VRW and bias instability from a
// 2-hour static recording at 200 Hz (the mems-static scenario) within 10 %.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/units.h"
#include "tools/allan/allan.h"
#include "tools/allan/imu_allan.h"
#include "tools/sim/scenario.h"
#include "tools/sim/simulator.h"

namespace navd::allan {
namespace {

std::vector<double> white(double sigma, std::size_t n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> d(0.0, sigma);
  std::vector<double> y(n);
  for (double& v : y) v = d(g);
  return y;
}

TEST(AllanDeviation, WhiteNoiseFallsWithSlopeMinusHalfAndIsNOverSqrtTau) {
  const double tau0 = 0.01, N = 2e-3;  // unit*sqrt(s)
  const std::vector<double> y = white(N / std::sqrt(tau0), 400000, 7);
  const AllanCurve c = overlapping_adev(y, tau0);
  ASSERT_GE(c.tau_s.size(), 10u);
  EXPECT_DOUBLE_EQ(c.tau_s[0], tau0);
  EXPECT_DOUBLE_EQ(c.tau_s[3], 8 * tau0);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_NEAR(c.adev[i] / (N / std::sqrt(c.tau_s[i])), 1.0, 0.05) << i;
  const NoiseFit f = fit_noise(c);
  EXPECT_NEAR(f.white / N, 1.0, 0.02);
  EXPECT_NEAR(f.slope_short, -0.5, 0.02);
  EXPECT_LT(f.bias_instability, 0.1 * N);
}

TEST(AllanDeviation, RandomWalkRisesWithSlopePlusHalfAndIsKRootTauOverThree) {
  const double tau0 = 0.01, K = 1e-3;  // unit/sqrt(s)
  std::vector<double> y = white(K * std::sqrt(tau0), 400000, 8);
  for (std::size_t k = 1; k < y.size(); ++k) y[k] += y[k - 1];
  const NoiseFit f = fit_noise(overlapping_adev(y, tau0));
  EXPECT_NEAR(f.rate_random_walk / K, 1.0, 0.15);
  EXPECT_NEAR(f.slope_long, 0.5, 0.1);
}

TEST(AllanDeviation, WindowWhiteNoiseIsStdTimesRootTau0) {
  const std::vector<double> y = white(0.5, 6000, 9);
  EXPECT_NEAR(window_white_noise(y.data(), y.size(), 0.01) / (0.5 * 0.1), 1.0, 0.03);
}

TEST(AllanDeviation, RejectsTooFewSamples) {
  EXPECT_THROW(overlapping_adev(std::vector<double>(5, 0.0), 0.01), std::invalid_argument);
  EXPECT_THROW(overlapping_adev(std::vector<double>(50, 0.0), 0.0), std::invalid_argument);
}

// The acceptance test of `navtool allan` (issue 10): ARW, VRW and the bias
// instability of a 2-hour static recording at 200 Hz within 10 % of the
// simulated values, on every axis.
TEST(AllanDeviation, RecoversTheSimulatedNoiseOfTwoHoursStaticWithinTenPercent) {
  const sim::Scenario sc = sim::load_scenario("mems-static");
  ASSERT_EQ(sc.imu.rate_hz, 200.0);
  const sim::Simulation s = sim::simulate(sc, 1);
  ASSERT_NEAR(ns_to_s(s.imu.back().t_ns - s.imu.front().t_ns), 7200.0, 0.01);
  const ImuAllan a = analyse_imu(s.imu);
  EXPECT_NEAR(a.tau0_s, 0.005, 1e-9);
  for (int i = 0; i < 3; ++i) {
    const NoiseFit& g = a.axes[i].fit;
    const NoiseFit& f = a.axes[3 + i].fit;
    EXPECT_NEAR(g.white / sc.imu.gyro_arw_rad_per_sqrts, 1.0, 0.10) << "gyro ARW axis " << i;
    EXPECT_NEAR(f.white / sc.imu.accel_vrw_mps_per_sqrts, 1.0, 0.10) << "VRW axis " << i;
    EXPECT_NEAR(g.bias_instability / sc.imu.gyro_bias_instability_radps, 1.0, 0.10)
        << "gyro bias instability axis " << i;
    EXPECT_NEAR(f.bias_instability / sc.imu.accel_bias_instability_mps2, 1.0, 0.10)
        << "accel bias instability axis " << i;
    EXPECT_NEAR(g.slope_short, -0.5, 0.1) << i;
  }
}

}  // namespace
}  // namespace navd::allan
