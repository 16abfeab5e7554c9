#include "drivers/mag/mag_modbus.h"

#include <array>
#include <cmath>

namespace navd::drv {
namespace {

constexpr std::uint8_t kInputRegisters = 4;

const MagDecoderConfig& checked(const MagDecoderConfig& c) {
  validate(c);
  if (c.transport != MagTransport::Modbus)
    throw MagConfigError("mag.device.transport", "the Modbus decoder needs transport \"modbus\"");
  return c;
}

}  // namespace

ModbusMagDecoder::ModbusMagDecoder(const MagDecoderConfig& c)
    : stream_(checked(c).stream), layout_(c.modbus), output_(c) {}

double ModbusMagDecoder::volts(std::uint16_t reg) const {
  const int counts = layout_.coding == MagAdcCoding::OffsetBinary ? static_cast<int>(reg) - 32768
                                                                  : static_cast<std::int16_t>(reg);
  return counts * layout_.full_scale_V / 32768.0;
}

Eigen::Vector3d ModbusMagDecoder::field_nT(const std::uint16_t* regs, bool& saturated) const {
  const bool offset = layout_.coding == MagAdcCoding::OffsetBinary;
  // The rails: -32768 / 32767 two's complement, 0 / 65535 offset binary.
  const std::uint16_t lo = offset ? 0x0000 : 0x8000, hi = offset ? 0xFFFF : 0x7FFF;
  Eigen::Vector3d B;
  saturated = false;
  for (int i = 0; i < 3; ++i) {
    B[i] = layout_.scale_nT_per_V[i] * volts(regs[i]) + layout_.offset_nT[i];
    saturated = saturated || regs[i] == lo || regs[i] == hi;
  }
  return B;
}

void ModbusMagDecoder::feed(const RawRecord& r, SampleSink& out) {
  const auto b = r.stream == stream_ ? as_modbus(r) : std::nullopt;
  if (!b) {
    ++ignored_records_;
    return;
  }
  if (b->function != kInputRegisters || b->unit != layout_.unit ||
      b->address != layout_.first_register ||
      b->count != static_cast<std::size_t>(layout_.channels)) {
    ++unexpected_;
    return;
  }
  ++blocks_;
  std::array<std::uint16_t, 3> regs{b->reg(0), b->reg(1), b->reg(2)};
  bool saturated = false;
  const Eigen::Vector3d B = field_nT(regs.data(), saturated);
  const double temp_C = layout_.channels == 4 ? layout_.temperature_C_per_V * volts(b->reg(3)) +
                                                    layout_.temperature_offset_C
                                              : std::nan("");
  output_.emit(out, B, temp_C, r.t_ns, r.t_ns, saturated ? kSaturated : 0u);
}

void ModbusMagDecoder::mark_stale(std::int64_t) { output_.mark_stale(); }

void ModbusMagDecoder::visit_counters(const CounterVisitor& v) const {
  v("blocks", blocks_);
  v("unexpected_blocks", unexpected_);
  v("ignored_records", ignored_records_);
  output_.visit_counters(v);
}

}  // namespace navd::drv
