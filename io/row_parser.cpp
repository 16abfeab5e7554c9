#include "io/row_parser.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "core/samples.h"

namespace navd::io {
namespace {
// Clinger's fast path: a plain decimal [-]d+[.d+] of at most 19 digits whose
// integer mantissa w is at most 2^53 and with at most 22 fraction digits k is
// w / 10^k, both exact doubles, so one correctly rounded division gives the
// very double std::from_chars returns, at a fraction of its cost. Every other
// text (exponents, long mantissas, bad input) is left to std::from_chars.
// If the 8 characters at p are all digits, their value (SWAR, as in
// fast_float: the test and the conversion on one 64-bit word, little endian).
bool eight_digits(const char* p, std::uint64_t& value) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  if (((v & 0xF0F0F0F0F0F0F0F0) | (((v + 0x0606060606060606) & 0xF0F0F0F0F0F0F0F0) >> 4)) !=
      0x3333333333333333) {
    return false;
  }
  v -= 0x3030303030303030;
  v = v * 10 + (v >> 8);
  value = ((v & 0x000000FF000000FF) * (100 + (1000000ULL << 32)) +
           ((v >> 16) & 0x000000FF000000FF) * (1 + (10000ULL << 32))) >>
          32;
  return true;
}

bool plain_decimal(const char* p, const char* end, double& out) {
  static constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const bool negative = p != end && *p == '-';
  p += negative;
  std::uint64_t w = 0;
  const auto digits = [&] {
    const char* first = p;
    for (std::uint64_t eight; end - p >= 8 && eight_digits(p, eight); p += 8) w = 100000000 * w + eight;
    for (; p != end && static_cast<unsigned>(*p - '0') < 10; ++p) w = 10 * w + (*p - '0');
    return p - first;
  };
  const std::ptrdiff_t integer = digits();
  if (integer == 0) return false;
  std::ptrdiff_t fraction = 0;
  if (p != end && *p == '.') {
    ++p;
    if ((fraction = digits()) == 0) return false;
  }
  // 19 digits cannot overflow w; the test on w comes after.
  if (p != end || integer + fraction > 19 || w > (std::uint64_t{1} << 53) || fraction > 22) {
    return false;
  }
  const double a = static_cast<double>(w) / kPow10[fraction];
  out = negative ? -a : a;
  return true;
}

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
}  // namespace

RowParser::RowParser(ReadReport& report, const TextFile& file, std::vector<std::string> names)
    : report_(report), file_(file), names_(std::move(names)) {
  report_.file = file.path();
}

bool RowParser::begin(const std::vector<std::string_view>& fields) {
  fields_ = &fields;
  if (fields.size() == names_.size()) return true;
  report_.skip(SkipReason::FieldCount, file_.path() + ":" + std::to_string(file_.line_no()) + ": " +
                                           std::to_string(fields.size()) + " fields, expected " +
                                           std::to_string(names_.size()));
  return false;
}

bool RowParser::parse(std::size_t i, double& out, bool allow_empty) {
  const std::string_view f = (*fields_)[i];
  if (f.empty()) {
    if (allow_empty) {
      out = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
    return reject(i, SkipReason::NotANumber, "empty");
  }
  if (plain_decimal(f.data(), f.data() + f.size(), out)) return true;
  const auto r = std::from_chars(f.data(), f.data() + f.size(), out);
  if (r.ec == std::errc() && r.ptr == f.data() + f.size() && std::isfinite(out)) return true;
  // "nan" is how many writers (numpy, pandas, printf) say "no value".
  if (allow_empty && r.ec == std::errc() && r.ptr == f.data() + f.size() && std::isnan(out)) return true;
  const std::string quoted = "'" + std::string(f) + "'";
  if (r.ec == std::errc::result_out_of_range) {
    return reject(i, SkipReason::BadValue, quoted + " is out of range");
  }
  if (r.ec != std::errc() || r.ptr != f.data() + f.size()) {
    return reject(i, SkipReason::NotANumber, quoted + " is not a number");
  }
  return reject(i, SkipReason::NotFinite, quoted + " is not finite");
}

bool RowParser::number(std::size_t i, double& out) { return parse(i, out, false); }

bool RowParser::number_or_empty(std::size_t i, double& out) { return parse(i, out, true); }

bool RowParser::time_s(std::size_t i, double& t_s) {
  if (!number(i, t_s)) return false;
  if (have_last_ && !(t_s > last_t_s_)) {
    return reject(i, SkipReason::TimeOrder,
                  std::string((*fields_)[i]) + " does not increase on the previous row's " +
                      shortest(last_t_s_));
  }
  pending_t_s_ = t_s;
  return true;
}

bool RowParser::instant_ns(std::size_t i, std::int64_t& t_ns) {
  double t_s;
  if (!number(i, t_s)) return false;
  // Beyond this the nanosecond count overflows int64.
  if (std::abs(t_s) > 9.2e9) return reject(i, SkipReason::BadValue, "time out of range");
  t_ns = s_to_ns(t_s);
  return true;
}

bool RowParser::time_ns(std::size_t i, std::int64_t& t_ns) {
  if (!instant_ns(i, t_ns)) return false;
  if (have_last_ && t_ns <= last_t_ns_) {
    return reject(i, SkipReason::TimeOrder,
                  std::string((*fields_)[i]) + " does not increase on the previous row's " +
                      shortest(ns_to_s(last_t_ns_)));
  }
  pending_t_ns_ = t_ns;
  return true;
}

bool RowParser::reject(std::size_t i, SkipReason reason, const std::string& why) {
  report_.skip(reason, file_.path() + ":" + std::to_string(file_.line_no()) + ": field " +
                           names_[i] + ": " + why);
  return false;
}

void RowParser::accept() {
  ++report_.rows_read;
  have_last_ = true;
  last_t_s_ = pending_t_s_;
  last_t_ns_ = pending_t_ns_;
}

}  // namespace navd::io
