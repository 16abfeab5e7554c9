#include "daemon/sensor_thread.h"

#include <algorithm>
#include <chrono>
#include <exception>

#include "daemon/log.h"
#include "drivers/transport/backoff.h"
#include "drivers/transport/clock.h"

namespace navd::daemon {

SensorThread::SensorThread(std::unique_ptr<Device> device) : device_(std::move(device)) {}

SensorThread::~SensorThread() { stop(); }

void SensorThread::start() { thread_ = std::thread([this] { run(); }); }

void SensorThread::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void SensorThread::open_with_backoff() {
  drv::Backoff backoff{drv::BackoffConfig{}};
  while (!stop_) {
    try {
      device_->open();
      log(Priority::Info, device_->name() + ": open");
      return;
    } catch (const std::exception& e) {
      if (health_.open_failures++ == 0)
        log(Priority::Warning, std::string(e.what()) + "; retrying, the other sensors go on");
    }
    // Sleep the delay in short slices, so that a stop request is seen.
    for (std::int64_t left = backoff.next(); left > 0 && !stop_; left -= 100'000'000)
      std::this_thread::sleep_for(std::chrono::nanoseconds(std::min<std::int64_t>(left, 100'000'000)));
  }
}

void SensorThread::run() {
  open_with_backoff();
  while (!stop_) {
    device_->step();
    health_.stale = device_->stale(drv::monotonic_ns());
    health_.reconnects = device_->reconnects();
    health_.decode_errors = device_->decode_errors();
  }
}

}  // namespace navd::daemon
