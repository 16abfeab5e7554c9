#include "drivers/gps/gps_assembler.h"

#include <cmath>

#include "drivers/gps/gps_time.h"
#include "geodesy/wgs84.h"

namespace navd::drv::gps {
namespace {

constexpr std::int64_t kWeek_ns = kSecondsPerWeek * kNsPerS;
constexpr int kUbxSolType = kUbxNavSol, kUbxPosllhType = kUbxNavPosllh;

// u-blox hAcc is a horizontal (2-D) accuracy: split evenly over north and east.
Eigen::Vector3d ubx_sigma(double h_acc_m, double v_acc_m) {
  return {h_acc_m / std::sqrt(2.0), h_acc_m / std::sqrt(2.0), v_acc_m};
}

void set_position(GpsEpoch& e, const Eigen::Vector3d& r_e_m) {
  const Geodetic g = earth::ecef_to_geodetic(r_e_m);
  e.lat_rad = g.lat_rad;
  e.lon_rad = g.lon_rad;
  e.h_m = g.h_m;
}

void set_velocity(GpsEpoch& e, const Eigen::Vector3d& v_n_mps) {
  e.v_ne_mps = v_n_mps.head<2>();
  e.v_d_mps = v_n_mps.z();
}

}  // namespace

EpochAssembler::EpochAssembler(int leap_s, bool nmea_beside_binary)
    : leap_s_(leap_s), nmea_beside_binary_(nmea_beside_binary) {}

void EpochAssembler::hand_on(const GpsEpoch& e, EpochSink& out) {
  ++counters_.epochs;
  out.epoch(e);
}

void EpochAssembler::binary_seen() {
  if (!binary_seen_ && !nmea_beside_binary_) nmea_ = NmeaOpen{};
  binary_seen_ = true;
}

void EpochAssembler::note_time(std::int64_t gps_ns) {
  has_gps_time_ = true;
  last_gps_ns_ = gps_ns;
}

// The week of a time of week from the last GPS time seen, rolling over when
// the time of week went back by more than half a week.
bool EpochAssembler::week_for(std::uint32_t itow_ms, int& week) const {
  if (!has_gps_time_) return false;
  week = gps_week(last_gps_ns_);
  if (static_cast<std::int64_t>(itow_ms) * 1000000 < gps_tow_ns(last_gps_ns_) - kWeek_ns / 2) {
    ++week;
  }
  return true;
}

void EpochAssembler::add(const NmeaSentence& s, std::int64_t t_rx_ns, EpochSink& out) {
  if (binary_seen_ && !nmea_beside_binary_) {
    ++counters_.nmea_ignored;
    return;
  }
  switch (nmea_cycle_.begin(s.has_tod, s.tod_ms, static_cast<int>(s.type))) {
    case CycleTracker::Begin::Merge: break;
    case CycleTracker::Begin::CloseAndNew: close_nmea(out); [[fallthrough]];
    case CycleTracker::Begin::New: nmea_ = NmeaOpen{}; break;
    case CycleTracker::Begin::Ignore: ++counters_.late; return;
  }
  NmeaOpen& o = nmea_;
  GpsEpoch& e = o.e;
  e.t_rx_ns = t_rx_ns;
  if (s.has_tod && !o.has_tod) {
    o.has_tod = true;
    o.tod_ms = s.tod_ms;
  }
  if (s.has_date) {
    o.has_date = true;
    o.day = days_from_civil(s.date.year, s.date.month, s.date.day);
  }
  const bool gga = s.type == NmeaType::Gga;
  if (s.has_position && (gga || !o.has_position)) {
    o.has_position = true;
    e.lat_rad = s.lat_rad;
    e.lon_rad = s.lon_rad;
  }
  // GGA's quality is the most detailed; RMC's status and mode, then GSA's fix type.
  if (s.fix_valid && (gga || !o.fix_from_gga)) {
    if (gga || s.type == NmeaType::Rmc || e.fix == GpsFix::None) e.fix = s.fix;
    o.fix_from_gga = o.fix_from_gga || gga;
  }
  if (gga && s.has_alt) {
    e.alt_msl_m = s.alt_msl_m;
    e.h_m = s.alt_msl_m + s.geoid_sep_m;
  }
  if (gga && s.num_sv >= 0) e.num_sv = s.num_sv;
  if (s.hdop >= 0.0 && (gga || !e.hdop)) e.hdop = s.hdop;
  if (s.pdop >= 0.0) e.pdop = s.pdop;
  if (s.vdop >= 0.0) e.vdop = s.vdop;
  if (s.has_velocity) {
    e.v_ne_mps = Eigen::Vector2d(s.speed_mps * std::cos(s.course_rad),
                                 s.speed_mps * std::sin(s.course_rad));
  }
  if (s.has_sigma) e.sigma_r_n_m = Eigen::Vector3d(s.sigma_lat_m, s.sigma_lon_m, s.sigma_alt_m);
  if (nmea_cycle_.complete(static_cast<int>(s.type))) close_nmea(out);
}

void EpochAssembler::close_nmea(EpochSink& out) {
  NmeaOpen& o = nmea_;
  if (!o.has_tod) return;
  o.has_tod = false;  // handed on (or dropped) once
  if (!o.has_position) {
    ++counters_.no_position;
    return;
  }
  std::int64_t day;
  if (o.has_date) {
    day = o.day;
  } else if (has_day_) {
    day = last_day_ + (o.tod_ms < last_tod_ms_ ? 1 : 0);
  } else {
    ++counters_.no_time;
    return;
  }
  has_day_ = true;
  last_day_ = day;
  last_tod_ms_ = o.tod_ms;
  o.e.protocol = GpsProtocol::Nmea;
  o.e.leap_s = leap_s_;
  o.e.gps_ns = utc_to_gps_ns(day, o.tod_ms, leap_s_);
  hand_on(o.e, out);
}

void EpochAssembler::add(const UbxNavPvt& m, std::int64_t t_rx_ns, EpochSink& out) {
  binary_seen();
  const std::int64_t tow_ns = static_cast<std::int64_t>(m.itow_ms) * 1000000;
  int week;
  if (m.valid_date && m.valid_time) {
    // The UTC fields and iTOW describe the same instant: their difference is
    // the week (to within half a week) and, when fully resolved, the leap seconds.
    const std::int64_t tod_ms = ((m.hour * 60LL + m.min) * 60 + m.sec) * 1000;
    const std::int64_t utc_ns =
        utc_to_gps_ns(days_from_civil(m.year, m.month, m.day), tod_ms, 0) + m.nano;
    const std::int64_t est = utc_ns + static_cast<std::int64_t>(leap_s_) * kNsPerS;
    week = static_cast<int>(std::llround(static_cast<double>(est - tow_ns) / kWeek_ns));
    if (m.fully_resolved) {
      leap_s_ = static_cast<int>(
          std::llround(1e-9 * static_cast<double>(gps_from_week_tow(week, tow_ns) - utc_ns)));
    }
  } else if (!week_for(m.itow_ms, week)) {
    ++counters_.no_time;
    return;
  }
  GpsEpoch e;
  e.protocol = GpsProtocol::Ubx;
  e.gps_ns = gps_from_week_tow(week, tow_ns);
  e.leap_s = leap_s_;
  e.t_rx_ns = t_rx_ns;
  e.lat_rad = m.lat_rad;
  e.lon_rad = m.lon_rad;
  e.h_m = m.h_m;
  e.alt_msl_m = m.h_msl_m;
  set_velocity(e, m.v_n_mps);
  e.fix = m.fix;
  e.num_sv = m.num_sv;
  e.pdop = m.pdop;
  e.sigma_r_n_m = ubx_sigma(m.h_acc_m, m.v_acc_m);
  e.sigma_v_mps = m.s_acc_mps;
  note_time(e.gps_ns);
  hand_on(e, out);
}

void EpochAssembler::add(const UbxNavSol& m, std::int64_t t_rx_ns, EpochSink& out) {
  binary_seen();
  switch (ubx_cycle_.begin(true, m.itow_ms, kUbxSolType)) {
    case CycleTracker::Begin::Merge: break;
    case CycleTracker::Begin::CloseAndNew: close_ubx(out); [[fallthrough]];
    case CycleTracker::Begin::New: ubx_ = UbxOpen{}; break;
    case CycleTracker::Begin::Ignore: ++counters_.late; return;
  }
  GpsEpoch& e = ubx_.e;
  ubx_.has_itow = true;
  ubx_.itow_ms = m.itow_ms;
  e.t_rx_ns = t_rx_ns;
  if (m.week_valid && m.tow_valid) {
    ubx_.has_time = true;
    e.gps_ns = gps_from_week_tow(m.week, m.itow_ms * 1000000LL + m.ftow_ns);
    note_time(e.gps_ns);
  }
  if (!ubx_.has_position) {
    set_position(e, m.r_e_m);
    e.sigma_r_n_m = Eigen::Vector3d::Constant(m.p_acc_m);  // pAcc: 3-D, taken per axis
  }
  ubx_.has_position = true;
  set_velocity(e, earth::C_n_e(e.lat_rad, e.lon_rad).transpose() * m.v_e_mps);
  e.sigma_v_mps = m.s_acc_mps;
  e.fix = m.fix;
  e.num_sv = m.num_sv;
  e.pdop = m.pdop;
  if (ubx_cycle_.complete(kUbxSolType)) close_ubx(out);
}

void EpochAssembler::add(const UbxNavPosllh& m, std::int64_t t_rx_ns, EpochSink& out) {
  binary_seen();
  switch (ubx_cycle_.begin(true, m.itow_ms, kUbxPosllhType)) {
    case CycleTracker::Begin::Merge: break;
    case CycleTracker::Begin::CloseAndNew: close_ubx(out); [[fallthrough]];
    case CycleTracker::Begin::New: ubx_ = UbxOpen{}; break;
    case CycleTracker::Begin::Ignore: ++counters_.late; return;
  }
  GpsEpoch& e = ubx_.e;
  if (!ubx_.has_itow) e.fix = GpsFix::Single;  // POSLLH carries no fix type; NAV-SOL may say
  ubx_.has_itow = true;
  ubx_.itow_ms = m.itow_ms;
  ubx_.has_position = true;
  e.t_rx_ns = t_rx_ns;
  e.lat_rad = m.lat_rad;
  e.lon_rad = m.lon_rad;
  e.h_m = m.h_m;
  e.alt_msl_m = m.h_msl_m;
  e.sigma_r_n_m = ubx_sigma(m.h_acc_m, m.v_acc_m);
  if (ubx_cycle_.complete(kUbxPosllhType)) close_ubx(out);
}

void EpochAssembler::close_ubx(EpochSink& out) {
  if (!ubx_.has_itow) return;
  ubx_.has_itow = false;  // handed on (or dropped) once
  if (!ubx_.has_time) {
    int week = 0;
    if (!week_for(ubx_.itow_ms, week)) {
      ++counters_.no_time;
      return;
    }
    ubx_.e.gps_ns = gps_from_week_tow(week, ubx_.itow_ms * 1000000LL);
  }
  ubx_.e.protocol = GpsProtocol::Ubx;
  ubx_.e.leap_s = leap_s_;
  note_time(ubx_.e.gps_ns);
  hand_on(ubx_.e, out);
}

void EpochAssembler::add(const NovatelBestxyz& m, std::int64_t t_rx_ns, EpochSink& out) {
  binary_seen();
  if (!m.header.time_valid()) {
    ++counters_.no_time;
    return;
  }
  GpsEpoch e;
  e.protocol = GpsProtocol::Novatel;
  e.gps_ns = gps_from_week_tow(m.header.week, m.header.ms * 1000000LL);
  e.leap_s = leap_s_;
  e.t_rx_ns = t_rx_ns;
  set_position(e, m.r_e_m);
  const Eigen::Matrix3d C_e_n = earth::C_n_e(e.lat_rad, e.lon_rad).transpose();
  // Only the variances are published: the rotated covariance's diagonal.
  const Eigen::Matrix3d P_n =
      C_e_n * m.sigma_r_e_m.array().square().matrix().asDiagonal() * C_e_n.transpose();
  e.sigma_r_n_m = P_n.diagonal().cwiseSqrt();
  if (m.velocity_valid) {
    set_velocity(e, C_e_n * m.v_e_mps);
    e.sigma_v_mps = std::sqrt(m.sigma_v_e_mps.squaredNorm() / 3.0);
  }
  e.fix = m.fix;
  e.num_sv = m.num_sv_used;
  note_time(e.gps_ns);
  hand_on(e, out);
}

void EpochAssembler::flush(EpochSink& out) {
  close_nmea(out);
  close_ubx(out);
}

}  // namespace navd::drv::gps
