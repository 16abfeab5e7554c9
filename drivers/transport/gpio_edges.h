// Edge events of one GPIO line through libgpiod v1.6 (Debian 12): the IMU's
// data-ready line and the GPS receiver's PPS. Each edge becomes a GpioEdge
// record stamped with the kernel's event timestamp on CLOCK_MONOTONIC (moved
// there from CLOCK_REALTIME on kernels before 5.7: open() checks uname and
// clock_note() says which). A chip that goes away (a USB GPIO expander
// unplugged) is a disconnect: counted, stale, reopened on the backoff.
#pragma once

#include <cstdint>
#include <string>

#include "drivers/raw_record.h"
#include "drivers/transport/backoff.h"
#include "drivers/transport/gpio_event.h"
#include "drivers/transport/io_status.h"
#include "drivers/transport/reconnector.h"
#include "drivers/transport/stream_health.h"

namespace navd::drv {

enum class GpioEdges { Rising, Both };

struct GpioConfig {
  std::string chip = "gpiochip0";  // name, /dev path, label or number (gpiod_chip_open_lookup)
  unsigned line = 0;               // offset on the chip
  GpioEdges edges = GpioEdges::Rising;
  std::string consumer = "navd";   // shown by gpioinfo
  std::uint16_t stream = 3;
  BackoffConfig reconnect;
  std::int64_t stale_after_ns = 2'000'000'000;  // PPS: one edge a second
};

class GpioEdgeSource {
 public:
  /// Validates the config (std::invalid_argument); does not open.
  GpioEdgeSource(const GpioConfig& cfg, RecordSink& sink);
  ~GpioEdgeSource();
  GpioEdgeSource(const GpioEdgeSource&) = delete;
  GpioEdgeSource& operator=(const GpioEdgeSource&) = delete;

  /// Opens the chip, requests the line's edge events; throws std::runtime_error
  /// "GPIO chip gpiochip0 line 17: open chip: No such file or directory".
  void open();
  void close();
  bool is_open() const { return line_ != nullptr; }

  /// Waits up to timeout_ns for one edge event and hands it on.
  IoStatus poll(std::int64_t timeout_ns);

  /// The kernel's line-event clock (from uname at construction).
  EventClock event_clock() const { return receiver_.clock(); }
  /// "kernel 6.1.0-18-amd64 (>= 5.7): line events on CLOCK_MONOTONIC", or
  /// what was converted or assumed: for the caller to log at start.
  const std::string& clock_note() const { return clock_note_; }

  const std::string& last_error() const { return last_error_; }
  const StreamHealth& health() const { return health_; }
  const Reconnector& reconnector() const { return reconnector_; }
  /// The stream's counters, then bad_events.
  void visit_counters(const CounterVisitor& v) const;

 private:
  bool try_open();
  void release();
  IoStatus lose(const char* what, int err);

  GpioConfig cfg_;
  std::string where_;
  std::string clock_note_;
  StreamHealth health_;
  Reconnector reconnector_;
  GpioEventReceiver receiver_;
  std::string last_error_;
  gpiod_chip* chip_ = nullptr;
  gpiod_line* line_ = nullptr;
  bool wanted_open_ = false;
};

}  // namespace navd::drv
