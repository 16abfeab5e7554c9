// The unit every transport produces and every decoder consumes: what was read
// from one stream, exactly as read, with the monotonic time it was read. The
// navlog stores these records unchanged (docs/navlog.md), so a decoder fed
// from a file sees what it saw live.
//
// Payload layouts (all integers little-endian):
//   SerialBytes      the bytes as read(2) returned them
//   ModbusRegisters  u8 function code (3 holding, 4 input), u8 unit id,
//                    u16 first register address, then u16 register values
//   CanFrame         u32 can_id as in <linux/can.h> (EFF/RTR/ERR flag bits
//                    included), u8 length, u8 flags, then `length` data bytes
//   GpioEdge         u32 line offset, u8 edge (1 rising, 2 falling); the
//                    record time is the kernel's event timestamp
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace navd::drv {

enum class RecordKind : std::uint8_t {
  SerialBytes = 1,
  ModbusRegisters = 2,
  CanFrame = 3,
  GpioEdge = 4,
};

/// A view of one record; the bytes belong to the caller and live only for the
/// duration of the call that receives the record.
struct RawRecord {
  std::uint16_t stream = 0;  // stream id: the device's index in the config
  RecordKind kind = RecordKind::SerialBytes;
  std::int64_t t_ns = 0;  // CLOCK_MONOTONIC when read; edge events: kernel timestamp
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

/// Receives records as transports produce them (decoder, navlog writer, ...).
class RecordSink {
 public:
  virtual ~RecordSink() = default;
  virtual void record(const RawRecord& r) = 0;
};

struct ModbusBlock {
  std::uint8_t function = 4;
  std::uint8_t unit = 1;
  std::uint16_t address = 0;
  const std::uint8_t* registers = nullptr;  // count little-endian u16 values
  std::size_t count = 0;
  std::uint16_t reg(std::size_t i) const {
    return static_cast<std::uint16_t>(registers[2 * i] | (registers[2 * i + 1] << 8));
  }
};

struct CanFrame {
  std::uint32_t can_id = 0;
  std::uint8_t length = 0;
  std::uint8_t flags = 0;
  const std::uint8_t* data = nullptr;
};

struct GpioEdge {
  std::uint32_t line = 0;
  bool rising = true;
};

/// Payload views of a record of the matching kind; nullopt when the kind is
/// another or the payload is too short or inconsistent for its layout.
std::optional<ModbusBlock> as_modbus(const RawRecord& r);
std::optional<CanFrame> as_can(const RawRecord& r);
std::optional<GpioEdge> as_gpio(const RawRecord& r);

/// Payload encoders, appending to `out` (cleared first): what transports and
/// the simulator use to build records.
void encode_modbus(std::uint8_t function, std::uint8_t unit, std::uint16_t address,
                   const std::uint16_t* regs, std::size_t count, std::vector<std::uint8_t>& out);
void encode_can(std::uint32_t can_id, const std::uint8_t* data, std::uint8_t length,
                std::uint8_t flags, std::vector<std::uint8_t>& out);
void encode_gpio(std::uint32_t line, bool rising, std::vector<std::uint8_t>& out);

}  // namespace navd::drv
