#include "drivers/transport/stream_health.h"

#include <stdexcept>
#include <string>

namespace navd::drv {

StreamHealth::StreamHealth(std::int64_t stale_after_ns) : stale_after_ns_(stale_after_ns) {
  if (stale_after_ns <= 0)
    throw std::invalid_argument("stream health: stale_after must be > 0 ns, got " +
                                std::to_string(stale_after_ns));
}

void StreamHealth::data(std::int64_t t_ns, std::size_t bytes) {
  ++c_.reads;
  c_.bytes += bytes;
  last_good_ns_ = t_ns;
  lost_ = false;
}

bool StreamHealth::stale(std::int64_t now_ns) const {
  return lost_ || !last_good_ns_ || now_ns - *last_good_ns_ > stale_after_ns_;
}

void StreamHealth::visit_counters(const CounterVisitor& v) const {
  v("reads", c_.reads);
  v("bytes", c_.bytes);
  v("timeouts", c_.timeouts);
  v("exceptions", c_.exceptions);
  v("bad_replies", c_.bad_replies);
  v("disconnects", c_.disconnects);
  v("reconnects", c_.reconnects);
  v("reconnect_failures", c_.reconnect_failures);
}

}  // namespace navd::drv
