// The NAV datagram: one navigation solution as a JSON object (docs/status.md).
// Where a field means what a field of gpsd's TPV or ATT object means it has
// gpsd's name and unit (gpsd_json(5)): mode, status, time, leapseconds, lat,
// lon, altHAE, ecefx/y/z, velN/E/D, speed, track, climb, epx/epy/epv, roll,
// pitch, heading. navd's own fields (navd_mode, the one-sigma sigma_*, GPS
// week and time of week) say their units in their names.
#pragma once

#include <cstddef>
#include <cstdint>

#include "filter/solution.h"

namespace navd::runtime {

/// The version of the NAV and STATUS schemas (docs/status.md); every
/// datagram carries it as "navd_schema".
constexpr int kNavdSchema = 2;

/// The two-sided 95 % quantile of a normal distribution: gpsd's ep* fields
/// are 95 % bounds per axis, navd's sigma_* one sigma.
constexpr double kSigmaTo95 = 1.959963984540054;

/// GPS time of a solution, when the receiver has given one.
struct GpsTime {
  bool valid = false;
  std::int64_t gps_ns = 0;  // since the GPS epoch, GPS time scale
  int leap_s = 18;          // GPS - UTC
};

class JsonWriter;
/// The members "time" (ISO 8601 UTC, ms, gpsd's), "leapseconds" (gpsd's),
/// "gps_week" and "gps_tow_s"; null without GPS time.
void write_gps_time(JsonWriter& w, const GpsTime& t);

/// gpsd's TPV "mode": 1 (no fix) while aligning, else 3 (3D).
int gpsd_mode(NavStatus s);
/// gpsd's TPV "status": 0 (unknown) while aligning, 6 (GNSS + dead reckoning)
/// when aided, 5 (dead reckoning only) when coasting or degraded.
int gpsd_status(NavStatus s);

/// Writes the NAV datagram of `s` into buf (capacity bytes, 1 KiB suffices);
/// returns its length, or 0 when it does not fit. `device` names the source
/// (gpsd's "device"). Position, velocity and attitude are null while
/// aligning; time is null without GPS time. Does not allocate.
std::size_t encode_nav(const Solution& s, const GpsTime& t, const char* device, char* buf,
                       std::size_t capacity);

/// Heading (yaw) of `s` in degrees, [0, 360).
double heading_deg(const Solution& s);
/// Course over ground in degrees from true north, [0, 360).
double track_deg(const Solution& s);

}  // namespace navd::runtime
