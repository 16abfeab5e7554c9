// The ADC card's decoder (drivers/imu/adc_imu_decoder.h) on any records:
// Modbus ring reads, CAN frames, data-ready edges, foreign kinds and streams.
// Invariants on every reading: finite rates, specific forces and
// temperatures; the payload's time equal to the meta's; times strictly
// increasing (the filter integrates over them); sequence numbers consecutive
// from 0. Input: u8 options (bit 0 the data-ready line, bit 1 strict device
// id, bit 2 the manufacturer's model, bits 3-5 ring size - 1), then records
// (fuzz_records.h); a record of stream 255 is a loss of contact (mark_stale).
#include <cmath>

#include "drivers/imu/adc_imu_decoder.h"
#include "tests/fuzz/fuzz_records.h"
#include "tests/imu/imu_fixtures.h"

namespace {

struct Check : navd::drv::SampleSink {
  std::uint64_t seq = 0;
  std::int64_t last_t_ns = INT64_MIN;
  void imu(const navd::drv::ImuReading& r) override {
    const navd::ImuSample& s = r.payload;
    FUZZ_CHECK(r.meta.seq == seq++);
    FUZZ_CHECK(s.t_ns == r.meta.t_valid_ns);
    FUZZ_CHECK(s.t_ns > last_t_ns);
    last_t_ns = s.t_ns;
    FUZZ_CHECK(s.w_ib_b_radps.allFinite() && s.f_b_mps2.allFinite());
    FUZZ_CHECK(!s.has_temperature || s.temp_a_C.allFinite());
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const navd::drv::ImuCalibration cal = navd::test::test_calibration();
  navd::fuzz::Input in(data, size);
  const std::uint8_t opt = in.u8();
  navd::drv::AdcImuConfig c;
  c.use_data_ready = opt & 1;
  c.strict_device_id = opt & 2;
  c.model = opt & 4 ? navd::drv::CalibrationModel::Manufacturer : navd::drv::CalibrationModel::Paper;
  c.ring_size = 1 + (opt >> 3) % navd::drv::adc::kMaxRing;
  navd::drv::AdcImuDecoder dec(c, cal);
  Check check;
  for (const navd::fuzz::Record& r : navd::fuzz::read_records(in)) {
    if (r.stream == 255)
      dec.mark_stale(r.t_ns);
    else
      dec.feed(r.view(), check);
  }
  return 0;
}
