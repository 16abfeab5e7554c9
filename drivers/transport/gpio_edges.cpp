#include "drivers/transport/gpio_edges.h"

#include <sys/utsname.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "drivers/transport/clock.h"

namespace navd::drv {
namespace {

std::string kernel_release() {
  utsname u{};
  return uname(&u) == 0 ? std::string(u.release) : std::string();
}

// Unknown releases are taken as current kernels (monotonic): every kernel
// Debian 12 ships or supports is >= 5.7.
EventClock clock_of(const std::string& release, std::string& note) {
  const auto c = line_event_clock(release);
  if (!c) {
    note = "kernel release '" + release + "' not understood: line events assumed on CLOCK_MONOTONIC";
    return EventClock::Monotonic;
  }
  note = *c == EventClock::Monotonic
             ? "kernel " + release + " (>= 5.7): line events on CLOCK_MONOTONIC"
             : "kernel " + release + " (< 5.7): line events on CLOCK_REALTIME, converted to "
               "CLOCK_MONOTONIC by the clocks' offset at each read";
  return *c;
}

}  // namespace

GpioEdgeSource::GpioEdgeSource(const GpioConfig& cfg, RecordSink& sink)
    : cfg_(cfg),
      where_("GPIO chip " + cfg.chip + " line " + std::to_string(cfg.line)),
      health_(cfg.stale_after_ns),
      reconnector_(cfg.reconnect, health_),
      receiver_(cfg.stream, cfg.line, clock_of(kernel_release(), clock_note_), sink, health_) {
  if (cfg.chip.empty()) throw std::invalid_argument("GPIO: empty chip name");
  if (cfg.consumer.empty()) throw std::invalid_argument(where_ + ": empty consumer name");
}

GpioEdgeSource::~GpioEdgeSource() { close(); }

void GpioEdgeSource::open() {
  close();
  if (!try_open()) throw std::runtime_error(last_error_);
  wanted_open_ = true;
}

void GpioEdgeSource::close() {
  release();
  wanted_open_ = false;
  reconnector_.clear();
}

void GpioEdgeSource::release() {
  if (line_) gpiod_line_release(line_);
  if (chip_) gpiod_chip_close(chip_);
  line_ = nullptr;
  chip_ = nullptr;
}

bool GpioEdgeSource::try_open() {
  chip_ = gpiod_chip_open_lookup(cfg_.chip.c_str());
  if (!chip_) {
    last_error_ = where_ + ": open chip: " + std::strerror(errno);
    return false;
  }
  gpiod_line* line = gpiod_chip_get_line(chip_, cfg_.line);
  const int rc = !line ? -1
                 : cfg_.edges == GpioEdges::Rising
                     ? gpiod_line_request_rising_edge_events(line, cfg_.consumer.c_str())
                     : gpiod_line_request_both_edges_events(line, cfg_.consumer.c_str());
  if (rc != 0) {
    last_error_ = where_ + (line ? ": request edge events: " : ": get line: ") + std::strerror(errno);
    release();
    return false;
  }
  line_ = line;
  return true;
}

IoStatus GpioEdgeSource::lose(const char* what, int err) {
  last_error_ = where_ + ": " + what + ": " + std::strerror(err);
  release();
  reconnector_.lost(monotonic_ns());
  return IoStatus::Disconnected;
}

IoStatus GpioEdgeSource::poll(std::int64_t timeout_ns) {
  if (!wanted_open_) return IoStatus::Closed;
  const std::int64_t deadline = monotonic_ns() + timeout_ns;
  if (!reconnector_.ensure_up(timeout_ns, [this] { return try_open(); })) return IoStatus::Down;
  const std::int64_t left = deadline - monotonic_ns();
  const timespec ts = ns_to_timespec(left > 0 ? left : 0);
  const int rc = gpiod_line_event_wait(line_, &ts);
  if (rc < 0) return errno == EINTR ? IoStatus::Timeout : lose("wait for event", errno);
  if (rc == 0) return IoStatus::Timeout;
  gpiod_line_event ev{};
  if (gpiod_line_event_read(line_, &ev) != 0)
    return errno == EAGAIN || errno == EINTR ? IoStatus::Timeout : lose("read event", errno);
  if (!receiver_.receive(ev, realtime_minus_monotonic_ns())) return IoStatus::Timeout;
  reconnector_.delivered();
  return IoStatus::Ok;
}

void GpioEdgeSource::visit_counters(const CounterVisitor& v) const {
  health_.visit_counters(v);
  v("bad_events", receiver_.bad_events());
}

}  // namespace navd::drv
