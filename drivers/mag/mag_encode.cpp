#include "drivers/mag/mag_encode.h"

#include <algorithm>

#include "drivers/byte_order.h"
#include "drivers/mag/mag_ascii.h"
#include "drivers/mag/mag_can.h"
#include "drivers/raw_record.h"

namespace navd::drv {
namespace {

std::int64_t round_clip(double v, std::int64_t lo, std::int64_t hi) {
  return std::clamp<std::int64_t>(std::llround(std::clamp(v, double(lo), double(hi))), lo, hi);
}

// A value in hundredths as [-]I.FF.
void put_hundredths(std::int64_t v, std::vector<std::uint8_t>& out) {
  if (v < 0) out.push_back('-');
  const std::uint64_t a = static_cast<std::uint64_t>(v < 0 ? -v : v);
  char digits[24];
  int n = 0;
  for (std::uint64_t i = a / 100; n == 0 || i > 0; i /= 10)
    digits[n++] = static_cast<char>('0' + i % 10);
  while (n > 0) out.push_back(static_cast<std::uint8_t>(digits[--n]));
  out.push_back('.');
  out.push_back(static_cast<std::uint8_t>('0' + a / 10 % 10));
  out.push_back(static_cast<std::uint8_t>('0' + a % 10));
}

void put_hex4(unsigned v, std::vector<std::uint8_t>& out) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  for (int s = 12; s >= 0; s -= 4) out.push_back(static_cast<std::uint8_t>(kHex[(v >> s) & 0xF]));
}

void put_i24(std::uint8_t* p, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  p[0] = static_cast<std::uint8_t>(u);
  p[1] = static_cast<std::uint8_t>(u >> 8);
  p[2] = static_cast<std::uint8_t>(u >> 16);
}

}  // namespace

void encode_mag_ascii(const Eigen::Vector3d& B_m_nT, std::uint16_t seq, double temp_C,
                      std::vector<std::uint8_t>& out) {
  constexpr std::int64_t kFieldMax = 99999999, kTempMax = 99999;  // in hundredths
  out.clear();
  out.push_back('$');
  out.insert(out.end(), mag_ascii::kTalker, mag_ascii::kTalker + mag_ascii::kTalkerLen);
  const std::string s = std::to_string(seq);
  out.insert(out.end(), s.begin(), s.end());
  for (int i = 0; i < 3; ++i) {
    out.push_back(',');
    put_hundredths(round_clip(B_m_nT[i] * 100.0, -kFieldMax, kFieldMax), out);
  }
  out.push_back(',');
  if (!std::isnan(temp_C)) put_hundredths(round_clip(temp_C * 100.0, -kTempMax, kTempMax), out);
  const std::uint16_t crc = mag_ascii::crc16(out.data() + 1, out.size() - 1);
  out.push_back('*');
  put_hex4(crc, out);
  out.push_back('\r');
  out.push_back('\n');
}

std::array<std::uint16_t, 4> mag_registers(const MagModbusLayout& l, const Eigen::Vector3d& B_m_nT,
                                           double temp_V) {
  const auto code = [&](double volts) {
    const auto counts = round_clip(volts / l.full_scale_V * 32768.0, -32768, 32767);
    return static_cast<std::uint16_t>(l.coding == MagAdcCoding::OffsetBinary ? counts + 32768
                                                                             : counts & 0xFFFF);
  };
  std::array<std::uint16_t, 4> regs{};
  for (int i = 0; i < 3; ++i) regs[i] = code((B_m_nT[i] - l.offset_nT[i]) / l.scale_nT_per_V[i]);
  regs[3] = code(temp_V);
  return regs;
}

void encode_mag_modbus(const MagModbusLayout& l, const Eigen::Vector3d& B_m_nT,
                       std::vector<std::uint8_t>& out, double temp_V) {
  const auto regs = mag_registers(l, B_m_nT, temp_V);
  encode_modbus(4, static_cast<std::uint8_t>(l.unit), static_cast<std::uint16_t>(l.first_register),
                regs.data(), static_cast<std::size_t>(l.channels), out);
}

void encode_mag_can(const MagCanLayout& l, const Eigen::Vector3d& B_m_nT, std::uint16_t seq,
                    double temp_C, double range_nT, std::array<std::vector<std::uint8_t>, 2>& out) {
  std::int32_t raw[3];
  for (int i = 0; i < 3; ++i)
    raw[i] = static_cast<std::int32_t>(
        round_clip(B_m_nT[i] / mag_can::kLsb_nT, mag_can::kMinRaw, mag_can::kMaxRaw));
  const std::int16_t temp =
      std::isnan(temp_C)
          ? mag_can::kNoTemperature
          : static_cast<std::int16_t>(round_clip(temp_C / mag_can::kTempLsb_C, -32767, 32767));
  std::uint8_t f0[mag_can::kFrameLength], f1[mag_can::kFrameLength];
  store_le<std::uint16_t>(seq, f0);
  put_i24(f0 + 2, raw[0]);
  put_i24(f0 + 5, raw[1]);
  store_le<std::uint16_t>(seq, f1);
  put_i24(f1 + 2, raw[2]);
  store_le(static_cast<std::uint16_t>(temp), f1 + 5);
  f1[7] = B_m_nT.cwiseAbs().maxCoeff() >= range_nT ? mag_can::kStatusOverRange : 0;
  encode_can(mag_can::can_id(l, 0), f0, mag_can::kFrameLength, 0, out[0]);
  encode_can(mag_can::can_id(l, 1), f1, mag_can::kFrameLength, 0, out[1]);
}

}  // namespace navd::drv
