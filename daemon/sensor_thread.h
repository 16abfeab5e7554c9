// One driver thread per configured sensor: it opens the device, retrying on
// the transports' backoff while it is missing (reported once per outage, so
// a sensor that is not there never stops the others), then steps it until
// asked to stop. When the transport's health turns stale the thread tells
// the decoder (mark_stale), so that the next sample carries the flag. What
// the filter thread reports about it is kept in atomics, with the time the
// thread last came back from its device: a thread stuck inside a step
// cannot say it is stale itself, so the filter thread tells it from that
// time (stalled()).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "config/daemon_config.h"
#include "daemon/device.h"

namespace navd::daemon {

struct SensorHealth {
  std::atomic<bool> stale{true};
  std::atomic<std::uint64_t> reconnects{0};
  std::atomic<std::uint64_t> open_failures{0};
  std::atomic<std::uint64_t> decode_errors{0};  // decode_error_count() of its decoder
  /// CLOCK_MONOTONIC when the thread last returned from a step or an open
  /// attempt (0 before it runs).
  std::atomic<std::int64_t> alive_ns{0};
};

/// A step or a backoff slice returns within about 100 ms and an open attempt
/// within its transport's timeout: a driver thread away for longer than this
/// is stuck (a driver bug, a call that blocks despite its timeout).
constexpr std::int64_t kDriverStall_ns = 2'000'000'000;

/// Whether the driver thread of `h` has not come back for kDriverStall_ns at
/// now_ns (monotonic).
inline bool stalled(const SensorHealth& h, std::int64_t now_ns) {
  const std::int64_t alive = h.alive_ns.load(std::memory_order_relaxed);
  return alive != 0 && now_ns - alive > kDriverStall_ns;
}

/// The sum of a decoder's counters that count bytes, frames or packets it
/// could not decode (checksum, length, malformed, truncated, bad frames or
/// replies, unparsed packets, error frames).
std::uint64_t decode_error_count(const drv::Decoder& d);

class SensorThread {
 public:
  /// thread_name: up to 15 characters (navd-imu, navd-gps, navd-mag).
  SensorThread(std::unique_ptr<Device> device, std::string thread_name, ThreadSettings settings);
  ~SensorThread();
  SensorThread(const SensorThread&) = delete;
  SensorThread& operator=(const SensorThread&) = delete;

  /// Starts the thread and applies its real-time settings (refusals logged).
  void start();
  /// Asks the thread to stop and waits for it (at most one step, ~100 ms).
  void stop();
  const SensorHealth& health() const { return health_; }
  const Device& device() const { return *device_; }

 private:
  void run();
  void open_with_backoff();

  std::unique_ptr<Device> device_;
  const std::string thread_name_;
  const ThreadSettings settings_;
  SensorHealth health_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace navd::daemon
