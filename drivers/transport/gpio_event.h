// The OS-free half of the GPIO edge transport: which clock the kernel stamps
// line events with, and what one struct gpiod_line_event (libgpiod v1.6)
// becomes. Linux 5.7 moved line-event timestamps from CLOCK_REALTIME to
// CLOCK_MONOTONIC (gpiolib stamps them with ktime_get_ns() since); on older kernels the stamp is moved to CLOCK_MONOTONIC
// by the clocks' offset at the read (exact unless the realtime clock was
// stepped in between). GpioEdgeSource feeds it; tests feed it directly.
#pragma once

#include <gpiod.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drivers/raw_record.h"
#include "drivers/transport/stream_health.h"

namespace navd::drv {

enum class EventClock { Monotonic, Realtime };

/// The line-event clock of a kernel from its release string (uname -r,
/// "6.1.0-18-amd64", "5.4.0-rc3"); nullopt when the string has no
/// MAJOR.MINOR prefix.
std::optional<EventClock> line_event_clock(const std::string& release);

/// The event's CLOCK_MONOTONIC time: ts as is on a Monotonic kernel, ts -
/// realtime_minus_monotonic_ns on a Realtime one.
std::int64_t event_time_ns(const timespec& ts, EventClock clock,
                           std::int64_t realtime_minus_monotonic_ns);

class GpioEventReceiver {
 public:
  GpioEventReceiver(std::uint16_t stream, std::uint32_t line, EventClock clock, RecordSink& sink,
                    StreamHealth& health);

  /// Records the edge (GpioEdge, stamped event_time_ns) and counts it; an
  /// event type other than rising/falling edge is counted (bad_events) and
  /// dropped: false.
  bool receive(const gpiod_line_event& ev, std::int64_t realtime_minus_monotonic_ns);
  EventClock clock() const { return clock_; }
  std::uint64_t bad_events() const { return bad_events_; }

 private:
  std::uint16_t stream_;
  std::uint32_t line_;
  EventClock clock_;
  RecordSink& sink_;
  StreamHealth& health_;
  std::vector<std::uint8_t> buf_;
  std::uint64_t bad_events_ = 0;
};

}  // namespace navd::drv
