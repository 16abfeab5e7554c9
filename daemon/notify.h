// systemd's service notification (sd_notify(3)) for navd's Type=notify unit:
// READY=1 once the devices are open or being retried and the filter thread
// runs, STATUS= lines with the mode, WATCHDOG=1 from the filter thread's
// loop, STOPPING=1 on shutdown. Every call is a no-op when NOTIFY_SOCKET is
// unset (navd not started by systemd), so the daemon calls them
// unconditionally. The datagrams go out on one socket opened at
// construction, without blocking (MSG_DONTWAIT): sd_notify(3) opens a socket
// per call and blocks while the socket's queue is full, which would stall
// the filter thread whenever the reader lags; a ping that does not fit is
// lost and the next one is sent on time.
#pragma once

#include <cstdint>

#include "filter/solution.h"

namespace navd::daemon {

class Notifier {
 public:
  /// Reads NOTIFY_SOCKET and the watchdog settings (sd_watchdog_enabled(3):
  /// WATCHDOG_USEC, for this process when WATCHDOG_PID names it).
  Notifier();
  ~Notifier();
  Notifier(const Notifier&) = delete;
  Notifier& operator=(const Notifier&) = delete;

  /// Whether NOTIFY_SOCKET is set.
  bool enabled() const { return enabled_; }
  /// The watchdog timeout systemd enforces (WatchdogSec), 0 when none.
  /// Send watchdog() at least every half of it (sd_watchdog_enabled(3)).
  std::int64_t watchdog_timeout_ns() const { return watchdog_ns_; }

  /// Each returns true when the datagram went out, false when notification
  /// is off or the send failed (nothing to do about either: navd goes on).
  bool ready() const;
  bool watchdog() const;
  bool stopping() const;
  /// "STATUS=<text>" (truncated to 200 characters). Does not allocate.
  bool status(const char* text) const;
  /// "STATUS=navigation <mode>; <detail>" with the NavStatus name.
  bool status(NavStatus mode, const char* detail) const;

 private:
  bool send(const char* state) const;

  bool enabled_ = false;
  int fd_ = -1;
  std::int64_t watchdog_ns_ = 0;
};

}  // namespace navd::daemon
