#include "daemon/replay.h"

#include <algorithm>

namespace navd::daemon {
namespace {

template <class Q, class Payload>
void push_stamped(Q& q, const Payload& p, FilterLoop& loop) {
  typename Q::value_type r;
  r.meta.t_valid_ns = p.t_ns;
  r.payload = p;
  // A full queue is drained, not overflowed: replay loses nothing.
  while (q.full()) loop.tick();
  q.push(r);
}

}  // namespace

ReplayResult replay_log(const NavdConfig& cfg, const MagneticReference* mag_ref, const runtime::LogInputs& log,
                        const QueueSizes& sizes, runtime::FeedSinks sinks) {
  SensorQueues q(sizes);
  FilterLoop loop(cfg, mag_ref, log.inputs.imu_compensated, std::move(sinks), q);
  const runtime::RunInputs& in = log.inputs;
  // A slice is what a tick of the live filter thread would find queued;
  // small enough that its GPS and magnetometer samples fit the queues.
  const std::size_t slice = std::max<std::size_t>(1, std::min<std::size_t>(64, sizes.imu));
  std::size_t ig = 0, im = 0;
  for (std::size_t i = 0; i < in.imu.size(); i += slice) {
    const std::size_t end = std::min(in.imu.size(), i + slice);
    const std::int64_t t_end = in.imu[end - 1].t_ns;
    for (; ig < in.gps.size() && in.gps[ig].t_rx_ns <= t_end; ++ig) push_stamped(q.gps, in.gps[ig], loop);
    for (; im < in.mag.size() && in.mag[im].t_ns <= t_end; ++im) push_stamped(q.mag, in.mag[im], loop);
    for (std::size_t k = i; k < end; ++k) push_stamped(q.imu, in.imu[k], loop);
    loop.tick();
  }
  ReplayResult r;
  r.feed = loop.feed().result();
  r.staging_drops = loop.staging_drops();
  r.warnings = log.warnings;
  r.summary = log.summary;
  return r;
}

}  // namespace navd::daemon
