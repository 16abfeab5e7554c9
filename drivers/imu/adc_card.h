// The ADC card's wire layout (docs/drivers_imu.md), shared by the decoder and
// the simulator's encoder so that both read the same map.
//
// 16 channels, 16-bit offset-binary counts: volts = (counts - 32768) * FS / 32768.
// Modbus input registers: 0-1 serial (u32, high word first), 2 newest scan
// counter (u16, wraps), then K slots of 17 registers from register 3, written
// in turn (scan n since power-up in slot n mod K) as [counter, ch0 .. ch15].
// CAN: frame i (id base + i, i = 0..5) = u16 counter LE, channels 3i..3i+2 as
// u16 LE (frame 5: channel 15 and two zero words); id base + 0x10 = u32 serial LE.
#pragma once

#include <cmath>
#include <cstdint>

namespace navd::drv::adc {

constexpr int kChannels = 16;
constexpr int kSerialRegister = 0;
constexpr int kNewestRegister = 2;
constexpr int kRingRegister = 3;
constexpr int kSlotRegisters = 1 + kChannels;
// Modbus allows 125 registers per read: 1 + 17 K <= 125.
constexpr int kMaxRing = 7;
constexpr int kCanDataFrames = 6;
constexpr int kCanChannelsPerFrame = 3;
constexpr std::uint32_t kCanIdFrameOffset = 0x10;
constexpr std::uint16_t kMidScale = 32768;

/// Registers of the one-transaction ring read: 2 .. 2 + 17 K.
constexpr int ring_read_count(int K) { return 1 + kSlotRegisters * K; }

inline double counts_to_volts(std::uint16_t counts, double full_scale_V) {
  return (static_cast<double>(counts) - kMidScale) * full_scale_V / kMidScale;
}

/// Rounds to the nearest count and clips at the rails (0 and 65535).
inline std::uint16_t volts_to_counts(double v, double full_scale_V) {
  const double c = std::round(v * kMidScale / full_scale_V) + kMidScale;
  if (!(c > 0.0)) return 0;  // also NaN: a broken input reads as a rail
  return c >= 65535.0 ? 65535 : static_cast<std::uint16_t>(c);
}

inline bool at_rail(std::uint16_t counts) { return counts == 0 || counts == 65535; }

}  // namespace navd::drv::adc
