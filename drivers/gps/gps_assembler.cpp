// The assembler's shared state: handing on, GPS time for messages without a
// week, NMEA beside binary messages, and NovAtel's whole-epoch log.
#include "drivers/gps/gps_assembler.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "drivers/gps/gps_time.h"
#include "geodesy/wgs84.h"

namespace navd::drv::gps {
namespace {

constexpr std::int64_t kWeek_ns = kSecondsPerWeek * kNsPerS;
constexpr std::int64_t kDay_ms = 86400000;
// A binary epoch this close to the open NMEA one is the same instant printed twice.
constexpr std::int64_t kSameInstant_ms = 500;
constexpr std::int64_t kMaxBinaryStep_ms = 10000;

// The signed step from b to a, times of day, taken the short way round midnight.
std::int64_t tod_step(std::int64_t a_ms, std::int64_t b_ms) {
  std::int64_t d = (a_ms - b_ms) % kDay_ms;
  if (d > kDay_ms / 2) d -= kDay_ms;
  if (d <= -kDay_ms / 2) d += kDay_ms;
  return d;
}

}  // namespace

EpochAssembler::EpochAssembler(int leap_s, bool nmea_beside_binary)
    : leap_s_(leap_s), nmea_beside_binary_(nmea_beside_binary) {
  held_.reserve(kMaxHeld);
}

void EpochAssembler::hand_on(const GpsEpoch& e, EpochSink& out) {
  ++counters_.epochs;
  out.epoch(e);
}

// A receiver switched from NMEA to binary output keeps its last NMEA epoch;
// one printing both loses the NMEA copy of the instant.
void EpochAssembler::binary_seen(std::int64_t tow_ms, EpochSink& out) {
  if (nmea_beside_binary_) return;
  const std::int64_t tod_ms = ((tow_ms - leap_s_ * 1000LL) % kDay_ms + kDay_ms) % kDay_ms;
  for (NmeaOpen* o : {&nmea_prev_, &nmea_}) {
    if (!nmea_live_ || !o->has_tod) continue;
    if (std::abs(tod_step(tod_ms, o->tod_ms)) < kSameInstant_ms) {
      o->has_tod = false;
      ++counters_.nmea_ignored;
    } else {
      close_nmea(*o, out);
    }
  }
  const std::int64_t step = tod_step(tod_ms, binary_tod_ms_);
  if (binary_seen_ && step > 0 && step < kMaxBinaryStep_ms) binary_step_ms_ = step;
  binary_seen_ = true;
  binary_tod_ms_ = tod_ms;
  nmea_live_ = false;
}

bool EpochAssembler::beside_binary(std::int64_t tod_ms) {
  if (!binary_seen_ || nmea_beside_binary_) return false;
  nmea_live_ = tod_step(tod_ms, binary_tod_ms_) > binary_step_ms_ * 3 / 2;
  if (!nmea_live_) ++counters_.nmea_ignored;
  return !nmea_live_;
}

void EpochAssembler::note_time(std::int64_t gps_ns) {
  has_gps_time_ = true;
  last_gps_ns_ = gps_ns;
}

// The receiver's leap count; a change after it first gave one is a leap second.
void EpochAssembler::set_leap(int leap_s) {
  if (leap_from_receiver_ && leap_s != leap_s_) ++counters_.leap_changes;
  leap_from_receiver_ = true;
  leap_s_ = leap_s;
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

void EpochAssembler::add(const NovatelBestxyz& m, std::int64_t t_rx_ns, EpochSink& out) {
  binary_seen(m.header.ms, out);
  if (!m.header.time_valid()) {
    ++counters_.no_time;
    return;
  }
  GpsEpoch e;
  e.protocol = GpsProtocol::Novatel;
  e.gps_ns = gps_from_week_tow(m.header.week, m.header.ms * 1000000LL);
  e.leap_s = leap_s_;
  e.t_rx_ns = t_rx_ns;
  const Geodetic g = earth::ecef_to_geodetic(m.r_e_m);
  e.lat_rad = g.lat_rad;
  e.lon_rad = g.lon_rad;
  e.h_m = g.h_m;
  const Eigen::Matrix3d C_e_n = earth::C_n_e(e.lat_rad, e.lon_rad).transpose();
  // Only the variances are published: the rotated covariance's diagonal.
  const Eigen::Matrix3d P_n =
      C_e_n * m.sigma_r_e_m.array().square().matrix().asDiagonal() * C_e_n.transpose();
  e.sigma_r_n_m = P_n.diagonal().cwiseSqrt();
  if (m.velocity_valid) {
    e.set_velocity_n(C_e_n * m.v_e_mps);
    e.sigma_v_mps = std::sqrt(m.sigma_v_e_mps.squaredNorm() / 3.0);
  }
  e.fix = m.fix;
  e.num_sv = m.num_sv_used;
  note_time(e.gps_ns);
  hand_on(e, out);
}

void EpochAssembler::flush(EpochSink& out) {
  close_nmea(nmea_prev_, out);
  close_nmea(nmea_, out);
  close_ubx(ubx_prev_, out);
  close_ubx(ubx_, out);
  counters_.no_time += held_.size();
  held_.clear();
}

}  // namespace navd::drv::gps
