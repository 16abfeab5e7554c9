#include "imu_fixtures.h"

#include <cmath>

namespace navd::test {

drv::ImuCalibration test_calibration() {
  drv::ImuCalibration c;
  c.serial = 0x12345678u;
  c.device_model = "test card";
  c.date = "2026-01-15";
  c.has_paper = c.has_manufacturer = true;
  for (int i = 0; i < 3; ++i) {
    const double d = 0.1 * i;  // axes differ a little
    c.accel[i].c = {0.05 - d * 0.1, 9.81 + d, 0.01, 0.002, 1e-4, 0.02, 0.001, -0.015, 5e-4,
                    0.003, -0.002, 0.001};
    c.gyro[i].c = {0.001, 0.35 - 0.01 * i, 1e-4, 1e-5, 0.002, -0.001, 1e-4, -1e-4, 5e-5};
    c.accel_mfr[i].c = {0.05, 9.81};
    c.gyro_mfr[i].c = {0.001, 0.35};
    for (auto* f : {&c.accel[i], &c.gyro[i], &c.accel_mfr[i], &c.gyro_mfr[i]}) {
      const int n = static_cast<int>(f->c.size());
      f->covariance = Eigen::MatrixXd::Identity(n, n) * 1e-8;
      f->covariance(0, 1) = f->covariance(1, 0) = 2e-9;
    }
    c.accel_temp[i] = {25.0 + i, 10.0};
    c.gyro_temp[i] = {24.0, 10.5};
    c.accel_thermal.c.row(i) << 1e-3 * (1 + i), 1e-5, 1e-7;
    c.gyro_thermal.c(i, 0) = 2e-5;
  }
  c.has_accel_temp = c.has_gyro_temp = true;
  c.accel_thermal.order = 3;
  c.gyro_thermal.order = 1;
  c.accel_thermal.T_ref_C = c.gyro_thermal.T_ref_C = 20.0;
  for (int ch = 1; ch < drv::adc::kChannels; ++ch) c.kappa[ch] = 0.002 + 1e-4 * ch;
  return c;
}

std::map<std::string, std::uint64_t> counters(const drv::Decoder& d) {
  std::map<std::string, std::uint64_t> m;
  d.visit_counters([&](const char* k, std::uint64_t v) { m[k] = v; });
  return m;
}

std::vector<ImuSample> motion(int n, double rate_hz, std::int64_t t0_ns) {
  std::vector<ImuSample> v(n);
  for (int k = 0; k < n; ++k) {
    const double t = k / rate_hz;
    ImuSample& s = v[k];
    s.t_ns = t0_ns + s_to_ns(t);
    s.w_ib_b_radps << 0.3 * std::sin(2.0 * t), -0.2 * std::cos(1.3 * t), 0.5 * std::sin(0.7 * t);
    s.f_b_mps2 << 1.5 * std::sin(1.1 * t), 0.8 * std::cos(0.9 * t), -9.8 + 0.5 * std::sin(1.7 * t);
    s.has_temperature = true;
    s.temp_a_C << 30.0 + 2.0 * t, 28.0 + t, 35.0 - t;
  }
  return v;
}

void encode_and_decode(const drv::AdcImuConfig& config, const drv::ImuCalibration& cal,
                       const drv::AdcEncoderOptions& options, const std::vector<ImuSample>& truth,
                       drv::AdcImuDecoder& dec, ImuList& out) {
  drv::AdcImuEncoder enc(config, cal, options);
  RecordList records;
  for (const ImuSample& s : truth) enc.push(s, records);
  enc.finish(records);
  for (const Record& r : records.list) dec.feed(r.view(), out);
}

}  // namespace navd::test
