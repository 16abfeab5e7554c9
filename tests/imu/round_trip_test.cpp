// Encode then decode: the physical samples come back within the quantisation.
// One count is 10 V / 32768 = 0.305 mV: 3.0e-3 m/s^2 through the 9.81 m/s^2/V
// accelerometers, 1.07e-4 rad/s through the 0.35 rad/s/V gyros, 3.1e-3 degC
// through the 10 degC/V sensors. Bound: 0.6 count (half a count from the
// rounding, the rest from charge injection of the previous rounded channel and
// the interpolation of volts between scans).
#include <gtest/gtest.h>

#include "imu_fixtures.h"

namespace navd::drv {
namespace {

constexpr double kCountV = 10.0 / 32768.0;
constexpr std::int64_t kT0 = 5'000'000'000;

struct Case {
  const char* name;
  bool skew, charge_injection, thermal_in_filter, can, data_ready;
};

class RoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(RoundTrip, RecoversThePhysicalSamples) {
  const Case& p = GetParam();
  AdcImuConfig config;
  config.channel_period_s = p.skew ? 250e-6 : 0.0;  // 16 x 250 us: 4 of the 5 ms
  config.thermal_in_filter = p.thermal_in_filter;
  config.use_data_ready = p.data_ready;
  ImuCalibration cal = test::test_calibration();
  if (!p.charge_injection) cal.kappa.fill(0.0);
  AdcEncoderOptions o;
  o.transport = p.can ? AdcEncoderOptions::Transport::Can : AdcEncoderOptions::Transport::Modbus;
  o.scans_per_read = 2;
  config.read_latency_s = o.read_latency_s;

  const std::vector<ImuSample> truth = test::motion(400, config.scan_rate_hz, kT0);
  AdcImuDecoder dec(config, cal);
  test::ImuList out;
  test::encode_and_decode(config, cal, o, truth, dec, out);
  ASSERT_EQ(out.list.size(), truth.size());

  double err_f = 0, err_w = 0, err_T = 0;
  for (std::size_t k = 1; k < truth.size(); ++k) {  // scan 0 has no predecessor
    ImuSample s = out.list[k].payload;
    ASSERT_EQ(s.t_ns, truth[k].t_ns) << k;
    EXPECT_EQ(out.list[k].meta.flags, p.skew ? std::uint32_t{kInterpolated} : 0u) << k;
    ASSERT_TRUE(s.has_temperature);
    // With the temperature states on, the filter removes the thermal bias.
    if (p.thermal_in_filter) compensate_thermal(s, cal.accel_thermal, 0.005);
    err_f = std::max(err_f, (s.f_b_mps2 - truth[k].f_b_mps2).cwiseAbs().maxCoeff());
    err_w = std::max(err_w, (s.w_ib_b_radps - truth[k].w_ib_b_radps).cwiseAbs().maxCoeff());
    err_T = std::max(err_T, (s.temp_a_C - truth[k].temp_a_C).cwiseAbs().maxCoeff());
  }
  const double count_f = kCountV * 9.81 * 1.05, count_w = kCountV * 0.35, count_T = kCountV * 10;
  EXPECT_LT(err_f, 0.6 * count_f);
  EXPECT_LT(err_w, 0.6 * count_w);
  EXPECT_LT(err_T, 0.6 * count_T);
  RecordProperty("max_error_counts_f", std::to_string(err_f / count_f));
  std::printf("%s: max error %.3f counts (f), %.3f (w), %.3f (T)\n", p.name, err_f / count_f,
              err_w / count_w, err_T / count_T);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RoundTrip,
    ::testing::Values(Case{"plain", false, false, false, false, false},
                      Case{"skew", true, false, false, false, false},
                      Case{"charge_injection", false, true, false, false, false},
                      Case{"all_modbus", true, true, false, false, false},
                      Case{"all_thermal_in_filter", true, true, true, false, false},
                      Case{"all_can_data_ready", true, true, false, true, true}),
    [](const auto& i) { return std::string(i.param.name); });

// Without the interpolation the 4 ms skew costs about 2 counts of gyro rate on
// this motion (0.6 rad/s^2): the decoder's alignment is what keeps the round
// trip within quantisation.
TEST(RoundTrip, UncompensatedSkewWouldExceedTheBound) {
  AdcImuConfig skewed;
  skewed.channel_period_s = 250e-6;
  AdcImuConfig unskewed = skewed;
  unskewed.channel_period_s = 0.0;  // decoder believes there is no skew
  const ImuCalibration cal = test::test_calibration();
  const std::vector<ImuSample> truth = test::motion(200, 200.0, kT0);
  AdcImuEncoder enc(skewed, cal, {});
  test::RecordList records;
  for (const ImuSample& s : truth) enc.push(s, records);
  enc.finish(records);
  unskewed.read_latency_s = AdcEncoderOptions{}.read_latency_s +
                            skewed.scan_duration_s() - unskewed.scan_duration_s();
  AdcImuDecoder dec(unskewed, cal);
  test::ImuList out;
  for (const auto& r : records.list) dec.feed(r.view(), out);
  ASSERT_EQ(out.list.size(), truth.size());
  double err_w = 0;
  for (std::size_t k = 1; k < truth.size(); ++k)
    err_w = std::max(err_w, (out.list[k].payload.w_ib_b_radps - truth[k].w_ib_b_radps)
                                .cwiseAbs().maxCoeff());
  EXPECT_GT(err_w, 1.5 * kCountV * 0.35);
}

}  // namespace
}  // namespace navd::drv
