#include "drivers/gps/gps_time.h"

#include <cstdio>

namespace navd::drv::gps {

std::int64_t days_from_civil(int year, int month, int day) {
  const int y = year - (month <= 2 ? 1 : 0);
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return static_cast<std::int64_t>(era) * 146097 + doe - 719468;
}

CivilDate civil_from_days(std::int64_t days) {
  const std::int64_t z = days + 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  CivilDate d;
  d.day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  d.month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  d.year = static_cast<int>(yoe + era * 400 + (d.month <= 2 ? 1 : 0));
  return d;
}

std::int64_t utc_to_gps_ns(std::int64_t utc_day, std::int64_t utc_tod_ms, int leap_s) {
  const std::int64_t unix_s = utc_day * 86400 - kGpsEpochUnix_s + leap_s;
  return unix_s * kNsPerS + utc_tod_ms * 1000000;
}

std::int64_t gps_ns_to_unix_ns(std::int64_t gps_ns, int leap_s) {
  return gps_ns + (kGpsEpochUnix_s - leap_s) * kNsPerS;
}

UtcParts utc_parts(std::int64_t unix_ns) {
  std::int64_t day = unix_ns / (86400 * kNsPerS);
  std::int64_t rem = unix_ns - day * 86400 * kNsPerS;
  if (rem < 0) {
    rem += 86400 * kNsPerS;
    --day;
  }
  return {civil_from_days(day), static_cast<int>(rem / 1000000)};
}

int format_iso8601(std::int64_t unix_ns, char* buf) {
  const UtcParts u = utc_parts(unix_ns);
  const CivilDate& d = u.date;
  const int ms = u.ms_of_day;
  return std::snprintf(buf, 25, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", d.year, d.month, d.day,
                       ms / 3600000, ms / 60000 % 60, ms / 1000 % 60, ms % 1000);
}

}  // namespace navd::drv::gps
