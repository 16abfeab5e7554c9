#include "drivers/mag/mag_ascii.h"

#include <array>
#include <cstring>

namespace navd::drv::mag_ascii {
namespace {

constexpr std::array<std::uint16_t, 256> make_crc_table() {
  std::array<std::uint16_t, 256> t{};
  for (unsigned i = 0; i < 256; ++i) {
    unsigned c = i << 8;
    for (int b = 0; b < 8; ++b) c = (c & 0x8000) ? (c << 1) ^ 0x1021 : c << 1;
    t[i] = static_cast<std::uint16_t>(c);
  }
  return t;
}
constexpr std::array<std::uint16_t, 256> kCrcTable = make_crc_table();

bool is_digit(std::uint8_t c) { return c >= '0' && c <= '9'; }

// A decimal field ending at ',' or at `end`: optional sign, 1..max_int integer
// digits, optionally '.' and 1..max_frac fraction digits, as thousandths. `p`
// is left on the terminator.
bool parse_fixed(const std::uint8_t*& p, const std::uint8_t* end, int max_int, int max_frac,
                 std::int64_t& thousandths) {
  bool neg = false;
  if (p < end && (*p == '-' || *p == '+')) neg = *p++ == '-';
  std::int64_t v = 0;
  int n = 0;
  for (; p < end && is_digit(*p); ++p, ++n) v = v * 10 + (*p - '0');
  if (n == 0 || n > max_int) return false;
  int frac = 0;
  if (p < end && *p == '.') {
    for (++p; p < end && is_digit(*p); ++p, ++frac) v = v * 10 + (*p - '0');
    if (frac == 0 || frac > max_frac) return false;
  }
  for (; frac < 3; ++frac) v *= 10;
  thousandths = neg ? -v : v;
  return p == end || *p == ',';
}

bool parse_seq(const std::uint8_t*& p, const std::uint8_t* end, std::uint16_t& seq) {
  std::uint32_t v = 0;
  int n = 0;
  for (; p < end && is_digit(*p); ++p, ++n) v = v * 10 + (*p - '0');
  if (n == 0 || n > 5 || v > 0xFFFF || p == end || *p != ',') return false;
  seq = static_cast<std::uint16_t>(v);
  return true;
}

}  // namespace

std::uint16_t crc16(const std::uint8_t* p, std::size_t n, std::uint16_t crc) {
  for (std::size_t i = 0; i < n; ++i)
    crc = static_cast<std::uint16_t>((crc << 8) ^ kCrcTable[((crc >> 8) ^ p[i]) & 0xFF]);
  return crc;
}

bool parse_body(const std::uint8_t* body, std::size_t n, Fields& f) {
  const std::uint8_t* p = body;
  const std::uint8_t* end = body + n;
  if (n < kTalkerLen || std::memcmp(p, kTalker, kTalkerLen) != 0) return false;
  p += kTalkerLen;
  if (!parse_seq(p, end, f.seq)) return false;
  for (int i = 0; i < 3; ++i) {
    std::int64_t v = 0;
    ++p;  // the ',' before the field
    if (!parse_fixed(p, end, kFieldIntDigits, kFieldFracDigits, v) || p == end) return false;
    f.B_m_nT[i] = static_cast<double>(v) / 1000.0;
  }
  ++p;
  f.has_temperature = p < end;
  if (!f.has_temperature) return true;
  std::int64_t t = 0;
  if (!parse_fixed(p, end, kTempIntDigits, kTempFracDigits, t) || p != end) return false;
  f.temp_C = static_cast<double>(t) / 1000.0;
  return true;
}

}  // namespace navd::drv::mag_ascii
