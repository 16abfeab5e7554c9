#include "drivers/raw_record.h"

namespace navd::drv {
namespace {

std::uint16_t u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}
void put16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}
void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  put16(out, static_cast<std::uint16_t>(v));
  put16(out, static_cast<std::uint16_t>(v >> 16));
}

constexpr std::size_t kModbusHeader = 4, kCanHeader = 6, kGpioSize = 5;
// CAN FD carries up to 64 data bytes; classic CAN 8.
constexpr std::size_t kCanMaxData = 64;

}  // namespace

std::optional<ModbusBlock> as_modbus(const RawRecord& r) {
  if (r.kind != RecordKind::ModbusRegisters || r.size < kModbusHeader ||
      (r.size - kModbusHeader) % 2 != 0)
    return std::nullopt;
  ModbusBlock b;
  b.function = r.data[0];
  b.unit = r.data[1];
  b.address = u16(r.data + 2);
  b.registers = r.data + kModbusHeader;
  b.count = (r.size - kModbusHeader) / 2;
  return b;
}

std::optional<CanFrame> as_can(const RawRecord& r) {
  if (r.kind != RecordKind::CanFrame || r.size < kCanHeader) return std::nullopt;
  CanFrame f;
  f.can_id = u32(r.data);
  f.length = r.data[4];
  f.flags = r.data[5];
  if (f.length > kCanMaxData || r.size != kCanHeader + f.length) return std::nullopt;
  f.data = r.data + kCanHeader;
  return f;
}

std::optional<GpioEdge> as_gpio(const RawRecord& r) {
  if (r.kind != RecordKind::GpioEdge || r.size != kGpioSize) return std::nullopt;
  if (r.data[4] != 1 && r.data[4] != 2) return std::nullopt;
  return GpioEdge{u32(r.data), r.data[4] == 1};
}

void encode_modbus(std::uint8_t function, std::uint8_t unit, std::uint16_t address,
                   const std::uint16_t* regs, std::size_t count, std::vector<std::uint8_t>& out) {
  out.clear();
  out.push_back(function);
  out.push_back(unit);
  put16(out, address);
  for (std::size_t i = 0; i < count; ++i) put16(out, regs[i]);
}

void encode_can(std::uint32_t can_id, const std::uint8_t* data, std::uint8_t length,
                std::uint8_t flags, std::vector<std::uint8_t>& out) {
  out.clear();
  put32(out, can_id);
  out.push_back(length);
  out.push_back(flags);
  out.insert(out.end(), data, data + length);
}

void encode_gpio(std::uint32_t line, bool rising, std::vector<std::uint8_t>& out) {
  out.clear();
  put32(out, line);
  out.push_back(rising ? 1 : 2);
}

}  // namespace navd::drv
