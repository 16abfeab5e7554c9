// The serial digital fluxgate's ASCII frame (docs/drivers_mag.md, "Serial
// frame"):
//   $MAGXYZ,<seq>,<x_nT>,<y_nT>,<z_nT>,<temp_C>*<CRC>\r\n
// CRC is CRC-16/CCITT-FALSE of the bytes between '$' and '*', 4 hex digits.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>

namespace navd::drv::mag_ascii {

constexpr char kTalker[] = "MAGXYZ,";  // what follows '$'
constexpr std::size_t kTalkerLen = sizeof(kTalker) - 1;
/// The longest frame, '$' to '\n' inclusive; the longest legal one is 64 bytes.
constexpr std::size_t kMaxFrame = 80;
/// Field limits: nT with up to 6 integer and 3 fraction digits, temperature
/// with up to 3 and 2.
constexpr int kFieldIntDigits = 6, kFieldFracDigits = 3;
constexpr int kTempIntDigits = 3, kTempFracDigits = 2;

/// CRC-16/CCITT-FALSE (polynomial 0x1021, initial value 0xFFFF, not reflected,
/// no final XOR; check value 0x29B1 for "123456789"), continuing from `crc`.
std::uint16_t crc16(const std::uint8_t* p, std::size_t n, std::uint16_t crc = 0xFFFF);

struct Fields {
  std::uint16_t seq = 0;
  Eigen::Vector3d B_m_nT = Eigen::Vector3d::Zero();
  bool has_temperature = false;
  double temp_C = 0.0;
};

/// Parses the frame's body, the n bytes after '$' up to but excluding '*'
/// ("MAGXYZ,...,<temp>"): false when a field is missing, extra, empty (only
/// the temperature may be), too long or not a number.
bool parse_body(const std::uint8_t* body, std::size_t n, Fields& f);

}  // namespace navd::drv::mag_ascii
