// NMEA epochs: merging a cycle's sentences, and dating them (docs/gps.md).
#include <cmath>

#include "drivers/gps/gps_assembler.h"
#include "drivers/gps/gps_time.h"

namespace navd::drv::gps {
namespace {

constexpr std::int64_t kDay_ms = 86400000, kHalfDay_ms = kDay_ms / 2;

bool primary(NmeaType t) { return t == NmeaType::Gga || t == NmeaType::Gns; }

}  // namespace

void EpochAssembler::add(const NmeaSentence& s, std::int64_t t_rx_ns, EpochSink& out) {
  const CycleTracker::Begin b = nmea_cycle_.begin(s.has_tod, s.tod_ms, static_cast<int>(s.type));
  if (b.slot == CycleTracker::Slot::Late) {
    ++counters_.late;
    if (s.has_date) {
      nmea_date(days_from_civil(s.date.year, s.date.month, s.date.day), s.tod_ms, out);
    }
    return;
  }
  if (b.close_previous) close_nmea(nmea_prev_, out);
  if (b.close_open) close_nmea(nmea_, out);
  if (b.shift) nmea_prev_ = nmea_;
  if (b.open_new) nmea_ = NmeaOpen{};
  merge_nmea(s, t_rx_ns, b.slot == CycleTracker::Slot::Previous ? nmea_prev_ : nmea_);
  const CycleTracker::Complete c = nmea_cycle_.complete();
  if (c.previous) close_nmea(nmea_prev_, out);
  if (c.open) close_nmea(nmea_, out);
}

void EpochAssembler::merge_nmea(const NmeaSentence& s, std::int64_t t_rx_ns, NmeaOpen& o) {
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
  const bool gga = primary(s.type);
  if (s.has_position && (gga || !o.has_position)) {
    o.has_position = true;
    e.lat_rad = s.lat_rad;
    e.lon_rad = s.lon_rad;
  }
  // GGA's (or GNS's) quality is the most detailed; then RMC's or GLL's status
  // and mode, then GSA's fix type.
  if (s.fix_valid && (gga || !o.fix_from_gga)) {
    if (gga || s.type == NmeaType::Rmc || s.type == NmeaType::Gll || e.fix == GpsFix::None) {
      e.fix = s.fix;
    }
    o.fix_from_gga = o.fix_from_gga || gga;
  }
  if (gga && s.has_alt) {
    e.alt_msl_m = s.alt_msl_m;
    if (s.has_geoid_sep) {
      e.h_m = s.alt_msl_m + s.geoid_sep_m;
    } else {
      e.h_m.reset();  // an altitude above the geoid is not a height above the ellipsoid
    }
  }
  if (gga && s.num_sv >= 0) e.num_sv = s.num_sv;
  if (s.hdop >= 0.0 && (gga || !e.hdop)) e.hdop = s.hdop;
  if (s.pdop >= 0.0) e.pdop = s.pdop;
  if (s.vdop >= 0.0) e.vdop = s.vdop;
  if (s.has_velocity) {
    e.set_velocity_ne(Eigen::Vector2d(s.speed_mps * std::cos(s.course_rad),
                                   s.speed_mps * std::sin(s.course_rad)));
  } else if (s.has_speed && !e.v_ne_mps) {
    e.speed_mps = s.speed_mps;
  }
  if (s.has_sigma) e.sigma_r_n_m = Eigen::Vector3d(s.sigma_lat_m, s.sigma_lon_m, s.sigma_alt_m);
}

void EpochAssembler::close_nmea(NmeaOpen& o, EpochSink& out) {
  if (!o.has_tod) return;
  o.has_tod = false;  // handed on (or dropped) once
  if (beside_binary(o.tod_ms)) return;
  if (o.has_date) nmea_date(o.day, o.tod_ms, out);
  if (!o.has_position) {
    ++counters_.no_position;
    return;
  }
  o.e.protocol = GpsProtocol::Nmea;
  std::int64_t day;
  if (o.has_date) {
    hand_on_nmea(o.e, o.day, o.tod_ms, out);
  } else if (carried_day(o.tod_ms, day)) {
    hand_on_nmea(o.e, day, o.tod_ms, out);
  } else {
    hold(o);
  }
}

// A date for the instant tod_ms: the held epochs, all within half a day of
// it, are dated from it (the day before or after where the step crosses
// midnight) and handed on.
void EpochAssembler::nmea_date(std::int64_t day, std::int64_t tod_ms, EpochSink& out) {
  for (const Held& h : held_) {
    std::int64_t step = (h.tod_ms - tod_ms) % kDay_ms;
    if (step >= kHalfDay_ms) step -= kDay_ms;
    if (step < -kHalfDay_ms) step += kDay_ms;
    const std::int64_t ms = day * kDay_ms + tod_ms + step;
    const std::int64_t h_day = ms >= 0 ? ms / kDay_ms : (ms - kDay_ms + 1) / kDay_ms;
    ++counters_.held;
    hand_on_nmea(h.e, h_day, ms - h_day * kDay_ms, out);
  }
  if (held_.empty()) {
    has_day_ = true;
    last_day_ = day;
    last_tod_ms_ = tod_ms;
  }
  held_.clear();
}

// The last date carries while time runs forward by less than half a day,
// across midnight too. A step back (a 52-minute one is no midnight) is
// another stream, whose date is unknown.
bool EpochAssembler::carried_day(std::int64_t tod_ms, std::int64_t& day) {
  if (!has_day_) return false;
  const std::int64_t step = tod_ms - last_tod_ms_;
  if (step >= 0 && step < kHalfDay_ms) {
    day = last_day_;
  } else if (step <= -kHalfDay_ms) {
    day = last_day_ + 1;
  } else {
    has_day_ = false;
    return false;
  }
  return true;
}

void EpochAssembler::hold(const NmeaOpen& o) {
  if (!held_.empty()) {
    const std::int64_t step = o.tod_ms - held_.back().tod_ms;
    if (step < 0 && step > -kHalfDay_ms) {  // another stream: the held ones never get its date
      counters_.no_time += held_.size();
      held_.clear();
    }
  }
  if (held_.size() == kMaxHeld) {
    held_.erase(held_.begin());
    ++counters_.no_time;
  }
  held_.push_back(Held{o.e, o.tod_ms});
}

void EpochAssembler::hand_on_nmea(GpsEpoch e, std::int64_t day, std::int64_t tod_ms,
                                  EpochSink& out) {
  // 23:59:60 is the leap count's last second (utc_to_gps_ns runs on through
  // it); the next day starts with one more.
  if (tod_ms >= kDay_ms) leap_day_ = day + 1;
  if (day >= leap_day_) {
    leap_day_ = INT64_MAX;
    ++leap_s_;
    ++counters_.leap_changes;
  }
  e.leap_s = leap_s_;
  e.gps_ns = utc_to_gps_ns(day, tod_ms, leap_s_);
  has_day_ = true;
  last_day_ = day;
  last_tod_ms_ = tod_ms;
  hand_on(e, out);
}

}  // namespace navd::drv::gps
