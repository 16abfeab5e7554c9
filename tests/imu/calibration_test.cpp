#include <gtest/gtest.h>

#include "drivers/imu/calibration.h"
#include "imu_fixtures.h"

namespace navd::drv {
namespace {

// Coefficient j of every axis = j + 1, in the model's term order.
std::array<AxisFit, 3> counting_fits(std::size_t n) {
  std::array<AxisFit, 3> f;
  for (auto& a : f)
    for (std::size_t j = 0; j < n; ++j) a.c.push_back(static_cast<double>(j + 1));
  return f;
}

TEST(TriadPolynomial, Equation2ByHandForXAndY) {
  const TriadPolynomial p(counting_fits(12), kAccelTerms);
  const Eigen::Vector3d y = p(Eigen::Vector3d(0.5, 2.0, -1.0));
  // x: u = 0.5, v = 2, w = -1:
  // 1 + 2u + 3u^2 + 4u^3 + 5u^4 + 6v + 7v^2 + 8w + 9w^2 + 10uv + 11uw + 12vw
  EXPECT_DOUBLE_EQ(y(0), 25.0625);
  // y: own axis first, u = a_y = 2, then v = a_x = 0.5, w = a_z = -1.
  EXPECT_DOUBLE_EQ(y(1), 116.75);
}

TEST(TriadPolynomial, Equation3ByHandForZ) {
  // C0 C1 C2 C3 C5 C7 C9 C10 C11 = 1..9; z: u = r = -1, v = p = 0.5, w = q = 2:
  // 1 + 2u + 3u^2 + 4u^3 + 5v + 6w + 7uv + 8uw + 9vw = 2.
  const TriadPolynomial p(counting_fits(9), kGyroTerms);
  EXPECT_DOUBLE_EQ(p(Eigen::Vector3d(0.5, 2.0, -1.0))(2), 2.0);
}

TEST(TriadPolynomial, WrongCoefficientCountThrows) {
  EXPECT_THROW(TriadPolynomial(counting_fits(9), kAccelTerms), std::invalid_argument);
}

TEST(TriadPolynomial, JacobianMatchesFiniteDifferences) {
  const TriadPolynomial p(test::test_calibration().accel, kAccelTerms);
  const Eigen::Vector3d v(0.3, -0.7, 1.1);
  const Eigen::Matrix3d J = p.jacobian(v);
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d h = 1e-6 * Eigen::Vector3d::Unit(j);
    const Eigen::Vector3d d = (p(v + h) - p(v - h)) / 2e-6;
    EXPECT_LT((J.col(j) - d).norm(), 1e-7) << "column " << j;
  }
}

TEST(TriadPolynomial, NewtonInverseRecoversVolts) {
  const ImuCalibration cal = test::test_calibration();
  for (const auto& [fits, gyro] : {std::pair{cal.accel, false}, std::pair{cal.gyro, true}}) {
    const TriadPolynomial p = gyro ? TriadPolynomial(fits, kGyroTerms)
                                   : TriadPolynomial(fits, kAccelTerms);
    for (const Eigen::Vector3d& v : {Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(-4, 3, 2.5)}) {
      Eigen::Vector3d back;
      ASSERT_TRUE(p.inverse(p(v), back));
      EXPECT_LT((back - v).norm(), 1e-12);
    }
  }
}

TEST(TriadPolynomial, InverseReportsAnUnreachableValue) {
  // y = u^2 has no real inverse below 0.
  std::array<AxisFit, 3> f;
  for (auto& a : f) a.c = {0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  Eigen::Vector3d v;
  EXPECT_FALSE(TriadPolynomial(f, kAccelTerms).inverse(Eigen::Vector3d(-1, -1, -1), v));
}

TEST(ImuCalibrator, ChargeInjectionFromThePreviousChannelInScanOrder) {
  AdcImuConfig config;
  config.scan_order = {3, 0, 1, 2, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  ImuCalibration cal = test::test_calibration();
  cal.kappa.fill(0.0);
  cal.kappa[0] = 0.1;  // converted after channel 3
  const ImuCalibrator c(cal, config);
  std::array<double, adc::kChannels> vm{}, v{}, again{};
  vm[3] = 1.0;
  vm[0] = 2.0;
  vm[1] = 5.0;
  c.remove_charge_injection(vm, v);
  EXPECT_DOUBLE_EQ(v[0], 2.0 - 0.1 * 1.0);
  EXPECT_DOUBLE_EQ(v[1], 5.0);  // kappa 0
  EXPECT_DOUBLE_EQ(v[3], 1.0);  // first in scan order
  c.add_charge_injection(v, again);
  for (int ch = 0; ch < adc::kChannels; ++ch) EXPECT_DOUBLE_EQ(again[ch], vm[ch]);
}

TEST(ImuCalibrator, KappaOnTheFirstScannedChannelIsRefused) {
  ImuCalibration cal = test::test_calibration();
  cal.kappa[0] = 0.01;
  try {
    ImuCalibrator(cal, AdcImuConfig{});
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("first in scan order"), std::string::npos) << e.what();
  }
}

TEST(ImuCalibrator, MissingModelOrTemperatureScalingIsRefused) {
  ImuCalibration cal = test::test_calibration();
  cal.has_manufacturer = false;
  AdcImuConfig config;
  config.model = CalibrationModel::Manufacturer;
  EXPECT_THROW(ImuCalibrator(cal, config), std::invalid_argument);
  cal = test::test_calibration();
  cal.has_gyro_temp = false;
  EXPECT_THROW(ImuCalibrator(cal, AdcImuConfig{}), std::invalid_argument);
  config = AdcImuConfig{};
  config.gyro_temp_channel = {-1, -1, -1};
  EXPECT_NO_THROW(ImuCalibrator(cal, config));
}

TEST(ImuCalibrator, ManufacturerModelIsScaleAndBias) {
  AdcImuConfig config;
  config.model = CalibrationModel::Manufacturer;
  ImuCalibration cal = test::test_calibration();
  cal.accel_thermal.order = cal.gyro_thermal.order = 0;
  std::array<double, adc::kChannels> v{};
  v[config.accel_channel[1]] = 0.5;
  v[config.gyro_channel[2]] = -2.0;
  ImuSample s;
  ImuCalibrator(cal, config).to_physical(v, s);
  EXPECT_DOUBLE_EQ(s.f_b_mps2(1), 0.05 + 9.81 * 0.5);
  EXPECT_DOUBLE_EQ(s.w_ib_b_radps(2), 0.001 - 0.35 * 2.0);
}

// The accelerometer thermal bias is removed here or by the filter, never both:
// with thermal_in_filter the decoded force differs by exactly the filter's
// ThermalModel bias, which the filter's compensate_thermal then removes.
TEST(ImuCalibrator, ThermalBiasInExactlyOnePlace) {
  const ImuCalibration cal = test::test_calibration();
  AdcImuConfig here, filter;
  filter.thermal_in_filter = true;
  std::array<double, adc::kChannels> v{};
  for (int ch = 0; ch < adc::kChannels; ++ch) v[ch] = 0.1 * ch - 0.4;
  ImuSample a, b;
  ImuCalibrator(cal, here).to_physical(v, a);
  ImuCalibrator(cal, filter).to_physical(v, b);
  ASSERT_TRUE(a.has_temperature);
  const Eigen::Vector3d bias = cal.accel_thermal.bias(a.temp_a_C);
  ASSERT_GT(bias.norm(), 1e-3);
  EXPECT_LT((b.f_b_mps2 - a.f_b_mps2 - bias).norm(), 1e-12);
  compensate_thermal(b, cal.accel_thermal, 0.005);
  EXPECT_LT((b.f_b_mps2 - a.f_b_mps2).norm(), 1e-12);
  // Gyros: always here (the filter has no gyro thermal model).
  EXPECT_EQ(a.w_ib_b_radps, b.w_ib_b_radps);
  ImuCalibration no_gyro_thermal = cal;
  no_gyro_thermal.gyro_thermal.order = 0;
  ImuSample c;
  ImuCalibrator(no_gyro_thermal, here).to_physical(v, c);
  Eigen::Vector3d T_g;
  for (int i = 0; i < 3; ++i)
    T_g(i) = cal.gyro_temp[i].offset_C + cal.gyro_temp[i].scale_C_per_V * v[here.gyro_temp_channel[i]];
  EXPECT_LT((c.w_ib_b_radps - a.w_ib_b_radps - cal.gyro_thermal.bias(T_g)).norm(), 1e-15);
}

TEST(ImuCalibrator, TemperatureChannelsAreLinear) {
  const ImuCalibration cal = test::test_calibration();
  AdcImuConfig config;
  std::array<double, adc::kChannels> v{};
  v[config.accel_temp_channel[2]] = 1.5;
  ImuSample s;
  ImuCalibrator(cal, config).to_physical(v, s);
  EXPECT_DOUBLE_EQ(s.temp_a_C(2), 27.0 + 10.0 * 1.5);
}

TEST(AdcImuConfig, ChannelUsedTwiceNamesBoth) {
  AdcImuConfig c;
  c.accel_temp_channel[1] = 4;  // accel y
  try {
    c.validate();
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("accel_temp_channel[y]"), std::string::npos) << m;
    EXPECT_NE(m.find("accel_channel[y]"), std::string::npos) << m;
  }
}

TEST(AdcImuConfig, RejectsBadScanOrderTimingAndRing) {
  AdcImuConfig c;
  c.scan_order[5] = 4;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = AdcImuConfig{};
  c.channel_period_s = 1e-3;  // 16 ms > 5 ms scan period
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = AdcImuConfig{};
  c.ring_size = 8;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = AdcImuConfig{};
  c.gyro_channel[0] = -1;  // gyros are required
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = AdcImuConfig{};
  c.use_data_ready = true;
  c.data_ready_stream = c.card_stream;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(AdcImuConfig, InstantsFollowTheScanOrder) {
  AdcImuConfig c;
  c.scan_order = {15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0};
  c.scan_start_offset_s = 1e-5;
  const auto t = c.channel_instants_s();
  EXPECT_DOUBLE_EQ(t[15], 1e-5);
  EXPECT_DOUBLE_EQ(t[0], 1e-5 + 15 * c.channel_period_s);
}

}  // namespace
}  // namespace navd::drv
