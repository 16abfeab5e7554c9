// The one operation a register-mapped device (the ADC card, the fluxgate's
// ADC module) needs from its transport: read a block of registers. The
// libmodbus RTU and TCP transports implement it; tests use in-memory sources.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "drivers/decoder.h"

namespace navd::drv {

enum class ReadResult { Ok, Timeout, Exception, Disconnected };

class RegisterReader {
 public:
  virtual ~RegisterReader() = default;
  /// Reads `count` input registers (function 4) from `address` into `regs`.
  /// On Ok the block has also gone to the transport's RecordSink as a
  /// ModbusRegisters record stamped with the time the reply arrived.
  virtual ReadResult read_input_registers(int address, int count, std::uint16_t* regs) = 0;
  /// Why the last read failed, for logs ("timeout after 0.05 s", "exception 2: illegal address").
  virtual const std::string& last_error() const = 0;
};

/// One poll of a register-mapped device: the block reaches the decoder
/// through the transport's RecordSink (a DecodingSink); a failed read tells
/// the decoder its stream lost contact, so the next sample is flagged stale
/// and none is invented. The caller's thread calls it at the device's poll rate.
inline ReadResult poll_registers(RegisterReader& link, int address, int count, Decoder& decoder,
                                 std::int64_t now_ns) {
  std::array<std::uint16_t, 125> regs;  // Modbus's most per read
  const ReadResult r = link.read_input_registers(address, count, regs.data());
  if (r != ReadResult::Ok) decoder.mark_stale(now_ns);
  return r;
}

}  // namespace navd::drv
