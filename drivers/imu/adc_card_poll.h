// One poll step of the ADC card on a register transport (Modbus RTU or TCP):
// the ring read of docs/drivers_imu.md (registers 2 .. 2 + 17 K in one
// transaction). The reply reaches the decoder through the transport's
// RecordSink (a DecodingSink); a failed read tells the decoder its stream
// lost contact, so the next scan is flagged stale and none is invented. The
// caller's thread calls it at [imu.device] poll_rate_hz.
#pragma once

#include <array>
#include <cstdint>

#include "drivers/decoder.h"
#include "drivers/imu/adc_card.h"
#include "drivers/imu/adc_config.h"
#include "drivers/transport/register_reader.h"

namespace navd::drv {

inline ReadResult poll_adc_card(RegisterReader& link, const AdcImuConfig& c, Decoder& decoder,
                                std::int64_t now_ns) {
  std::array<std::uint16_t, adc::ring_read_count(adc::kMaxRing)> regs;
  const ReadResult r =
      link.read_input_registers(adc::kNewestRegister, adc::ring_read_count(c.ring_size), regs.data());
  if (r != ReadResult::Ok) decoder.mark_stale(now_ns);
  return r;
}

/// Reads the card's serial number (registers 0-1) once at start so that the
/// decoder can check it against the calibration before the first scan.
inline ReadResult read_adc_serial(RegisterReader& link) {
  std::array<std::uint16_t, 2> regs;
  return link.read_input_registers(adc::kSerialRegister, 2, regs.data());
}

}  // namespace navd::drv
