// The fast number formatting of the CSV writer against printf.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "io/number_format.h"

namespace navd::io {
namespace {

std::string fixed(double v, int d) {
  char buf[kMaxNumberChars];
  return std::string(buf, format_fixed(buf, v, d));
}

std::string general(double v, int d) {
  char buf[kMaxNumberChars];
  return std::string(buf, format_general(buf, v, d));
}

double parse(const std::string& s) {
  double v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

TEST(NumberFormat, FixedMatchesPrintfAwayFromTies) {
  EXPECT_EQ(fixed(45.123456789, 9), "45.123456789");
  EXPECT_EQ(fixed(-0.5, 3), "-0.500");
  EXPECT_EQ(fixed(3.0, 0), "3");
  EXPECT_EQ(fixed(0.0, 2), "0.00");
  EXPECT_EQ(fixed(-1e-9, 5), "0.00000");
  EXPECT_EQ(fixed(1e20, 2), "100000000000000000000.00");  // beyond the fast range
}

TEST(NumberFormat, FixedIsWithinHalfAUnitOfTheLastDigit) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> ex(-6, 9), dec(0, 12);
  for (int i = 0; i < 20000; ++i) {
    const double v = mant(rng) * std::pow(10.0, ex(rng));
    const int d = dec(rng);
    const double back = parse(fixed(v, d));
    EXPECT_LE(std::abs(back - v), 0.5 * std::pow(10.0, -d) * (1 + 1e-9) + 4e-16 * std::abs(v))
        << v << " " << d << " " << fixed(v, d);
  }
}

TEST(NumberFormat, GeneralHasTheRequestedSignificantDigits) {
  EXPECT_EQ(general(0.0, 12), "0");
  EXPECT_EQ(general(1.5, 12), "1.5");
  EXPECT_EQ(general(-1.234567890123e-5, 12), "-1.23456789012e-05");
  EXPECT_EQ(general(3.1e-11, 12), "3.1e-11");
  EXPECT_EQ(general(123456.0, 12), "123456");
  EXPECT_EQ(general(9.9999999999999, 3), "10");
  EXPECT_EQ(general(2.5e20, 12), "2.5e+20");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> ex(-40, 40);
  char ref[64];
  for (int i = 0; i < 20000; ++i) {
    const double v = mant(rng) * std::pow(10.0, ex(rng));
    const double back = parse(general(v, 12));
    EXPECT_LE(std::abs(back - v), 6e-12 * std::abs(v)) << v << " " << general(v, 12);
    std::snprintf(ref, sizeof ref, "%.12g", v);
    // Same notation and length as printf (digits may differ at a tie only).
    EXPECT_EQ(general(v, 12).size(), std::string(ref).size()) << v << " " << ref;
  }
}

}  // namespace
}  // namespace navd::io
