#include "drivers/gps/gps_encode.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "core/units.h"
#include "drivers/byte_order.h"
#include "drivers/gps/gps_lexer.h"
#include "drivers/gps/gps_time.h"
#include "drivers/gps/nmea_fields.h"
#include "drivers/gps/novatel_parse.h"
#include "drivers/gps/ubx_parse.h"
#include "geodesy/wgs84.h"

namespace navd::drv::gps {
namespace {

NmeaTime nmea_time(const GpsEpoch& e) { return nmea_utc(e.gps_ns, e.leap_s); }

int put_position(char* p, const GpsEpoch& e) { return put_nmea_lat_lon(p, e.lat_rad, e.lon_rad); }

char mode_char(GpsFix f) {
  switch (f) {
    case GpsFix::None: return 'N';
    case GpsFix::Single: return 'A';
    case GpsFix::Differential: return 'D';
    case GpsFix::RtkFixed: return 'R';
    case GpsFix::RtkFloat: return 'F';
    case GpsFix::DeadReckoning: return 'E';
    case GpsFix::Manual: return 'M';
    case GpsFix::Simulator: return 'S';
    case GpsFix::TimeOnly: case GpsFix::Unverified: return 'N';
  }
  return 'N';
}

// GGA's quality indicator: it has no time-only or unverified class.
int gga_quality(GpsFix f) {
  return f == GpsFix::TimeOnly || f == GpsFix::Unverified ? 0 : static_cast<int>(f);
}

// NMEA's status A/V: valid for the position fixes and dead reckoning (NMEA 4.1).
bool nmea_valid(GpsFix f) {
  return f != GpsFix::None && f != GpsFix::TimeOnly && f != GpsFix::Unverified;
}

void gga(const GpsEpoch& e, const NmeaTime& t, const char* talker, std::vector<std::uint8_t>& out) {
  char b[160];
  int n = std::sprintf(b, "%.2sGGA,", talker);
  n += put_nmea_tod(b + n, t.tod_cs);
  b[n++] = ',';
  n += put_position(b + n, e);
  const double msl = e.alt_msl_m.value_or(*e.h_m);
  n += std::sprintf(b + n, ",%d,%02d,", gga_quality(e.fix), e.num_sv.value_or(0));
  if (e.hdop) n += std::sprintf(b + n, "%.2f", *e.hdop);
  std::sprintf(b + n, ",%.3f,M,%.3f,M,,", msl, *e.h_m - msl);
  append_nmea(b, out);
}

void rmc(const GpsEpoch& e, const NmeaTime& t, const char* talker, std::vector<std::uint8_t>& out) {
  char b[160];
  int n = std::sprintf(b, "%.2sRMC,", talker);
  n += put_nmea_tod(b + n, t.tod_cs);
  n += std::sprintf(b + n, ",%c,", nmea_valid(e.fix) ? 'A' : 'V');
  n += put_position(b + n, e);
  b[n++] = ',';
  if (e.v_ne_mps) {
    const SpeedCourse sc = speed_course(*e.v_ne_mps);
    n += std::sprintf(b + n, "%.3f,%.3f", sc.knots, sc.course_deg);
  } else {
    b[n++] = ',';
  }
  std::sprintf(b + n, ",%02d%02d%02d,,,%c", t.date.day, t.date.month, t.date.year % 100,
               mode_char(e.fix));
  append_nmea(b, out);
}

void vtg(const GpsEpoch& e, const char* talker, std::vector<std::uint8_t>& out) {
  if (!e.v_ne_mps) return;
  const SpeedCourse sc = speed_course(*e.v_ne_mps);
  char b[120];
  std::sprintf(b, "%.2sVTG,%.3f,T,,M,%.3f,N,%.3f,K,%c", talker, sc.course_deg, sc.knots,
               sc.knots * 1.852, mode_char(e.fix));
  append_nmea(b, out);
}

void gst(const GpsEpoch& e, const NmeaTime& t, const char* talker, std::vector<std::uint8_t>& out) {
  if (!e.sigma_r_n_m) return;
  const Eigen::Vector3d& s = *e.sigma_r_n_m;
  char b[160];
  int n = std::sprintf(b, "%.2sGST,", talker);
  n += put_nmea_tod(b + n, t.tod_cs);
  // The error ellipse is written axis-aligned: the sigmas carry no correlation.
  std::sprintf(b + n, ",,%.3f,%.3f,%.1f,%.3f,%.3f,%.3f", std::max(s.x(), s.y()),
               std::min(s.x(), s.y()), s.x() >= s.y() ? 0.0 : 90.0, s.x(), s.y(), s.z());
  append_nmea(b, out);
}

void zda(const NmeaTime& t, const char* talker, std::vector<std::uint8_t>& out) {
  char b[80];
  int n = std::sprintf(b, "%.2sZDA,", talker);
  n += put_nmea_tod(b + n, t.tod_cs);
  std::sprintf(b + n, ",%02d,%02d,%04d,00,00", t.date.day, t.date.month, t.date.year);
  append_nmea(b, out);
}

template <class T>
T clamp_cast(double v) {
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  return static_cast<T>(std::llround(std::clamp(v, lo, hi)));
}

// An accuracy in mm; unknown (negative) as the largest value, as u-blox does without a fix.
std::uint32_t acc_mm(double sigma_m) {
  return sigma_m >= 0.0 ? clamp_cast<std::uint32_t>(sigma_m * 1e3)
                        : std::numeric_limits<std::uint32_t>::max();
}

std::uint32_t novatel_pos_type(GpsFix f) {
  switch (f) {
    case GpsFix::None: return 0;            // NONE
    case GpsFix::Single: return 16;         // SINGLE
    case GpsFix::Differential: return 17;  // PSRDIFF
    case GpsFix::RtkFloat: return 34;       // NARROW_FLOAT
    case GpsFix::RtkFixed: return 50;       // NARROW_INT
    case GpsFix::DeadReckoning: return 19;  // PROPAGATED
    case GpsFix::Manual: case GpsFix::Simulator: case GpsFix::TimeOnly:
    case GpsFix::Unverified: return 0;  // no such class
  }
  return 0;
}

// NAV-PVT fixType: 0 none, 1 dead reckoning, 3 3-D, 5 time only; an
// unverified fix is a 3-D one without gnssFixOK. Manual and simulator have no
// u-blox class: none.
std::uint8_t ubx_fix_type(GpsFix f) {
  switch (f) {
    case GpsFix::DeadReckoning: return 1;
    case GpsFix::TimeOnly: return 5;
    case GpsFix::None: case GpsFix::Manual: case GpsFix::Simulator: return 0;
    case GpsFix::Unverified: case GpsFix::Single: case GpsFix::Differential:
    case GpsFix::RtkFixed: case GpsFix::RtkFloat: return 3;
  }
  return 0;
}

}  // namespace

void append_nmea(const char* body, std::vector<std::uint8_t>& out) {
  std::uint8_t sum = 0;
  for (const char* c = body; *c; ++c) sum ^= static_cast<std::uint8_t>(*c);
  char tail[8];
  std::sprintf(tail, "*%02X\r\n", sum);
  out.push_back('$');
  out.insert(out.end(), body, body + std::strlen(body));
  out.insert(out.end(), tail, tail + 5);
}

void append_ubx(std::uint8_t cls, std::uint8_t id, const std::uint8_t* payload, std::size_t n,
                std::vector<std::uint8_t>& out) {
  const std::size_t start = out.size();
  out.insert(out.end(), {0xB5, 0x62, cls, id});
  put_le<std::uint16_t>(out, static_cast<std::uint16_t>(n));
  out.insert(out.end(), payload, payload + n);
  put_le<std::uint16_t>(out, ubx_checksum(out.data() + start + 2, n + 4));
}

void encode_nmea(const GpsEpoch& e, std::vector<std::uint8_t>& out, const NmeaSentences& w) {
  if (!e.h_m) throw std::invalid_argument("encode_nmea: the epoch has no height");
  if (w.talker.size() != 2) throw std::invalid_argument("encode_nmea: talker must be 2 letters");
  const NmeaTime t = nmea_time(e);
  const char* talker = w.talker.c_str();
  if (w.gga) gga(e, t, talker, out);
  if (w.rmc) rmc(e, t, talker, out);
  if (w.vtg) vtg(e, talker, out);
  if (w.gst) gst(e, t, talker, out);
  if (w.zda) zda(t, talker, out);
}

void encode_ubx_nav_pvt(const GpsEpoch& e, std::vector<std::uint8_t>& out) {
  if (!e.h_m) throw std::invalid_argument("encode_ubx_nav_pvt: the epoch has no height");
  const std::int64_t gps_ms = (e.gps_ns + 500000) / 1000000;
  const std::int64_t unix_ms = gps_ns_to_unix_ns(gps_ms * 1000000, e.leap_s) / 1000000;
  const CivilDate d = civil_from_days(unix_ms / 86400000);
  const std::int64_t tod_ms = unix_ms % 86400000;
  const Eigen::Vector3d v = e.v_n_mps();
  const bool fix = fix_rank(e.fix) > fix_rank(GpsFix::Simulator);
  std::uint8_t flags = fix ? 0x01 : 0x00;
  if (fix && e.fix != GpsFix::Single) flags |= 0x02;
  if (e.fix == GpsFix::RtkFloat) flags |= 1 << 6;
  if (e.fix == GpsFix::RtkFixed) flags |= 2 << 6;
  const double h_acc = e.sigma_r_n_m ? e.sigma_r_n_m->head<2>().norm() : -1.0;
  const double v_acc = e.sigma_r_n_m ? e.sigma_r_n_m->z() : -1.0;
  const double course_deg = speed_course(v.head<2>()).course_deg;

  std::vector<std::uint8_t> p;
  p.reserve(kUbxNavPvtLen);
  put_le<std::uint32_t>(p, static_cast<std::uint32_t>(gps_ms % (kSecondsPerWeek * 1000)));
  put_le<std::uint16_t>(p, static_cast<std::uint16_t>(d.year));
  p.insert(p.end(), {static_cast<std::uint8_t>(d.month), static_cast<std::uint8_t>(d.day),
                     static_cast<std::uint8_t>(tod_ms / 3600000),
                     static_cast<std::uint8_t>(tod_ms / 60000 % 60),
                     static_cast<std::uint8_t>(tod_ms / 1000 % 60), 0x07});
  put_le<std::uint32_t>(p, 20);  // tAcc (ns)
  put_le<std::int32_t>(p, static_cast<std::int32_t>(tod_ms % 1000 * 1000000));  // nano
  p.insert(p.end(), {ubx_fix_type(e.fix), flags, 0x00,
                     static_cast<std::uint8_t>(e.num_sv.value_or(0))});
  put_le<std::int32_t>(p, clamp_cast<std::int32_t>(e.lon_rad * kRadToDeg * 1e7));
  put_le<std::int32_t>(p, clamp_cast<std::int32_t>(e.lat_rad * kRadToDeg * 1e7));
  put_le<std::int32_t>(p, clamp_cast<std::int32_t>(*e.h_m * 1e3));
  put_le<std::int32_t>(p, clamp_cast<std::int32_t>(e.alt_msl_m.value_or(*e.h_m) * 1e3));
  put_le<std::uint32_t>(p, acc_mm(h_acc));
  put_le<std::uint32_t>(p, acc_mm(v_acc));
  for (int i = 0; i < 3; ++i) put_le<std::int32_t>(p, clamp_cast<std::int32_t>(v[i] * 1e3));
  put_le<std::int32_t>(p, clamp_cast<std::int32_t>(v.head<2>().norm() * 1e3));  // gSpeed
  put_le<std::int32_t>(p, clamp_cast<std::int32_t>(course_deg * 1e5));         // headMot
  put_le<std::uint32_t>(p, acc_mm(e.sigma_v_mps.value_or(-1.0)));  // sAcc
  put_le<std::uint32_t>(p, 0);                                                   // headAcc
  put_le<std::uint16_t>(p, clamp_cast<std::uint16_t>(e.pdop.value_or(99.99) * 100.0));
  p.resize(kUbxNavPvtLen, 0);  // flags3, reserved, headVeh, magDec, magAcc
  append_ubx(kUbxClassNav, kUbxNavPvt, p.data(), p.size(), out);
}

void encode_bestxyzb(const GpsEpoch& e, std::vector<std::uint8_t>& out) {
  if (!e.h_m) throw std::invalid_argument("encode_bestxyzb: the epoch has no height");
  const std::int64_t gps_ms = (e.gps_ns + 500000) / 1000000;
  const Eigen::Matrix3d C_n_e = earth::C_n_e(e.lat_rad, e.lon_rad);
  const Eigen::Vector3d r_e = earth::geodetic_to_ecef({e.lat_rad, e.lon_rad, *e.h_m});
  const Eigen::Vector3d sigma_e =
      e.sigma_r_n_m
          ? (C_n_e * e.sigma_r_n_m->array().square().matrix().asDiagonal() * C_n_e.transpose())
                .diagonal()
                .cwiseSqrt()
                .eval()
          : Eigen::Vector3d::Constant(1e3);
  const bool vel = e.v_ne_mps && e.v_d_mps;
  const Eigen::Vector3d v_e = C_n_e * e.v_n_mps();
  const float sigma_v = static_cast<float>(e.sigma_v_mps.value_or(1e3));
  const std::uint32_t type = novatel_pos_type(e.fix);

  const std::size_t start = out.size();
  out.insert(out.end(), {0xAA, 0x44, 0x12, static_cast<std::uint8_t>(kNovatelHeaderLen)});
  put_le<std::uint16_t>(out, kNovatelBestxyzId);
  out.insert(out.end(), {0x00, 0x20});  // binary original message; port COM1
  put_le<std::uint16_t>(out, static_cast<std::uint16_t>(kNovatelBestxyzLen));
  put_le<std::uint16_t>(out, 0);  // sequence
  out.insert(out.end(), {0x00, kNovatelFinesteering});
  put_le<std::uint16_t>(out, static_cast<std::uint16_t>(gps_ms / (kSecondsPerWeek * 1000)));
  put_le<std::uint32_t>(out, static_cast<std::uint32_t>(gps_ms % (kSecondsPerWeek * 1000)));
  put_le<std::uint32_t>(out, 0);  // receiver status
  put_le<std::uint16_t>(out, 0);  // reserved
  put_le<std::uint16_t>(out, 0);  // software build
  put_le<std::uint32_t>(out, e.fix == GpsFix::None ? 1u : 0u);  // INSUFFICIENT_OBS / SOL_COMPUTED
  put_le<std::uint32_t>(out, type);
  for (int i = 0; i < 3; ++i) put_le<double>(out, r_e[i]);
  for (int i = 0; i < 3; ++i) put_le<float>(out, static_cast<float>(sigma_e[i]));
  put_le<std::uint32_t>(out, vel && e.fix != GpsFix::None ? 0u : 1u);
  put_le<std::uint32_t>(out, vel ? 8u : 0u);  // DOPPLER_VELOCITY / NONE
  for (int i = 0; i < 3; ++i) put_le<double>(out, v_e[i]);
  for (int i = 0; i < 3; ++i) put_le<float>(out, sigma_v);
  out.insert(out.end(), {'0', 0, 0, 0});                       // station id
  for (int i = 0; i < 3; ++i) put_le<float>(out, 0.0f);        // latency, diff age, sol age
  const auto sv = static_cast<std::uint8_t>(e.num_sv.value_or(0));
  out.insert(out.end(), {sv, sv, sv, 0, 0, 0, 0, 0});
  put_le<std::uint32_t>(out, novatel_crc32(out.data() + start, out.size() - start));
}

void encode_epoch(GpsProtocol p, const GpsEpoch& e, std::vector<std::uint8_t>& out) {
  switch (p) {
    case GpsProtocol::Nmea: return encode_nmea(e, out);
    case GpsProtocol::Ubx: return encode_ubx_nav_pvt(e, out);
    case GpsProtocol::Novatel: return encode_bestxyzb(e, out);
    case GpsProtocol::Auto: break;
  }
  throw std::invalid_argument("encode_epoch: name a protocol (nmea, ubx or novatel), not auto");
}

}  // namespace navd::drv::gps
