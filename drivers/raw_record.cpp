#include "drivers/raw_record.h"

#include <algorithm>

#include "drivers/byte_order.h"

namespace navd::drv {
namespace {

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
  b.address = get_le<std::uint16_t>(r.data + 2);
  b.registers = r.data + kModbusHeader;
  b.count = (r.size - kModbusHeader) / 2;
  return b;
}

std::optional<CanFrame> as_can(const RawRecord& r) {
  if (r.kind != RecordKind::CanFrame || r.size < kCanHeader) return std::nullopt;
  CanFrame f;
  f.can_id = get_le<std::uint32_t>(r.data);
  f.length = r.data[4];
  f.flags = r.data[5];
  if (f.length > kCanMaxData || r.size != kCanHeader + f.length) return std::nullopt;
  f.data = r.data + kCanHeader;
  return f;
}

std::optional<GpioEdge> as_gpio(const RawRecord& r) {
  if (r.kind != RecordKind::GpioEdge || r.size != kGpioSize) return std::nullopt;
  if (r.data[4] != 1 && r.data[4] != 2) return std::nullopt;
  return GpioEdge{get_le<std::uint32_t>(r.data), r.data[4] == 1};
}

void encode_modbus(std::uint8_t function, std::uint8_t unit, std::uint16_t address,
                   const std::uint16_t* regs, std::size_t count, std::vector<std::uint8_t>& out) {
  out.resize(kModbusHeader + 2 * count);
  out[0] = function;
  out[1] = unit;
  store_le(address, out.data() + 2);
  for (std::size_t i = 0; i < count; ++i) store_le(regs[i], out.data() + kModbusHeader + 2 * i);
}

void encode_can(std::uint32_t can_id, const std::uint8_t* data, std::uint8_t length,
                std::uint8_t flags, std::vector<std::uint8_t>& out) {
  out.resize(kCanHeader + length);
  store_le(can_id, out.data());
  out[4] = length;
  out[5] = flags;
  std::copy(data, data + length, out.begin() + kCanHeader);
}

void encode_gpio(std::uint32_t line, bool rising, std::vector<std::uint8_t>& out) {
  out.resize(kGpioSize);
  store_le(line, out.data());
  out[4] = rising ? 1 : 2;
}

}  // namespace navd::drv
