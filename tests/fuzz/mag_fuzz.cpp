// The fluxgate decoders (drivers/mag/: the serial $MAGXYZ frames, the Modbus
// ADC module's blocks, the CAN frame pairs) on any records. Invariants on
// every reading: a finite field within the transport's range (serial: 6
// integer digits; CAN: the i24 range at 0.02 nT; Modbus: full scale times
// the scale plus the offset), a finite temperature when there is one, the
// payload's time equal to the meta's and not after the arrival, sequence
// numbers consecutive from 0. Input: u8 transport (% 3: serial, Modbus,
// CAN; bit 2 extended CAN ids, bit 3 offset-binary Modbus, bit 4 a
// temperature channel), then records (fuzz_records.h); a record of stream
// 255 is a loss of contact (mark_stale).
#include <cmath>

#include "drivers/mag/mag_can.h"
#include "drivers/mag/mag_decoder.h"
#include "tests/fuzz/fuzz_records.h"

namespace {

using navd::drv::MagDecoderConfig;
using navd::drv::MagTransport;

double range_nT(const MagDecoderConfig& c) {
  switch (c.transport) {
    case MagTransport::Serial: return 1e6;
    case MagTransport::Can: return -navd::drv::mag_can::kMinRaw * navd::drv::mag_can::kLsb_nT;
    case MagTransport::Modbus: break;
  }
  return c.modbus.full_scale_V * c.modbus.scale_nT_per_V.maxCoeff() + c.modbus.offset_nT.cwiseAbs().maxCoeff();
}

struct Check : navd::drv::SampleSink {
  double range = 0.0;
  std::uint64_t seq = 0;
  void mag(const navd::drv::MagReading& r) override {
    const navd::MagSample& s = r.payload;
    FUZZ_CHECK(r.meta.seq == seq++);
    FUZZ_CHECK(s.t_ns == r.meta.t_valid_ns && s.t_ns <= r.meta.t_arrival_ns);
    FUZZ_CHECK(s.B_m_nT.allFinite() && s.B_m_nT.cwiseAbs().maxCoeff() <= range);
    FUZZ_CHECK(!s.has_temperature || std::isfinite(s.temp_C));
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  navd::fuzz::Input in(data, size);
  const std::uint8_t opt = in.u8();
  MagDecoderConfig c;
  c.transport = static_cast<MagTransport>(opt % 3);
  c.can.extended = opt & 4;
  if (opt & 8) c.modbus.coding = navd::drv::MagAdcCoding::OffsetBinary;
  if (opt & 16) c.modbus.channels = 4;
  const auto dec = navd::drv::make_mag_decoder(c);
  Check check;
  check.range = range_nT(c);
  for (const navd::fuzz::Record& r : navd::fuzz::read_records(in)) {
    if (r.stream == 255)
      dec->mark_stale(r.t_ns);
    else
      dec->feed(r.view(), check);
  }
  return 0;
}
