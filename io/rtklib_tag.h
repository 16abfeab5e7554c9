// RTKLIB's time-tag files (FILE.tag beside a stream log written by str2str or
// RTKNAVI with time tags on) and the mapping of a logger's own sample tick to
// GPS time through them.
//
// Layout (little-endian; RTKLIB src/stream.c, openfile/writefile):
//   bytes 0-59   text "TIMETAG RTKLIB EX ..." (NUL padded)
//   bytes 60-63  uint32 the logging host's millisecond tick at open
//   bytes 64-67  uint32 whole seconds of the start time, GPST counted as a
//                Unix time (RTKLIB's gtime_t.time)
//   bytes 68-75  double fraction of a second of the start time
//   then records: uint32 ms since the file was opened, uint32 the data file's
//   size in bytes when that chunk had been written.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace navd::io {

struct TimeTagRecord {
  std::uint32_t ms = 0;      // since the file was opened
  std::uint64_t offset = 0;  // bytes of the data file written by then
};

struct TimeTagFile {
  std::int64_t start_gps_ns = 0;  // since the GPS epoch 1980-01-06, GPS time scale
  std::vector<TimeTagRecord> records;  // in file order (ms and offset non-decreasing)

  /// Arrival time (GPS ns) of the data that ends at byte end_offset: the
  /// first chunk that had written it. Beyond the last record: the last one.
  std::int64_t arrival_gps_ns(std::uint64_t end_offset) const;
};

/// Reads a .tag file; throws FormatError naming the file and what is wrong
/// (short header, wrong magic, records out of order).
TimeTagFile read_time_tag(const std::string& path);

/// A linear map from a logger's sample tick to GPS time, t = t0 + scale (tick - tick0).
struct TickClock {
  double tick0 = 0.0;
  std::int64_t t0_gps_ns = 0;
  double scale_s_per_tick = 1e-3;
  /// Spread of the arrivals above the fitted line: median and maximum (s),
  /// the logger's buffering that the fit removed.
  double latency_median_s = 0.0, latency_max_s = 0.0;

  std::int64_t to_gps_ns(double tick) const;
};

/// Fits the tick clock to (tick, arrival) pairs: the rate by least squares
/// (the sample clock and the host's may differ by percent), the offset as the
/// lower envelope (a sample is written after it is taken, never before; the
/// earliest arrivals are the least delayed). Throws std::invalid_argument
/// with fewer than two distinct ticks.
TickClock fit_tick_clock(const std::vector<double>& ticks, const std::vector<std::int64_t>& arrival_gps_ns);

/// GPS ns since 1980-01-06 of a GPST calendar time counted like a Unix time
/// (seconds since 1970-01-01 in the GPS time scale, as RTKLIB keeps gtime_t).
std::int64_t gpst_unix_to_gps_ns(std::int64_t unix_s, double frac_s);

}  // namespace navd::io
