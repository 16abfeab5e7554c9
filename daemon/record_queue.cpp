#include "daemon/record_queue.h"

#include <cstring>
#include <thread>

namespace navd::daemon {

RecordQueue::RecordQueue(std::size_t capacity_bytes) : q_(capacity_bytes), capacity_(capacity_bytes) {}

void RecordQueue::record(const drv::RawRecord& r) {
  // One producer: room seen here is still there for both pushes.
  if (q_.write_available() < sizeof(Head) + r.size) {
    drops_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const Head h{r.t_ns, static_cast<std::uint32_t>(r.size), r.stream, static_cast<std::uint8_t>(r.kind)};
  std::uint8_t bytes[sizeof(Head)];
  std::memcpy(bytes, &h, sizeof h);
  q_.push(bytes, sizeof bytes);
  q_.push(r.data, r.size);
}

bool RecordQueue::pop(drv::RawRecord& r, std::vector<std::uint8_t>& payload) {
  if (q_.read_available() < sizeof(Head)) return false;
  std::uint8_t bytes[sizeof(Head)];
  q_.pop(bytes, sizeof bytes);
  Head h;
  std::memcpy(&h, bytes, sizeof h);
  payload.resize(h.size);
  // The payload follows its header at once (the producer pushes it right
  // after); wait the few instructions it may still be on the way.
  for (std::size_t got = 0; got < h.size;) {
    got += q_.pop(payload.data() + got, h.size - got);
    if (got < h.size) std::this_thread::yield();
  }
  r.stream = h.stream;
  r.kind = static_cast<drv::RecordKind>(h.kind);
  r.t_ns = h.t_ns;
  r.data = payload.data();
  r.size = h.size;
  return true;
}

}  // namespace navd::daemon
