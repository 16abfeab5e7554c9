#include "runtime/nav_report.h"

#include <cmath>

#include "core/units.h"
#include "drivers/gps/gps_time.h"
#include "runtime/json_writer.h"

namespace navd::runtime {
namespace {

double wrap_360(double deg) {
  const double d = std::fmod(deg, 360.0);
  return d < 0.0 ? d + 360.0 : d;
}

// Null where the solution means nothing yet (aligning): JSON readers see the
// field exist with no value, as they do for every other unknown.
void write_navigation(JsonWriter& w, const Solution& s) {
  const bool known = s.status != NavStatus::Aligning;
  const auto num = [&](const char* key, double v, int decimals) {
    if (known) w.number(key, v, decimals);
    else w.null(key);
  };
  const Eigen::Vector3d& v = s.v_n_mps;
  const Eigen::Vector3d& sr = s.sigma_r_n_m;
  const Eigen::Vector3d& sv = s.sigma_v_n_mps;
  const Eigen::Vector3d rpy_deg = s.rpy_rad * kRadToDeg, srpy_deg = s.sigma_rpy_rad * kRadToDeg;
  num("lat", s.position.lat_rad * kRadToDeg, 9);
  num("lon", s.position.lon_rad * kRadToDeg, 9);
  num("altHAE", s.position.h_m, 3);
  num("ecefx", s.r_e_m.x(), 3);
  num("ecefy", s.r_e_m.y(), 3);
  num("ecefz", s.r_e_m.z(), 3);
  num("velN", v.x(), 3);
  num("velE", v.y(), 3);
  num("velD", v.z(), 3);
  num("speed", v.head<2>().norm(), 3);
  num("track", track_deg(s), 2);
  num("climb", -v.z(), 3);
  num("roll", rpy_deg.x(), 3);
  num("pitch", rpy_deg.y(), 3);
  num("heading", heading_deg(s), 3);
  // gpsd: epx is the longitude (east) error, epy the latitude (north) one.
  num("epx", kSigmaTo95 * sr.y(), 3);
  num("epy", kSigmaTo95 * sr.x(), 3);
  num("epv", kSigmaTo95 * sr.z(), 3);
  num("sigma_n_m", sr.x(), 3);
  num("sigma_e_m", sr.y(), 3);
  num("sigma_d_m", sr.z(), 3);
  num("sigma_vn_mps", sv.x(), 4);
  num("sigma_ve_mps", sv.y(), 4);
  num("sigma_vd_mps", sv.z(), 4);
  num("sigma_roll_deg", srpy_deg.x(), 4);
  num("sigma_pitch_deg", srpy_deg.y(), 4);
  num("sigma_heading_deg", srpy_deg.z(), 4);
}

}  // namespace

void write_gps_time(JsonWriter& w, const GpsTime& t) {
  if (!t.valid) {
    w.null("time").null("leapseconds").null("gps_week").null("gps_tow_s");
    return;
  }
  char iso[32];
  drv::gps::format_iso8601(drv::gps::gps_ns_to_unix_ns(t.gps_ns, t.leap_s), iso);
  w.string("time", iso).integer("leapseconds", t.leap_s);
  w.integer("gps_week", drv::gps::gps_week(t.gps_ns));
  w.number("gps_tow_s", ns_to_s(drv::gps::gps_tow_ns(t.gps_ns)), 3);
}

int gpsd_mode(NavStatus s) { return s == NavStatus::Aligning ? 1 : 3; }

int gpsd_status(NavStatus s) {
  switch (s) {
    case NavStatus::Aligning: return 0;
    case NavStatus::Aided: return 6;
    case NavStatus::Coasting:
    case NavStatus::Degraded: return 5;
  }
  return 0;
}

double heading_deg(const Solution& s) { return wrap_360(s.rpy_rad.z() * kRadToDeg); }

double track_deg(const Solution& s) {
  return wrap_360(std::atan2(s.v_n_mps.y(), s.v_n_mps.x()) * kRadToDeg);
}

std::size_t encode_nav(const Solution& s, const GpsTime& t, const char* device, char* buf,
                       std::size_t capacity) {
  JsonWriter w(buf, capacity);
  w.begin_object().string("class", "NAV").integer("navd_schema", kNavdSchema).string("device", device);
  w.integer("mode", gpsd_mode(s.status)).integer("status", gpsd_status(s.status));
  w.string("navd_mode", nav_status_name(s.status));
  w.number("t_mono_s", ns_to_s(s.t_ns), 6);
  write_gps_time(w, t);
  write_navigation(w, s);
  w.end_object();
  return w.ok() ? w.size() : 0;
}

}  // namespace navd::runtime
