#include "drivers/gps/gps_json.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/units.h"
#include "drivers/gps/gps_time.h"

namespace navd::drv::gps {
namespace {

constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
constexpr double kMaxScaled = 9e15;  // exact integers in a double

class Line {
 public:
  explicit Line(char* buf) : p_(buf) {}

  template <std::size_t N>
  Line& text(const char (&s)[N]) {  // a literal: its length is known
    std::memcpy(p_, s, N - 1);
    p_ += N - 1;
    return *this;
  }
  Line& name(const char* s) {
    const std::size_t n = std::strlen(s);
    std::memcpy(p_, s, n);
    p_ += n;
    return *this;
  }
  Line& digits(int v, int n) {  // v >= 0 in exactly n digits
    for (int i = n - 1; i >= 0; --i, v /= 10) p_[i] = static_cast<char>('0' + v % 10);
    p_ += n;
    return *this;
  }
  Line& integer(long long v) {
    p_ = std::to_chars(p_, p_ + 24, v).ptr;
    return *this;
  }
  // "YYYY-MM-DDThh:mm:ss.sssZ", milliseconds rounded down (as format_iso8601).
  Line& iso8601(std::int64_t unix_ns) {
    const UtcParts u = utc_parts(unix_ns);
    const int ms = u.ms_of_day;
    digits(u.date.year, 4).text("-").digits(u.date.month, 2).text("-").digits(u.date.day, 2);
    text("T").digits(ms / 3600000, 2).text(":").digits(ms / 60000 % 60, 2);
    return text(":").digits(ms / 1000 % 60, 2).text(".").digits(ms % 1000, 3).text("Z");
  }
  // "%.{decimals}f"
  Line& fixed(double v, int decimals) {
    const double scaled = std::abs(v) * kPow10[decimals];
    if (!(scaled < kMaxScaled)) {
      p_ = std::to_chars(p_, p_ + 340, v, std::chars_format::fixed, decimals).ptr;
      return *this;
    }
    if (std::signbit(v)) *p_++ = '-';
    auto q = static_cast<std::uint64_t>(scaled + 0.5);
    char digits[24];
    int n = 0;
    for (; n <= decimals || q != 0; q /= 10) digits[n++] = static_cast<char>('0' + q % 10);
    while (n > decimals) *p_++ = digits[--n];
    if (decimals > 0) *p_++ = '.';
    while (n > 0) *p_++ = digits[--n];
    return *this;
  }
  template <std::size_t N>
  Line& field(const char (&key)[N], double v, int decimals) {
    return text(key).fixed(v, decimals);
  }
  template <std::size_t N>
  Line& field(const char (&key)[N], const std::optional<double>& v, int decimals) {
    return v ? field(key, *v, decimals) : *this;
  }
  std::size_t size(const char* buf) const { return static_cast<std::size_t>(p_ - buf); }

 private:
  char* p_;
};

}  // namespace

std::size_t format_tpv(const GpsEpoch& e, char* buf) {
  Line l(buf);
  l.text("{\"class\":\"TPV\",\"protocol\":\"").name(protocol_name(e.protocol));
  l.text("\",\"time\":\"").iso8601(gps_ns_to_unix_ns(e.gps_ns, e.leap_s));
  l.text("\",\"gpsWeek\":").integer(gps_week(e.gps_ns));
  l.field(",\"gpsTow\":", 1e-9 * static_cast<double>(gps_tow_ns(e.gps_ns)), 3);
  l.text(",\"leapSeconds\":").integer(e.leap_s);
  l.text(",\"fix\":\"").name(fix_name(e.fix)).text("\"");
  l.field(",\"lat\":", e.lat_rad * kRadToDeg, 9).field(",\"lon\":", e.lon_rad * kRadToDeg, 9);
  // Unknown, said so: an MSL altitude is never given for an ellipsoidal height.
  if (e.h_m) {
    l.field(",\"altHAE\":", *e.h_m, 3);
  } else {
    l.text(",\"altHAE\":null");
  }
  l.field(",\"altMSL\":", e.alt_msl_m, 3);
  if (e.v_ne_mps) l.field(",\"velN\":", e.v_ne_mps->x(), 3).field(",\"velE\":", e.v_ne_mps->y(), 3);
  l.field(",\"speed\":", e.speed_mps, 3);
  l.field(",\"velD\":", e.v_d_mps, 3);
  if (e.num_sv) l.text(",\"nSat\":").integer(*e.num_sv);
  l.field(",\"hdop\":", e.hdop, 2).field(",\"vdop\":", e.vdop, 2).field(",\"pdop\":", e.pdop, 2);
  if (e.sigma_r_n_m) {
    l.field(",\"sigN\":", e.sigma_r_n_m->x(), 3);
    l.field(",\"sigE\":", e.sigma_r_n_m->y(), 3);
    l.field(",\"sigD\":", e.sigma_r_n_m->z(), 3);
  }
  l.field(",\"sigV\":", e.sigma_v_mps, 3);
  l.text("}\n");
  return l.size(buf);
}

}  // namespace navd::drv::gps
