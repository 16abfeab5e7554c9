// One driver thread per configured sensor: it opens the device, retrying on
// the transports' backoff while it is missing (reported once per outage, so
// a sensor that is not there never stops the others), then steps it until
// asked to stop. What the filter thread reports about it is kept in atomics.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "daemon/device.h"

namespace navd::daemon {

struct SensorHealth {
  std::atomic<bool> stale{true};
  std::atomic<std::uint64_t> reconnects{0};
  std::atomic<std::uint64_t> open_failures{0};
  std::atomic<std::uint64_t> decode_errors{0};
};

class SensorThread {
 public:
  explicit SensorThread(std::unique_ptr<Device> device);
  ~SensorThread();
  SensorThread(const SensorThread&) = delete;
  SensorThread& operator=(const SensorThread&) = delete;

  void start();
  /// Asks the thread to stop and waits for it (at most one step, ~100 ms).
  void stop();
  const SensorHealth& health() const { return health_; }
  const Device& device() const { return *device_; }

 private:
  void run();
  void open_with_backoff();

  std::unique_ptr<Device> device_;
  SensorHealth health_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace navd::daemon
