// The reopen schedule of a lost device, shared by every transport: a loss is
// counted and schedules the first attempt one backoff delay later; each
// failed attempt schedules the next with a longer delay; the first good read
// after a reopen resets the delay (a device that opens and fails at once
// keeps backing off). Waiting happens in the caller's thread, bounded by the
// poll step's timeout.
#pragma once

#include <cstdint>

#include "drivers/transport/backoff.h"
#include "drivers/transport/clock.h"
#include "drivers/transport/stream_health.h"

namespace navd::drv {

class Reconnector {
 public:
  Reconnector(const BackoffConfig& cfg, StreamHealth& health) : backoff_(cfg), health_(health) {}

  /// The device went away at now_ns: counted as a disconnect, stream stale.
  void lost(std::int64_t now_ns);
  bool down() const { return down_; }
  /// Back to "up" without counting (an explicit open or close by the caller).
  void clear() { down_ = false; }
  /// CLOCK_MONOTONIC time of the next reopen attempt (meaningful while down()).
  std::int64_t next_attempt_ns() const { return next_attempt_ns_; }
  /// The delay the next failed attempt will schedule.
  std::int64_t next_delay_ns() const { return backoff_.peek(); }
  /// A good read: the next loss starts from the initial delay again.
  void delivered() { if (!down_) backoff_.reset(); }

  /// While down: sleeps until the attempt is due or timeout_ns has passed;
  /// when due, calls try_open() (true on success) and counts the outcome.
  /// Returns true when the device is up.
  template <class TryOpen>
  bool ensure_up(std::int64_t timeout_ns, TryOpen&& try_open) {
    if (!down_) return true;
    if (!wait_due(timeout_ns)) return false;
    attempted(try_open(), monotonic_ns());
    return !down_;
  }

 private:
  bool wait_due(std::int64_t timeout_ns) const;
  void attempted(bool ok, std::int64_t now_ns);

  Backoff backoff_;
  StreamHealth& health_;
  bool down_ = false;
  std::int64_t next_attempt_ns_ = 0;
};

}  // namespace navd::drv
