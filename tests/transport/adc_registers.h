// The ADC card's Modbus input-register map (docs/streams.md): 0-1 serial
// number (high word first), 2 newest scan counter, then K slots of 17
// registers [counter, ch0 .. ch15] from register 3, slot j holding the scan
// with counter % K == j. Filled here independently of the IMU encoder so the
// transport tests depend only on the documented layout.
#pragma once

#include <cstdint>
#include <vector>

namespace navd::test {

constexpr int kAdcSlots = 7;
constexpr int kAdcRegisters = 3 + 17 * kAdcSlots;  // 122
constexpr int kAdcRingAddress = 2;                 // the driver reads 2 .. 121
constexpr int kAdcRingCount = 1 + 17 * kAdcSlots;  // 120

/// The map after scans first .. newest (newest - first < K), channel i of
/// scan c holding (c * 16 + i) * 37 mod 65536.
inline std::vector<std::uint16_t> adc_register_map(std::uint32_t serial, std::uint16_t newest) {
  std::vector<std::uint16_t> r(kAdcRegisters, 0);
  r[0] = static_cast<std::uint16_t>(serial >> 16);
  r[1] = static_cast<std::uint16_t>(serial);
  r[2] = newest;
  for (int k = 0; k < kAdcSlots; ++k) {
    const auto c = static_cast<std::uint16_t>(newest - k);
    const int base = 3 + 17 * (c % kAdcSlots);
    r[base] = c;
    for (int i = 0; i < 16; ++i) r[base + 1 + i] = static_cast<std::uint16_t>((c * 16 + i) * 37);
  }
  return r;
}

}  // namespace navd::test
