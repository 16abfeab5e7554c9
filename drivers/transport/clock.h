// The clocks the transports stamp records with. Every RawRecord time is on
// CLOCK_MONOTONIC (never stepped by NTP); kernel timestamps that come on
// CLOCK_REALTIME (SocketCAN, GPIO line events before Linux 5.7) are moved to
// it by the offset between the two clocks sampled at the read.
#pragma once

#include <time.h>

#include <cstdint>

namespace navd::drv {

inline std::int64_t timespec_to_ns(const timespec& ts) {
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

inline timespec ns_to_timespec(std::int64_t t_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(t_ns % 1'000'000'000);
  return ts;
}

inline std::int64_t clock_ns(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return timespec_to_ns(ts);
}

inline std::int64_t monotonic_ns() { return clock_ns(CLOCK_MONOTONIC); }

/// CLOCK_REALTIME - CLOCK_MONOTONIC now: subtract it from a realtime stamp to
/// get the monotonic time of the same instant (exact unless the realtime
/// clock was stepped between the stamp and this call).
inline std::int64_t realtime_minus_monotonic_ns() {
  const std::int64_t m0 = monotonic_ns();
  const std::int64_t r = clock_ns(CLOCK_REALTIME);
  const std::int64_t m1 = monotonic_ns();
  return r - (m0 + (m1 - m0) / 2);
}

}  // namespace navd::drv
