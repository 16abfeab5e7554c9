// The one operation a register-mapped device (the ADC card, the fluxgate's
// ADC module) needs from its transport: read a block of registers. The
// libmodbus RTU and TCP transports implement it; tests use in-memory sources.
#pragma once

#include <cstdint>
#include <string>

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

}  // namespace navd::drv
