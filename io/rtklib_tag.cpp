#include "io/rtklib_tag.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "io/read_report.h"

namespace navd::io {
namespace {
constexpr std::size_t kHeaderBytes = 76;  // 64-byte header, uint32 time, double sec
constexpr char kMagic[] = "TIMETAG RTKLIB";
// 1980-01-06 as a Unix-style count of seconds.
constexpr std::int64_t kGpsEpochUnix_s = 315964800;

template <class T>
T le(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // the files are little-endian, as is every host navd builds for
  return v;
}
}  // namespace

std::int64_t gpst_unix_to_gps_ns(std::int64_t unix_s, double frac_s) {
  return (unix_s - kGpsEpochUnix_s) * 1'000'000'000 + static_cast<std::int64_t>(std::llround(frac_s * 1e9));
}

std::int64_t TimeTagFile::arrival_gps_ns(std::uint64_t end_offset) const {
  auto it = std::lower_bound(records.begin(), records.end(), end_offset,
                             [](const TimeTagRecord& r, std::uint64_t off) { return r.offset < off; });
  if (it == records.end()) --it;
  return start_gps_ns + static_cast<std::int64_t>(it->ms) * 1'000'000;
}

TimeTagFile read_time_tag(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, "", "cannot open");
  const std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (b.size() < kHeaderBytes) throw FormatError(path, 0, "", "shorter than the 76-byte time-tag header");
  if (std::memcmp(b.data(), kMagic, sizeof kMagic - 1) != 0)
    throw FormatError(path, 0, "", "not an RTKLIB time-tag file (no \"TIMETAG RTKLIB\" at the start)");
  if ((b.size() - kHeaderBytes) % 8 != 0)
    throw FormatError(path, 0, "", "records are 8 bytes each: the file ends mid-record");
  TimeTagFile t;
  t.start_gps_ns = gpst_unix_to_gps_ns(le<std::uint32_t>(&b[64]), le<double>(&b[68]));
  for (std::size_t i = kHeaderBytes; i < b.size(); i += 8) {
    const TimeTagRecord r{le<std::uint32_t>(&b[i]), le<std::uint32_t>(&b[i + 4])};
    if (!t.records.empty() && (r.ms < t.records.back().ms || r.offset < t.records.back().offset))
      throw FormatError(path, 0, "", "record " + std::to_string((i - kHeaderBytes) / 8) +
                                         " goes back in time or in offset");
    t.records.push_back(r);
  }
  if (t.records.empty()) throw FormatError(path, 0, "", "no records");
  return t;
}

std::int64_t TickClock::to_gps_ns(double tick) const {
  return t0_gps_ns + static_cast<std::int64_t>(std::llround((tick - tick0) * scale_s_per_tick * 1e9));
}

TickClock fit_tick_clock(const std::vector<double>& ticks, const std::vector<std::int64_t>& arrival) {
  if (ticks.size() != arrival.size() || ticks.size() < 2 || ticks.front() == ticks.back())
    throw std::invalid_argument("tick clock: fewer than two distinct ticks to fit");
  TickClock c;
  c.tick0 = ticks.front();
  const std::int64_t a0 = arrival.front();
  // Relative to the first pair, in s and ticks: well conditioned sums.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(ticks.size());
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const double x = ticks[i] - c.tick0, y = 1e-9 * static_cast<double>(arrival[i] - a0);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  c.scale_s_per_tick = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::vector<double> late(ticks.size());
  for (std::size_t i = 0; i < ticks.size(); ++i)
    late[i] = 1e-9 * static_cast<double>(arrival[i] - a0) - c.scale_s_per_tick * (ticks[i] - c.tick0);
  const double low = *std::min_element(late.begin(), late.end());
  c.t0_gps_ns = a0 + static_cast<std::int64_t>(std::llround(low * 1e9));
  for (double& l : late) l -= low;
  c.latency_max_s = *std::max_element(late.begin(), late.end());
  std::nth_element(late.begin(), late.begin() + late.size() / 2, late.end());
  c.latency_median_s = late[late.size() / 2];
  return c;
}

}  // namespace navd::io
