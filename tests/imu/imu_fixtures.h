// A plausible ADC IMU calibration and card for the tests, and sinks that keep
// what they receive.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "drivers/imu/adc_imu_decoder.h"
#include "drivers/imu/adc_imu_encoder.h"

namespace navd::test {

/// Coefficients of a card with 1 V per g accelerometers and 0.35 rad/s per V
/// gyros, mild non-linearity and cross-coupling, charge injection, linear
/// temperature sensors and thermal biases.
drv::ImuCalibration test_calibration();

struct Record {
  drv::RawRecord view() const { return {stream, kind, t_ns, bytes.data(), bytes.size()}; }
  std::uint16_t stream;
  drv::RecordKind kind;
  std::int64_t t_ns;
  std::vector<std::uint8_t> bytes;
};

struct RecordList : drv::RecordSink {
  void record(const drv::RawRecord& r) override {
    list.push_back({r.stream, r.kind, r.t_ns, {r.data, r.data + r.size}});
  }
  std::vector<Record> list;
};

struct ImuList : drv::SampleSink {
  void imu(const drv::ImuReading& r) override { list.push_back(r); }
  std::vector<drv::ImuReading> list;
};

std::map<std::string, std::uint64_t> counters(const drv::Decoder& d);

/// A smooth motion with temperatures, as ImuSamples at `rate_hz` from t0_ns.
std::vector<ImuSample> motion(int n, double rate_hz, std::int64_t t0_ns);

/// Encodes `truth` and feeds every record to `dec`.
void encode_and_decode(const drv::AdcImuConfig& config, const drv::ImuCalibration& cal,
                       const drv::AdcEncoderOptions& options, const std::vector<ImuSample>& truth,
                       drv::AdcImuDecoder& dec, ImuList& out);

}  // namespace navd::test
