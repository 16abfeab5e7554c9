#include "drivers/transport/gpio_event.h"

#include <cstdio>

namespace navd::drv {

std::optional<EventClock> line_event_clock(const std::string& release) {
  int major = 0, minor = 0;
  if (std::sscanf(release.c_str(), "%d.%d", &major, &minor) != 2) return std::nullopt;
  return major > 5 || (major == 5 && minor >= 7) ? EventClock::Monotonic : EventClock::Realtime;
}

std::int64_t event_time_ns(const timespec& ts, EventClock clock,
                           std::int64_t realtime_minus_monotonic_ns) {
  const std::int64_t t = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
  return clock == EventClock::Monotonic ? t : t - realtime_minus_monotonic_ns;
}

GpioEventReceiver::GpioEventReceiver(std::uint16_t stream, std::uint32_t line, EventClock clock,
                                     RecordSink& sink, StreamHealth& health)
    : stream_(stream), line_(line), clock_(clock), sink_(sink), health_(health) {
  buf_.reserve(5);
}

bool GpioEventReceiver::receive(const gpiod_line_event& ev,
                                std::int64_t realtime_minus_monotonic_ns) {
  if (ev.event_type != GPIOD_LINE_EVENT_RISING_EDGE &&
      ev.event_type != GPIOD_LINE_EVENT_FALLING_EDGE) {
    ++bad_events_;
    return false;
  }
  const std::int64_t t_ns = event_time_ns(ev.ts, clock_, realtime_minus_monotonic_ns);
  encode_gpio(line_, ev.event_type == GPIOD_LINE_EVENT_RISING_EDGE, buf_);
  health_.data(t_ns, buf_.size());
  sink_.record(RawRecord{stream_, RecordKind::GpioEdge, t_ns, buf_.data(), buf_.size()});
  return true;
}

}  // namespace navd::drv
