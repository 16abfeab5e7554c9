// GPS time and UTC as integers: nanoseconds since the GPS epoch
// (1980-01-06 00:00:00, GPS time scale), civil dates as days since
// 1970-01-01. UTC = GPS - leap seconds (IS-GPS-200, 20.3.3.5.2.4); the
// leap-second count comes from the receiver where it gives one, else from the
// config.
#pragma once

#include <cstdint>

#include "core/time.h"

namespace navd::drv::gps {

constexpr std::int64_t kSecondsPerWeek = 604800;
/// The GPS epoch on the Unix time line (s): 1980-01-06 is day 3657.
constexpr std::int64_t kGpsEpochUnix_s = 315964800;

/// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant,
/// "chrono-Compatible Low-Level Date Algorithms", days_from_civil).
std::int64_t days_from_civil(int year, int month, int day);

struct CivilDate {
  int year = 1970, month = 1, day = 1;
};
/// Whether a receiver's calendar date can be timed: month 1..12, day 1..31,
/// year 1980 (the GPS epoch) to 2200 (ns since the GPS epoch in an int64
/// end in 2272). Dates outside are damage, not time.
inline bool gps_era_date(int year, int month, int day) {
  return year >= 1980 && year <= 2200 && month >= 1 && month <= 12 && day >= 1 && day <= 31;
}

/// Inverse of days_from_civil.
CivilDate civil_from_days(std::int64_t days);

/// GPS ns of a UTC instant given as a date and a time of day (ms).
std::int64_t utc_to_gps_ns(std::int64_t utc_day, std::int64_t utc_tod_ms, int leap_s);

/// Unix time (ns, UTC) of a GPS instant.
std::int64_t gps_ns_to_unix_ns(std::int64_t gps_ns, int leap_s);

inline int gps_week(std::int64_t gps_ns) {
  return static_cast<int>(gps_ns / (kSecondsPerWeek * kNsPerS));
}
inline std::int64_t gps_tow_ns(std::int64_t gps_ns) {
  return gps_ns % (kSecondsPerWeek * kNsPerS);
}
inline std::int64_t gps_from_week_tow(int week, std::int64_t tow_ns) {
  return static_cast<std::int64_t>(week) * kSecondsPerWeek * kNsPerS + tow_ns;
}

/// The civil date and the millisecond of the day (rounded down) of a Unix time.
struct UtcParts {
  CivilDate date;
  int ms_of_day = 0;
};
UtcParts utc_parts(std::int64_t unix_ns);

/// Writes "YYYY-MM-DDThh:mm:ss.sssZ" (millisecond resolution, rounded down)
/// of a Unix time into buf (at least 25 bytes); returns the length.
int format_iso8601(std::int64_t unix_ns, char* buf);

}  // namespace navd::drv::gps
