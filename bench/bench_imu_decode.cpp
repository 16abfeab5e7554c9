// ADC IMU decoding throughput: scans decoded per second (items/s), for one
// Modbus ring read per scan and for 6 CAN frames per scan.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "drivers/imu/adc_imu_decoder.h"
#include "drivers/imu/adc_imu_encoder.h"

namespace {

using namespace navd;
using namespace navd::drv;

ImuCalibration calibration() {
  ImuCalibration c;
  c.serial = 1;
  c.has_paper = true;
  for (int i = 0; i < 3; ++i) {
    c.accel[i].c = {0.05, 9.81, 0.01, 0.002, 1e-4, 0.02, 0.001, -0.015, 5e-4, 0.003, -0.002, 0.001};
    c.gyro[i].c = {0.001, 0.35, 1e-4, 1e-5, 0.002, -0.001, 1e-4, -1e-4, 5e-5};
    c.accel[i].covariance = Eigen::MatrixXd::Identity(12, 12);
    c.gyro[i].covariance = Eigen::MatrixXd::Identity(9, 9);
    c.accel_temp[i] = c.gyro_temp[i] = {25.0, 10.0};
    c.accel_thermal.c(i, 0) = 1e-3;
    c.gyro_thermal.c(i, 0) = 1e-5;
  }
  c.has_accel_temp = c.has_gyro_temp = true;
  c.accel_thermal.order = c.gyro_thermal.order = 1;
  for (int ch = 1; ch < adc::kChannels; ++ch) c.kappa[ch] = 0.002;
  return c;
}

struct Stored : RecordSink {
  void record(const RawRecord& r) override {
    bytes.emplace_back(r.data, r.data + r.size);
    heads.push_back(r);
  }
  std::vector<std::vector<std::uint8_t>> bytes;
  std::vector<RawRecord> heads;
};

struct Count : SampleSink {
  void imu(const ImuReading& r) override {
    benchmark::DoNotOptimize(r.payload.f_b_mps2(0));
    ++n;
  }
  std::int64_t n = 0;
};

void decode(benchmark::State& state, AdcEncoderOptions::Transport transport) {
  AdcImuConfig config;
  AdcEncoderOptions o;
  o.transport = transport;
  const ImuCalibration cal = calibration();
  AdcImuEncoder enc(config, cal, o);
  Stored records;
  constexpr int kScans = 2000;
  for (int k = 0; k < kScans; ++k) {
    ImuSample s;
    s.t_ns = s_to_ns(k / config.scan_rate_hz);
    s.w_ib_b_radps << 0.1 * std::sin(0.01 * k), 0.2, -0.3;
    s.f_b_mps2 << 0.5, -0.2, -9.8 + 0.1 * std::cos(0.02 * k);
    s.has_temperature = true;
    s.temp_a_C << 30, 31, 32;
    enc.push(s, records);
  }
  enc.finish(records);
  for (std::size_t i = 0; i < records.heads.size(); ++i) records.heads[i].data = records.bytes[i].data();
  Count out;
  for (auto _ : state) {
    AdcImuDecoder dec(config, cal);  // a fresh counter sequence each pass
    for (const RawRecord& r : records.heads) dec.feed(r, out);
  }
  state.SetItemsProcessed(out.n);  // scans handed on
}

void BM_ImuDecodeModbus(benchmark::State& s) { decode(s, AdcEncoderOptions::Transport::Modbus); }
void BM_ImuDecodeCan(benchmark::State& s) { decode(s, AdcEncoderOptions::Transport::Can); }
BENCHMARK(BM_ImuDecodeModbus);
BENCHMARK(BM_ImuDecodeCan);

}  // namespace
