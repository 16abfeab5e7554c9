#include "io/number_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace navd::io {
namespace {
// Scaled values must stay below 2^53 so that the integer rounding is exact.
constexpr double kMaxScaled = 9.0e15;

struct Pow10 {
  double d[617];  // 10^(k - 308)
  std::uint64_t i[20];
  Pow10() {
    for (int k = 0; k < 617; ++k) d[k] = std::pow(10.0, k - 308);
    i[0] = 1;
    for (int k = 1; k < 20; ++k) i[k] = 10 * i[k - 1];
  }
  double operator()(int e) const { return d[e + 308]; }
};
const Pow10 kPow10;

// Number of decimal digits of q (0 for q = 0): the bit length times log10(2)
// estimates it, one comparison corrects it.
int count_digits(std::uint64_t q) {
  const int bits = 64 - __builtin_clzll(q | 1);
  const int t = (bits * 1233) >> 12;
  return t + 1 - (q < kPow10.i[t]);
}

const char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// One two-byte copy per pair rather than two single-byte ones.
void put_pair(char* p, unsigned pair) { std::memcpy(p, kPairs + 2 * pair, 2); }

// The 8 digits of x < 10^8, zero-padded, most significant pair first: x / 10^6
// in 57-bit fixed point gives the first pair, each further pair comes from
// multiplying the fraction by 100 (no division). The constant is rounded up;
// its error stays below 10^-3 of a unit over the three steps, so every x < 10^8
// is exact (checked exhaustively).
void put_eight(char* p, std::uint32_t x) {
  constexpr std::uint64_t kScale = ((std::uint64_t{1} << 57) + 999999) / 1000000;
  constexpr std::uint64_t kMask = (std::uint64_t{1} << 57) - 1;
  const std::uint64_t y0 = x * kScale;
  const std::uint64_t y1 = (y0 & kMask) * 100;
  const std::uint64_t y2 = (y1 & kMask) * 100;
  const std::uint64_t y3 = (y2 & kMask) * 100;
  put_pair(p, static_cast<unsigned>(y0 >> 57));
  put_pair(p + 2, static_cast<unsigned>(y1 >> 57));
  put_pair(p + 4, static_cast<unsigned>(y2 >> 57));
  put_pair(p + 6, static_cast<unsigned>(y3 >> 57));
}

// Writes the non-negative integer q with `decimals` digits after a point.
// q is written as 8 or 16 zero-padded digits (q < kMaxScaled < 10^16) into
// a scratch buffer, then its integer and fractional digits are copied out in
// fixed 16-byte blocks. The blocks also write up to 16 scratch bytes past the
// end of the text: within the kMaxNumberChars the caller provides.
char* put_scaled(char* out, std::uint64_t q, int decimals) {
  const int digits = std::max(count_digits(q), decimals + 1);
  char* const end = out + digits + (decimals > 0);
  if (decimals >= 16) {  // "0." and the fraction alone: q < 10^16 <= 10^decimals
    out[0] = '0';
    out[1] = '.';
    std::memset(out + 2, '0', static_cast<std::size_t>(decimals - 16));
    put_eight(end - 16, static_cast<std::uint32_t>(q / 100000000));
    put_eight(end - 8, static_cast<std::uint32_t>(q % 100000000));
    return end;
  }
  char scratch[32] = {};
  std::uint64_t low = q;
  if (digits > 8) {  // the high block only when it is copied out
    put_eight(scratch, static_cast<std::uint32_t>(q / 100000000));
    low = q % 100000000;
  }
  put_eight(scratch + 8, static_cast<std::uint32_t>(low));
  const int whole = digits - decimals;
  std::memcpy(out, scratch + 16 - digits, 16);
  if (decimals > 0) {
    out[whole] = '.';
    std::memcpy(out + whole + 1, scratch + 16 - decimals, 16);
  }
  return end;
}

// The text of put_scaled(.., decimals) without its trailing fractional zeros
// (and without the point when nothing is left after it).
char* drop_trailing_zeros(char* end, int decimals) {
  if (decimals == 0) return end;
  while (end[-1] == '0') --end;
  return end[-1] == '.' ? end - 1 : end;
}

// floor(log10(a)) for finite a >= 1e-300 (normal): the binary exponent read
// from the bits (what ilogb returns, without the call) times log10(2), in
// integer arithmetic exact to 2e-6 over the whole range (no binary exponent
// comes that close to a decimal one), then corrected against the powers.
int exponent10(double a) {
  std::uint64_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  const int e2 = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
  int e = (e2 * 1262611) >> 22;
  if (e < -307) e = -307;
  if (a < kPow10(e)) --e;
  else if (e < 308 && a >= kPow10(e + 1)) ++e;
  return e;
}
}  // namespace

char* format_fixed(char* out, double v, int decimals) {
  const double a = std::abs(v);
  const double scaled = a * kPow10(decimals);
  if (!(scaled < kMaxScaled)) {
    return std::to_chars(out, out + kMaxNumberChars, v, std::chars_format::fixed, decimals).ptr;
  }
  const auto q = static_cast<std::uint64_t>(scaled + 0.5);
  if (v < 0.0 && q != 0) *out++ = '-';
  return put_scaled(out, q, decimals);
}

char* format_general(char* out, double v, int digits) {
  const double a = std::abs(v);
  if (a == 0.0) {
    *out = '0';
    return out + 1;
  }
  if (!std::isfinite(a) || a < 1e-300) {
    return std::to_chars(out, out + kMaxNumberChars, v, std::chars_format::general, digits).ptr;
  }
  int e = exponent10(a);
  if (v < 0.0) *out++ = '-';
  if (e > -5 && e < digits) {
    const int decimals = digits - 1 - e;
    const auto q = static_cast<std::uint64_t>(a * kPow10(decimals) + 0.5);
    return drop_trailing_zeros(put_scaled(out, q, decimals), decimals);
  }
  auto q = static_cast<std::uint64_t>(a * kPow10(-e) * kPow10(digits - 1) + 0.5);
  if (q >= kPow10.i[digits]) {  // rounded up to 10.000...
    q /= 10;
    ++e;
  }
  out = drop_trailing_zeros(put_scaled(out, q, digits - 1), digits - 1);
  *out++ = 'e';
  *out++ = e < 0 ? '-' : '+';
  // At least two exponent digits, like printf; |e| <= 308.
  const int ae = std::abs(e);
  if (ae >= 100) {
    *out++ = static_cast<char>('0' + ae / 100);
  }
  *out++ = static_cast<char>('0' + ae / 10 % 10);
  *out++ = static_cast<char>('0' + ae % 10);
  return out;
}

}  // namespace navd::io
