// One poll step of the ADC card on a register transport (Modbus RTU or TCP):
// the ring read of docs/drivers_imu.md (registers 2 .. 2 + 17 K in one
// transaction), through poll_registers (register_reader.h). The caller's
// thread calls it at [imu.device] poll_rate_hz.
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
  return poll_registers(link, adc::kNewestRegister, adc::ring_read_count(c.ring_size), decoder,
                        now_ns);
}

/// Reads the card's serial number (registers 0-1) once at start so that the
/// decoder can check it against the calibration before the first scan.
inline ReadResult read_adc_serial(RegisterReader& link) {
  std::array<std::uint16_t, 2> regs;
  return link.read_input_registers(adc::kSerialRegister, 2, regs.data());
}

}  // namespace navd::drv
