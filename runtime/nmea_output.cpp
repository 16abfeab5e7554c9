#include "runtime/nmea_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "config/udp_output.h"
#include "core/units.h"
#include "drivers/gps/nmea_fields.h"

namespace navd::runtime {
namespace {

using drv::gps::NmeaTime;

struct Fix {
  int gga_quality;
  char mode;       // RMC and VTG mode indicator
  char rmc_status;
};

Fix fix_of(NavStatus s) {
  switch (s) {
    case NavStatus::Aided: return {1, 'A', 'A'};
    case NavStatus::Coasting:
    case NavStatus::Degraded: return {6, 'E', 'A'};
    case NavStatus::Aligning: break;
  }
  return {0, 'N', 'V'};
}

// Appends "$body*hh\r\n"; the body is written by the caller at `body`.
class Sentences {
 public:
  Sentences(char* buf, std::size_t cap) : buf_(buf), cap_(cap) {}
  // Room for a body, after the '$'.
  char* body() { return scratch_; }
  static constexpr std::size_t kBody = 160;

  void finish() {
    unsigned sum = 0;
    for (const char* p = scratch_; *p; ++p) sum ^= static_cast<unsigned char>(*p);
    const std::size_t room = n_ < cap_ ? cap_ - n_ : 0;
    const int w = std::snprintf(buf_ + n_, room, "$%s*%02X\r\n", scratch_, sum);
    if (w < 0 || static_cast<std::size_t>(w) >= room) ok_ = false;
    else n_ += static_cast<std::size_t>(w);
  }
  std::size_t size() const { return ok_ ? n_ : 0; }

 private:
  char* buf_;
  std::size_t cap_, n_ = 0;
  bool ok_ = true;
  char scratch_[kBody] = {};
};

// The time-of-day field, empty without GPS time.
int put_tod(char* p, const GpsTime& t, const NmeaTime& utc) {
  return t.valid ? drv::gps::put_nmea_tod(p, utc.tod_cs) : 0;
}

void gga(Sentences& out, const Solution& s, const GpsTime& t, const NmeaTime& utc, const char* talker) {
  char* b = out.body();
  int n = std::sprintf(b, "%sGGA,", talker);
  n += put_tod(b + n, t, utc);
  b[n++] = ',';
  n += drv::gps::put_nmea_lat_lon(b + n, s.position.lat_rad, s.position.lon_rad);
  std::sprintf(b + n, ",%d,,,%.3f,M,0.000,M,,", fix_of(s.status).gga_quality, s.position.h_m);
  out.finish();
}

void rmc(Sentences& out, const Solution& s, const GpsTime& t, const NmeaTime& utc, const char* talker) {
  const Fix f = fix_of(s.status);
  const drv::gps::SpeedCourse sc = drv::gps::speed_course(s.v_n_mps.head<2>());
  char* b = out.body();
  int n = std::sprintf(b, "%sRMC,", talker);
  n += put_tod(b + n, t, utc);
  n += std::sprintf(b + n, ",%c,", f.rmc_status);
  n += drv::gps::put_nmea_lat_lon(b + n, s.position.lat_rad, s.position.lon_rad);
  n += std::sprintf(b + n, ",%.3f,%.3f,", sc.knots, sc.course_deg);
  if (t.valid)
    n += std::sprintf(b + n, "%02d%02d%02d", utc.date.day, utc.date.month, utc.date.year % 100);
  std::sprintf(b + n, ",,,%c", f.mode);
  out.finish();
}

void vtg(Sentences& out, const Solution& s, const char* talker) {
  const drv::gps::SpeedCourse sc = drv::gps::speed_course(s.v_n_mps.head<2>());
  std::sprintf(out.body(), "%sVTG,%.3f,T,,M,%.3f,N,%.3f,K,%c", talker, sc.course_deg, sc.knots,
               sc.knots * 1.852, fix_of(s.status).mode);
  out.finish();
}

void hdt(Sentences& out, const Solution& s, const char* talker) {
  std::sprintf(out.body(), "%sHDT,%.3f,T", talker, heading_deg(s));
  out.finish();
}

void gst(Sentences& out, const Solution& s, const GpsTime& t, const NmeaTime& utc, const char* talker) {
  const ErrorEllipse e = horizontal_error_ellipse(s);
  const Eigen::Vector3d& sr = s.sigma_r_n_m;
  char* b = out.body();
  int n = std::sprintf(b, "%sGST,", talker);
  n += put_tod(b + n, t, utc);
  // The range-residual RMS belongs to a receiver's own solution: empty.
  std::sprintf(b + n, ",,%.3f,%.3f,%.1f,%.3f,%.3f,%.3f", e.major_m, e.minor_m, e.orientation_deg,
               sr.x(), sr.y(), sr.z());
  out.finish();
}

}  // namespace

void set_talker(NmeaOutputConfig& c, const char* talker) {
  if (!is_nmea_talker(talker))
    throw std::invalid_argument(std::string("NMEA talker must be two upper-case letters, got \"") +
                                talker + "\"");
  c.talker[0] = talker[0];
  c.talker[1] = talker[1];
}

ErrorEllipse horizontal_error_ellipse(const Solution& s) {
  Eigen::Matrix2d P = s.P_nav_n.topLeftCorner<2, 2>();
  if (P.isZero()) P = s.sigma_r_n_m.head<2>().cwiseAbs2().asDiagonal();
  // Eigen-decomposition of the symmetric 2x2 in closed form.
  const double a = P(0, 0), d = P(1, 1), b = 0.5 * (P(0, 1) + P(1, 0));
  const double mid = 0.5 * (a + d), half = std::hypot(0.5 * (a - d), b);
  ErrorEllipse e;
  e.major_m = std::sqrt(std::max(mid + half, 0.0));
  e.minor_m = std::sqrt(std::max(mid - half, 0.0));
  // Angle of the major axis from north (x) towards east (y).
  double ang = 0.5 * std::atan2(2.0 * b, a - d) * kRadToDeg;
  if (ang < 0.0) ang += 180.0;
  e.orientation_deg = ang;
  return e;
}

std::size_t encode_nmea_sentences(const Solution& s, const GpsTime& t, const NmeaOutputConfig& c,
                                  char* buf, std::size_t capacity) {
  Sentences out(buf, capacity);
  const NmeaTime utc = t.valid ? drv::gps::nmea_utc(t.gps_ns, t.leap_s) : NmeaTime{};
  if (c.gga) gga(out, s, t, utc, c.talker);
  if (c.rmc) rmc(out, s, t, utc, c.talker);
  if (c.vtg) vtg(out, s, c.talker);
  if (c.hdt && s.status != NavStatus::Aligning) hdt(out, s, c.talker);
  if (c.gst) gst(out, s, t, utc, c.talker);
  return out.size();
}

}  // namespace navd::runtime
