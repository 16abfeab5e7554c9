// The health of one stream as its transport sees it: when it last delivered,
// whether it has gone stale (silent longer than the configured limit, or
// lost: disconnect, bus-off), and what happened to it (counters).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "drivers/sample.h"

namespace navd::drv {

struct StreamCounters {
  std::uint64_t reads = 0;               // successful reads (records handed on)
  std::uint64_t bytes = 0;               // payload bytes in them
  std::uint64_t timeouts = 0;            // requests with no reply in time (Modbus)
  std::uint64_t exceptions = 0;          // Modbus exception replies
  std::uint64_t bad_replies = 0;         // replies that failed CRC or framing checks
  std::uint64_t disconnects = 0;         // the device went away (EOF, EIO, reset, bus-off)
  std::uint64_t reconnects = 0;          // successful reopens after a disconnect
  std::uint64_t reconnect_failures = 0;  // reopen attempts that failed
};

class StreamHealth {
 public:
  /// Throws std::invalid_argument unless stale_after_ns > 0.
  explicit StreamHealth(std::int64_t stale_after_ns);

  void data(std::int64_t t_ns, std::size_t bytes);
  void timeout() { ++c_.timeouts; }
  void exception() { ++c_.exceptions; }
  void bad_reply() { ++c_.bad_replies; }
  void disconnected() { ++c_.disconnects; lost_ = true; }
  void reconnected() { ++c_.reconnects; }
  void reconnect_failed() { ++c_.reconnect_failures; }
  /// Stale until the next good read, whatever the silence (bus-off, restart).
  void lost() { lost_ = true; }

  /// True before the first good read, after a loss until the next good read,
  /// and when the last good read is older than stale_after_ns at now_ns.
  bool stale(std::int64_t now_ns) const;
  std::optional<std::int64_t> last_good_ns() const { return last_good_ns_; }
  std::int64_t stale_after_ns() const { return stale_after_ns_; }
  const StreamCounters& counters() const { return c_; }
  void visit_counters(const CounterVisitor& v) const;

 private:
  std::int64_t stale_after_ns_;
  std::optional<std::int64_t> last_good_ns_;
  bool lost_ = false;
  StreamCounters c_;
};

}  // namespace navd::drv
