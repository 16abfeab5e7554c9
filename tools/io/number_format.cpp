#include "tools/io/number_format.h"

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
  std::uint64_t i[19];
  Pow10() {
    for (int k = 0; k < 617; ++k) d[k] = std::pow(10.0, k - 308);
    i[0] = 1;
    for (int k = 1; k < 19; ++k) i[k] = 10 * i[k - 1];
  }
  double operator()(int e) const { return d[e + 308]; }
};
const Pow10 kPow10;

// Writes the non-negative integer q with `decimals` digits after a point.
// Digits come out two at a time by constant divisors (multiplications), which
// is what makes this faster than to_chars.
char* put_scaled(char* out, std::uint64_t q, int decimals) {
  static const char kPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
      "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
      "8081828384858687888990919293949596979899";
  char tmp[24];
  char* const end = tmp + sizeof tmp;
  char* p = end;
  while (q >= 100) {
    const unsigned pair = static_cast<unsigned>(q % 100) * 2;
    q /= 100;
    *--p = kPairs[pair + 1];
    *--p = kPairs[pair];
  }
  if (q >= 10) {
    *--p = kPairs[q * 2 + 1];
    *--p = kPairs[q * 2];
  } else {
    *--p = static_cast<char>('0' + q);
  }
  while (end - p < decimals + 1) *--p = '0';
  const auto int_digits = static_cast<std::size_t>(end - p - decimals);
  std::memcpy(out, p, int_digits);
  out += int_digits;
  if (decimals == 0) return out;
  *out++ = '.';
  std::memcpy(out, p + int_digits, static_cast<std::size_t>(decimals));
  return out + decimals;
}

char* drop_trailing_zeros(char* begin, char* end) {
  char* dot = begin;
  while (dot < end && *dot != '.') ++dot;
  if (dot == end) return end;
  while (end[-1] == '0') --end;
  return end[-1] == '.' ? end - 1 : end;
}

// floor(log10(a)) for finite a > 0.
int exponent10(double a) {
  int e = static_cast<int>(std::floor(std::ilogb(a) * 0.30102999566398120));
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
  char* begin = out;
  if (v < 0.0) *out++ = '-';
  if (e > -5 && e < digits) {
    const int decimals = digits - 1 - e;
    const auto q = static_cast<std::uint64_t>(a * kPow10(decimals) + 0.5);
    return drop_trailing_zeros(begin, put_scaled(out, q, decimals));
  }
  auto q = static_cast<std::uint64_t>(a * kPow10(-e) * kPow10(digits - 1) + 0.5);
  if (q >= kPow10.i[digits]) {  // rounded up to 10.000...
    q /= 10;
    ++e;
  }
  out = drop_trailing_zeros(out, put_scaled(out, q, digits - 1));
  *out++ = 'e';
  *out++ = e < 0 ? '-' : '+';
  const int ae = std::abs(e);
  if (ae < 10) *out++ = '0';
  return std::to_chars(out, out + 4, ae).ptr;
}

}  // namespace navd::io
