#include "tools/io/number_format.h"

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

// Writes the non-negative integer q with `decimals` digits after a point.
// The length is known up front, so the digits go straight to their place,
// two at a time by constant divisors (multiplications): no temporary, no
// copy, which is what makes this faster than to_chars.
char* put_scaled(char* out, std::uint64_t q, int decimals) {
  static const char kPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
      "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
      "8081828384858687888990919293949596979899";
  const auto put_pair = [&](char* p, unsigned pair) {
    p[0] = kPairs[2 * pair];
    p[1] = kPairs[2 * pair + 1];
  };
  const int digits = std::max(count_digits(q), decimals + 1);
  char* const end = out + digits + (decimals > 0);
  char* p = end;
  if (decimals > 0) {
    int d = decimals;
    for (; d >= 2; d -= 2, q /= 100) put_pair(p -= 2, static_cast<unsigned>(q % 100));
    if (d == 1) {
      *--p = static_cast<char>('0' + q % 10);
      q /= 10;
    }
    *--p = '.';
  }
  for (; q >= 100; q /= 100) put_pair(p -= 2, static_cast<unsigned>(q % 100));
  if (q >= 10) put_pair(p - 2, static_cast<unsigned>(q));
  else p[-1] = static_cast<char>('0' + q);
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
  const int ae = std::abs(e);
  if (ae < 10) *out++ = '0';
  return std::to_chars(out, out + 4, ae).ptr;
}

}  // namespace navd::io
