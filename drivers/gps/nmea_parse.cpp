#include "drivers/gps/nmea_parse.h"

#include <charconv>
#include <cmath>
#include <cstring>

#include "core/units.h"
#include "drivers/gps/gps_epoch.h"
#include "drivers/gps/gps_time.h"

namespace navd::drv::gps {
namespace {

constexpr double kKnotToMps = 1852.0 / 3600.0;
constexpr int kMaxFields = 32;

struct Field {
  const char* p = nullptr;
  std::size_t n = 0;
  bool empty() const { return n == 0; }
  bool is(char c) const { return n == 1 && p[0] == c; }
};

struct Fields {
  Field f[kMaxFields];
  int count = 0;
  Field operator[](int i) const { return i < count ? f[i] : Field{}; }
};

// Splits the data fields: after the address field, up to the '*'.
void split(const char* s, std::size_t n, Fields& out) {
  const char* end = static_cast<const char*>(std::memchr(s, '*', n));
  const char* p = static_cast<const char*>(std::memchr(s, ',', end - s));
  out.count = 0;
  while (p != nullptr && out.count < kMaxFields) {
    const char* start = p + 1;
    p = static_cast<const char*>(std::memchr(start, ',', end - start));
    out.f[out.count++] = Field{start, static_cast<std::size_t>((p ? p : end) - start)};
  }
}

bool to_double(Field f, double& v) {
  if (f.empty()) return false;
  const auto r = std::from_chars(f.p, f.p + f.n, v);
  return r.ec == std::errc() && r.ptr == f.p + f.n;
}

bool to_int(Field f, int& v) {
  if (f.empty()) return false;
  const auto r = std::from_chars(f.p, f.p + f.n, v);
  return r.ec == std::errc() && r.ptr == f.p + f.n;
}

bool digits(const char* p, int n, int& v) {
  v = 0;
  for (int i = 0; i < n; ++i) {
    if (p[i] < '0' || p[i] > '9') return false;
    v = v * 10 + (p[i] - '0');
  }
  return true;
}

// hhmmss[.s...] to ms of day, rounded to the nearest ms.
bool to_tod(Field f, std::int64_t& ms) {
  int hh, mm, ss;
  if (f.n < 6 || !digits(f.p, 2, hh) || !digits(f.p + 2, 2, mm) || !digits(f.p + 4, 2, ss)) {
    return false;
  }
  if (hh > 23 || mm > 59 || ss > 60) return false;
  double frac = 0.0;
  if (f.n > 6) {
    if (f.p[6] != '.') return false;
    if (f.n > 7 && !to_double(Field{f.p + 6, f.n - 6}, frac)) return false;
  }
  ms = ((hh * 60 + mm) * 60 + ss) * 1000LL + std::llround(frac * 1000.0);
  return true;
}

// (d)ddmm.mmmm with its hemisphere letter to radians.
bool to_angle(Field f, Field hemi, char negative, double max_deg, double& rad) {
  if (f.empty() || hemi.n != 1) return false;
  const char* dot = static_cast<const char*>(std::memchr(f.p, '.', f.n));
  const int deg_digits = static_cast<int>((dot ? dot - f.p : static_cast<long>(f.n)) - 2);
  int deg;
  double min;
  if (deg_digits < 1 || deg_digits > 3 || !digits(f.p, deg_digits, deg) ||
      !to_double(Field{f.p + deg_digits, f.n - deg_digits}, min) || min < 0.0 || min >= 60.0) {
    return false;
  }
  const double d = deg + min / 60.0;
  if (d > max_deg) return false;
  rad = (hemi.p[0] == negative ? -d : d) * kDegToRad;
  return hemi.p[0] == negative || hemi.p[0] == (negative == 'S' ? 'N' : 'E');
}

bool position(const Fields& f, int i, NmeaSentence& s) {
  s.has_position = to_angle(f[i], f[i + 1], 'S', 90.0, s.lat_rad) &&
                   to_angle(f[i + 2], f[i + 3], 'W', 180.0, s.lon_rad);
  return s.has_position || (f[i].empty() && f[i + 2].empty());
}

GpsFix gga_quality(int q) {
  switch (q) {
    case 1: case 3: return GpsFix::Single;        // 3: PPS fix
    case 2: case 9: return GpsFix::Differential;  // 9: SBAS on some receivers
    case 4: return GpsFix::RtkFixed;
    case 5: return GpsFix::RtkFloat;
    case 6: return GpsFix::DeadReckoning;
    case 7: return GpsFix::Manual;
    case 8: return GpsFix::Simulator;
    default: return GpsFix::None;  // 0 invalid
  }
}

// The mode indicator of RMC, VTG, GLL (NMEA 2.3 on), one letter of GNS.
GpsFix mode_letter(char m) {
  switch (m) {
    case 'A': return GpsFix::Single;
    case 'D': case 'P': return GpsFix::Differential;  // P: precise (GNS)
    case 'R': return GpsFix::RtkFixed;
    case 'F': return GpsFix::RtkFloat;
    case 'E': return GpsFix::DeadReckoning;
    case 'M': return GpsFix::Manual;
    case 'S': return GpsFix::Simulator;
    default: return GpsFix::None;  // N not valid
  }
}

// Before NMEA 2.3 there is no mode: a valid status means a single fix.
GpsFix mode_fix(Field m) { return m.empty() ? GpsFix::Single : mode_letter(m.p[0]); }

// GNS gives one letter per constellation (GPS, GLONASS, Galileo, ...): the best one.
GpsFix gns_mode(Field m) {
  GpsFix best = GpsFix::None;
  for (std::size_t i = 0; i < m.n; ++i) {
    const GpsFix f = mode_letter(m.p[i]);
    if (fix_rank(f) > fix_rank(best)) best = f;
  }
  return best;
}

// GGA and GNS altitude (MSL) and geoid separation; an empty separation leaves
// the ellipsoidal height unknown.
void heights(Field alt, Field sep, NmeaSentence& s) {
  s.has_alt = to_double(alt, s.alt_msl_m);
  s.has_geoid_sep = to_double(sep, s.geoid_sep_m);
}

bool parse_gga(const Fields& f, NmeaSentence& s) {
  int q;
  if (!to_tod(f[0], s.tod_ms) || !to_int(f[5], q) || !position(f, 1, s)) return false;
  s.has_tod = true;
  s.fix = gga_quality(q);
  s.fix_valid = true;
  if (!to_int(f[6], s.num_sv)) s.num_sv = -1;
  if (!to_double(f[7], s.hdop)) s.hdop = -1.0;
  heights(f[8], f[10], s);
  return true;
}

// "hhmmss.ss,llll.ll,a,yyyyy.yy,a,c--c,xx,x.x,x.x,x.x[,...]": time, position,
// mode letters, satellites, HDOP, altitude, separation (NMEA 0183 v4.11).
bool parse_gns(const Fields& f, NmeaSentence& s) {
  if (!to_tod(f[0], s.tod_ms) || !position(f, 1, s)) return false;
  s.has_tod = true;
  s.fix = gns_mode(f[5]);
  s.fix_valid = true;
  if (!to_int(f[6], s.num_sv)) s.num_sv = -1;
  if (!to_double(f[7], s.hdop)) s.hdop = -1.0;
  heights(f[8], f[9], s);
  return true;
}

// "llll.ll,a,yyyyy.yy,a,hhmmss.ss,A[,mode]": position, time, status.
bool parse_gll(const Fields& f, NmeaSentence& s) {
  if (!to_tod(f[4], s.tod_ms) || !position(f, 0, s)) return false;
  s.has_tod = true;
  s.fix = f[5].is('A') ? mode_fix(f[6]) : GpsFix::None;
  s.fix_valid = true;
  return true;
}

bool to_date_ddmmyy(Field f, NmeaDate& d) {
  int yy;
  if (f.n != 6 || !digits(f.p, 2, d.day) || !digits(f.p + 2, 2, d.month) ||
      !digits(f.p + 4, 2, yy)) {
    return false;
  }
  d.year = yy < 80 ? 2000 + yy : 1900 + yy;
  return gps_era_date(d.year, d.month, d.day);
}

// A speed with an empty course is a speed alone; a zero speed needs no course.
void velocity(Field speed_kn, Field course_deg, NmeaSentence& s) {
  double v, c = 0.0;
  if (!to_double(speed_kn, v)) return;
  s.has_speed = true;
  s.speed_mps = v * kKnotToMps;
  if (!to_double(course_deg, c) && v != 0.0) return;
  s.has_velocity = true;
  s.course_rad = c * kDegToRad;
}

bool parse_rmc(const Fields& f, NmeaSentence& s) {
  if (!to_tod(f[0], s.tod_ms) || !position(f, 2, s)) return false;
  s.has_tod = true;
  s.has_date = to_date_ddmmyy(f[8], s.date);
  s.fix = f[1].is('A') ? mode_fix(f[11]) : GpsFix::None;
  s.fix_valid = true;
  if (s.fix != GpsFix::None) velocity(f[6], f[7], s);
  return true;
}

bool parse_vtg(const Fields& f, NmeaSentence& s) {
  const bool lettered = f[1].is('T');  // NMEA 2.3 on: "c,T,m,M,kn,N,kmh,K,mode"
  if (lettered && mode_fix(f[8]) == GpsFix::None) return true;
  velocity(f[lettered ? 4 : 2], f[0], s);
  return true;
}

bool parse_gst(const Fields& f, NmeaSentence& s) {
  if (!to_tod(f[0], s.tod_ms)) return false;
  s.has_tod = true;
  s.has_sigma = to_double(f[5], s.sigma_lat_m) && to_double(f[6], s.sigma_lon_m) &&
                to_double(f[7], s.sigma_alt_m);
  return true;
}

bool parse_gsa(const Fields& f, NmeaSentence& s) {
  int type;
  if (!to_int(f[1], type)) return false;
  if (type == 1) {
    s.fix = GpsFix::None;
    s.fix_valid = true;
  }
  if (!to_double(f[14], s.pdop)) s.pdop = -1.0;
  if (!to_double(f[15], s.hdop)) s.hdop = -1.0;
  if (!to_double(f[16], s.vdop)) s.vdop = -1.0;
  return true;
}

bool parse_zda(const Fields& f, NmeaSentence& s) {
  if (!to_tod(f[0], s.tod_ms) || !to_int(f[1], s.date.day) || !to_int(f[2], s.date.month) ||
      !to_int(f[3], s.date.year)) {
    return false;
  }
  s.has_tod = true;
  s.has_date = gps_era_date(s.date.year, s.date.month, s.date.day);
  return s.has_date;
}

NmeaType type_of(const char* t) {
  if (std::memcmp(t, "GGA", 3) == 0) return NmeaType::Gga;
  if (std::memcmp(t, "RMC", 3) == 0) return NmeaType::Rmc;
  if (std::memcmp(t, "VTG", 3) == 0) return NmeaType::Vtg;
  if (std::memcmp(t, "GST", 3) == 0) return NmeaType::Gst;
  if (std::memcmp(t, "GSA", 3) == 0) return NmeaType::Gsa;
  if (std::memcmp(t, "ZDA", 3) == 0) return NmeaType::Zda;
  if (std::memcmp(t, "GLL", 3) == 0) return NmeaType::Gll;
  if (std::memcmp(t, "GNS", 3) == 0) return NmeaType::Gns;
  return NmeaType::Other;
}

}  // namespace

bool parse_nmea(const std::uint8_t* data, std::size_t size, NmeaSentence& out) {
  const char* s = reinterpret_cast<const char*>(data);
  // "$ttSSS," at least: a proprietary "$P..." sentence has no talker and is Other.
  if (size < 7 || s[0] != '$' || s[1] == 'P' || s[6] != ',') return false;
  out = NmeaSentence{};
  out.type = type_of(s + 3);
  if (out.type == NmeaType::Other) return false;
  out.talker[0] = s[1];
  out.talker[1] = s[2];
  Fields f;
  split(s, size, f);
  switch (out.type) {
    case NmeaType::Gga: return parse_gga(f, out);
    case NmeaType::Rmc: return parse_rmc(f, out);
    case NmeaType::Vtg: return parse_vtg(f, out);
    case NmeaType::Gst: return parse_gst(f, out);
    case NmeaType::Gsa: return parse_gsa(f, out);
    case NmeaType::Zda: return parse_zda(f, out);
    case NmeaType::Gll: return parse_gll(f, out);
    case NmeaType::Gns: return parse_gns(f, out);
    case NmeaType::Other: break;
  }
  return false;
}

}  // namespace navd::drv::gps
