#include "daemon/sensor_thread.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>

#include "daemon/log.h"
#include "daemon/realtime.h"
#include "drivers/transport/backoff.h"
#include "drivers/transport/clock.h"

namespace navd::daemon {
namespace {

// The decoders' counter names (docs/drivers*.md) that count input lost to
// decoding, not samples that decoded but were refused or repeated. Bytes
// skipped between packets (garbage_bytes) are not among them: a receiver's
// line carries them at every start.
constexpr const char* kDecodeErrorCounters[] = {
    "checksum_errors", "length_errors", "malformed", "truncated",    "bad_frames",        "bad_records",
    "bad_slots",       "bad_replies",   "overlong",  "error_frames", "unexpected_blocks", "unparsed_packets",
};
// Counters are read this often, not every step: visiting them walks names.
constexpr std::int64_t kCounterPeriod_ns = 200'000'000;

}  // namespace

std::uint64_t decode_error_count(const drv::Decoder& d) {
  std::uint64_t n = 0;
  d.visit_counters([&n](const char* name, std::uint64_t value) {
    for (const char* c : kDecodeErrorCounters)
      if (std::strcmp(name, c) == 0) n += value;
  });
  return n;
}

SensorThread::SensorThread(std::unique_ptr<Device> device, std::string thread_name, ThreadSettings settings)
    : device_(std::move(device)), thread_name_(std::move(thread_name)), settings_(std::move(settings)) {}

SensorThread::~SensorThread() { stop(); }

void SensorThread::start() {
  thread_ = std::thread([this] { run(); });
  apply_thread_settings(thread_.native_handle(), thread_name_, settings_);
}

void SensorThread::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void SensorThread::open_with_backoff() {
  drv::Backoff backoff{drv::BackoffConfig{}};
  while (!stop_) {
    health_.alive_ns = drv::monotonic_ns();
    try {
      device_->open();
      log(Priority::Info, device_->name() + ": open");
      if (const std::string note = device_->clock_note(); !note.empty())
        log(Priority::Notice, device_->name() + ": " + note);
      return;
    } catch (const std::exception& e) {
      if (health_.open_failures++ == 0)
        log(Priority::Warning, std::string(e.what()) + "; retrying, the other sensors go on");
    }
    // Sleep the delay in short slices, so that a stop request is seen.
    for (std::int64_t left = backoff.next(); left > 0 && !stop_; left -= 100'000'000) {
      std::this_thread::sleep_for(std::chrono::nanoseconds(std::min<std::int64_t>(left, 100'000'000)));
      health_.alive_ns = drv::monotonic_ns();
    }
  }
}

void SensorThread::run() {
  open_with_backoff();
  // Stale until the first data: a loss after data is news, and so is a
  // device that opens but stays silent for longer than its stale limit.
  bool was_stale = true, had_data = false, silence_told = false;
  const std::int64_t opened_ns = drv::monotonic_ns();
  std::uint64_t reconnects = 0;
  std::int64_t next_counters = 0;
  while (!stop_) {
    device_->step();
    const std::int64_t now = drv::monotonic_ns();
    health_.alive_ns = now;
    const drv::StreamHealth& h = device_->health();
    const bool stale = h.stale(now);
    if (stale && !was_stale) {
      device_->decoder().mark_stale(now);
      log(Priority::Warning, device_->name() + ": no data; the stream is stale");
    }
    if (stale && !had_data && !silence_told && now - opened_ns > h.stale_after_ns()) {
      silence_told = true;
      log(Priority::Warning, device_->name() + ": open, but no data since; the stream is stale (check the " +
                                 "device's power, wiring and settings: baud rate, address, output messages)");
    }
    if (!stale && was_stale) {
      if (had_data) log(Priority::Notice, device_->name() + ": data again");
      had_data = true;
    }
    was_stale = stale;
    health_.stale = stale;
    if (h.counters().reconnects != reconnects) {
      reconnects = h.counters().reconnects;
      log(Priority::Notice, device_->name() + ": reconnected (" + std::to_string(reconnects) + " so far)");
    }
    health_.reconnects = reconnects;
    if (now >= next_counters) {
      health_.decode_errors = decode_error_count(device_->decoder());
      next_counters = now + kCounterPeriod_ns;
    }
  }
}

}  // namespace navd::daemon
