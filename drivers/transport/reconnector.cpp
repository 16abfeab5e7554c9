#include "drivers/transport/reconnector.h"

#include <cerrno>

namespace navd::drv {

void Reconnector::lost(std::int64_t now_ns) {
  health_.disconnected();
  down_ = true;
  next_attempt_ns_ = now_ns + backoff_.next();
}

bool Reconnector::wait_due(std::int64_t timeout_ns) const {
  const std::int64_t now = monotonic_ns();
  const std::int64_t until = now + (timeout_ns > 0 ? timeout_ns : 0);
  const std::int64_t wake = next_attempt_ns_ < until ? next_attempt_ns_ : until;
  if (wake > now) {
    const timespec ts = ns_to_timespec(wake);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }
  return monotonic_ns() >= next_attempt_ns_;
}

void Reconnector::attempted(bool ok, std::int64_t now_ns) {
  if (ok) {
    health_.reconnected();
    down_ = false;
  } else {
    health_.reconnect_failed();
    next_attempt_ns_ = now_ns + backoff_.next();
  }
}

}  // namespace navd::drv
