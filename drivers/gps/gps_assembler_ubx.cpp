// UBX epochs: the messages of one iTOW merged, the better message's fields
// winning (NAV-PVT over HNR-PVT over NAV-POSLLH over NAV-SOL), and their GPS
// week and leap seconds (docs/gps.md).
#include <cmath>

#include "drivers/gps/gps_assembler.h"
#include "drivers/gps/gps_time.h"
#include "geodesy/wgs84.h"

namespace navd::drv::gps {
namespace {

constexpr std::int64_t kWeek_ns = kSecondsPerWeek * kNsPerS;
enum UbxType : int { kPvtType, kHnrType, kSolType, kPosllhType, kTimegpsType, kTimeutcType };

// u-blox hAcc is a horizontal (2-D) accuracy: split evenly over north and east.
Eigen::Vector3d ubx_sigma(double h_acc_m, double v_acc_m) {
  return {h_acc_m / std::sqrt(2.0), h_acc_m / std::sqrt(2.0), v_acc_m};
}

std::int64_t utc_ns(const UbxUtc& u) {
  const std::int64_t tod_ms = ((u.hour * 60LL + u.min) * 60 + u.sec) * 1000;
  return utc_to_gps_ns(days_from_civil(u.year, u.month, u.day), tod_ms, 0) + u.nano;
}

// Whether the field group from `have` should be replaced by one from `offer`
// (and records it).
template <class Source>
bool better(Source& have, Source offer) {
  if (offer < have) return false;
  have = offer;
  return true;
}

}  // namespace

// The UTC fields and iTOW describe the same instant: their difference is the
// week (to within half a week) and, when fully resolved, the leap seconds.
bool EpochAssembler::utc_week(std::uint32_t itow_ms, const UbxUtc& u, int& week) {
  if (!u.valid_date || !u.valid_time || !gps_era_date(u.year, u.month, u.day)) return false;
  const std::int64_t tow_ns = static_cast<std::int64_t>(itow_ms) * 1000000;
  const std::int64_t utc = utc_ns(u);
  const std::int64_t est = utc + static_cast<std::int64_t>(leap_s_) * kNsPerS;
  week = static_cast<int>(std::llround(static_cast<double>(est - tow_ns) / kWeek_ns));
  if (u.fully_resolved) {
    set_leap(static_cast<int>(std::llround(1e-9 * static_cast<double>(gps_from_week_tow(week, tow_ns) - utc))));
  }
  return true;
}

EpochAssembler::UbxOpen* EpochAssembler::ubx_begin(std::uint32_t itow_ms, int type,
                                                   std::int64_t t_rx_ns, EpochSink& out) {
  const CycleTracker::Begin b = ubx_cycle_.begin(true, itow_ms, type);
  if (b.slot == CycleTracker::Slot::Late) {
    ++counters_.late;
    return nullptr;
  }
  if (b.close_previous) close_ubx(ubx_prev_, out);
  if (b.close_open) close_ubx(ubx_, out);
  if (b.shift) ubx_prev_ = ubx_;
  if (b.open_new) ubx_ = UbxOpen{};
  UbxOpen& o = b.slot == CycleTracker::Slot::Previous ? ubx_prev_ : ubx_;
  o.has_itow = true;
  o.itow_ms = itow_ms;
  o.e.t_rx_ns = t_rx_ns;
  return &o;
}

void EpochAssembler::ubx_end(EpochSink& out, bool whole) {
  const CycleTracker::Complete c = ubx_cycle_.complete(whole);
  if (c.previous) close_ubx(ubx_prev_, out);
  if (c.open) close_ubx(ubx_, out);
}

// A navigation message with UTC fields (NAV-PVT, HNR-PVT) opens or joins its epoch.
EpochAssembler::UbxOpen* EpochAssembler::ubx_begin_utc(std::uint32_t itow_ms, const UbxUtc& utc,
                                                       int type, std::int64_t t_rx_ns,
                                                       EpochSink& out) {
  binary_seen(itow_ms, out);
  int week = 0;
  const bool timed = utc_week(itow_ms, utc, week);
  UbxOpen* o = ubx_begin(itow_ms, type, t_rx_ns, out);
  if (o && timed && !o->has_time) {
    o->has_time = true;
    o->e.gps_ns = gps_from_week_tow(week, itow_ms * 1000000LL);
  }
  return o;
}

void EpochAssembler::add(const UbxNavPvt& m, std::int64_t t_rx_ns, EpochSink& out) {
  UbxOpen* o = ubx_begin_utc(m.itow_ms, m.utc, kPvtType, t_rx_ns, out);
  if (!o) return;
  GpsEpoch& e = o->e;
  o->position = o->velocity = o->fix = UbxSource::Pvt;
  e.lat_rad = m.lat_rad;
  e.lon_rad = m.lon_rad;
  e.h_m = m.h_m;
  e.alt_msl_m = m.h_msl_m;
  e.sigma_r_n_m = ubx_sigma(m.h_acc_m, m.v_acc_m);
  e.set_velocity_n(m.v_n_mps);
  e.sigma_v_mps = m.s_acc_mps;
  e.fix = m.fix;
  e.num_sv = m.num_sv;
  e.pdop = m.pdop;
  ubx_end(out, true);
}

void EpochAssembler::add(const UbxHnrPvt& m, std::int64_t t_rx_ns, EpochSink& out) {
  UbxOpen* o = ubx_begin_utc(m.itow_ms, m.utc, kHnrType, t_rx_ns, out);
  if (!o) return;
  GpsEpoch& e = o->e;
  if (better(o->position, UbxSource::Hnr)) {
    e.lat_rad = m.lat_rad;
    e.lon_rad = m.lon_rad;
    e.h_m = m.h_m;
    e.alt_msl_m = m.h_msl_m;
    e.sigma_r_n_m = ubx_sigma(m.h_acc_m, m.v_acc_m);
  }
  // The ground speed along the heading of motion; the vertical is not given.
  if (better(o->velocity, UbxSource::Hnr)) {
    e.set_velocity_ne(Eigen::Vector2d(m.ground_speed_mps * std::cos(m.head_mot_rad),
                                   m.ground_speed_mps * std::sin(m.head_mot_rad)));
    e.v_d_mps.reset();
    e.sigma_v_mps = m.s_acc_mps;
  }
  if (better(o->fix, UbxSource::Hnr)) e.fix = m.fix;
  ubx_end(out, true);
}

void EpochAssembler::add(const UbxNavSol& m, std::int64_t t_rx_ns, EpochSink& out) {
  binary_seen(m.itow_ms, out);
  UbxOpen* o = ubx_begin(m.itow_ms, kSolType, t_rx_ns, out);
  if (!o) return;
  GpsEpoch& e = o->e;
  if (m.week_valid && m.tow_valid && !o->has_time) {
    o->has_time = true;
    e.gps_ns = gps_from_week_tow(m.week, m.itow_ms * 1000000LL + m.ftow_ns);
  }
  if (better(o->position, UbxSource::Sol)) {
    const Geodetic g = earth::ecef_to_geodetic(m.r_e_m);
    e.lat_rad = g.lat_rad;
    e.lon_rad = g.lon_rad;
    e.h_m = g.h_m;
    e.sigma_r_n_m = Eigen::Vector3d::Constant(m.p_acc_m);  // pAcc: 3-D, taken per axis
  }
  if (better(o->velocity, UbxSource::Sol)) {
    e.set_velocity_n(Eigen::Vector3d(earth::C_n_e(e.lat_rad, e.lon_rad).transpose() * m.v_e_mps));
    e.sigma_v_mps = m.s_acc_mps;
  }
  if (better(o->fix, UbxSource::Sol)) e.fix = m.fix;
  if (!e.num_sv) e.num_sv = m.num_sv;
  if (!e.pdop) e.pdop = m.pdop;
  ubx_end(out);
}

void EpochAssembler::add(const UbxNavPosllh& m, std::int64_t t_rx_ns, EpochSink& out) {
  binary_seen(m.itow_ms, out);
  UbxOpen* o = ubx_begin(m.itow_ms, kPosllhType, t_rx_ns, out);
  if (!o) return;
  GpsEpoch& e = o->e;
  if (better(o->position, UbxSource::Posllh)) {
    e.lat_rad = m.lat_rad;
    e.lon_rad = m.lon_rad;
    e.h_m = m.h_m;
    e.sigma_r_n_m = ubx_sigma(m.h_acc_m, m.v_acc_m);
  }
  if (!e.alt_msl_m) e.alt_msl_m = m.h_msl_m;
  ubx_end(out);
}

// Time messages are taken even when late: the week and the leap seconds are
// the receiver's state, not only the epoch's.
void EpochAssembler::add(const UbxNavTimegps& m, std::int64_t t_rx_ns, EpochSink& out) {
  if (m.leap_valid) set_leap(m.leap_s);
  const bool timed = m.week_valid && m.tow_valid;
  time_message(m.itow_ms, kTimegpsType, timed,
               gps_from_week_tow(m.week, m.itow_ms * 1000000LL + m.ftow_ns), t_rx_ns, out);
}

void EpochAssembler::add(const UbxNavTimeutc& m, std::int64_t t_rx_ns, EpochSink& out) {
  int week = 0;
  const bool timed = utc_week(m.itow_ms, m.utc, week);
  time_message(m.itow_ms, kTimeutcType, timed, gps_from_week_tow(week, m.itow_ms * 1000000LL),
               t_rx_ns, out);
}

void EpochAssembler::time_message(std::uint32_t itow_ms, int type, bool timed,
                                  std::int64_t gps_ns, std::int64_t t_rx_ns, EpochSink& out) {
  if (timed) note_time(gps_ns);
  UbxOpen* o = ubx_begin(itow_ms, type, t_rx_ns, out);
  if (!o) return;
  if (timed && !o->has_time) {
    o->has_time = true;
    o->e.gps_ns = gps_ns;
  }
  ubx_end(out);
}

void EpochAssembler::close_ubx(UbxOpen& o, EpochSink& out) {
  if (!o.has_itow) return;
  o.has_itow = false;  // handed on (or dropped) once
  if (o.position == UbxSource::None) return;  // time messages only
  GpsEpoch& e = o.e;
  int week = 0;
  if (!o.has_time) {
    if (!week_for(o.itow_ms, week)) {
      ++counters_.no_time;
      return;
    }
    e.gps_ns = gps_from_week_tow(week, o.itow_ms * 1000000LL);
  }
  if (o.fix == UbxSource::None) e.fix = GpsFix::Single;  // POSLLH alone carries no fix type
  e.protocol = GpsProtocol::Ubx;
  e.leap_s = leap_s_;
  note_time(e.gps_ns);
  hand_on(e, out);
}

}  // namespace navd::drv::gps
