#include "tools/sim/imu_clock.h"

#include <algorithm>
#include <cmath>

#include "core/time.h"
#include "tools/sim/random.h"

namespace navd::sim {
namespace {
enum Stream : std::uint32_t { kClockStream = 5 };
}  // namespace

std::int64_t epoch_ns(std::int64_t k, double rate_hz) {
  return static_cast<std::int64_t>(std::llround(static_cast<double>(k) * 1e9 / rate_hz));
}

ImuClock make_imu_clock(double rate_hz, double duration_s, const MemsLevels& levels,
                        std::uint64_t seed) {
  Normal rng(seed, kClockStream);
  ImuClock c;
  c.offset_s = levels.time_offset_max_s > 0.0
                   ? rng.uniform(-levels.time_offset_max_s, levels.time_offset_max_s)
                   : 0.0;
  const std::int64_t end_ns = s_to_ns(duration_s);
  const double max_jitter_s = 0.2 / rate_hz;
  c.epochs.reserve(static_cast<std::size_t>(duration_s * rate_hz) + 1);
  for (std::int64_t k = 0;; ++k) {
    const std::int64_t t_ns = epoch_ns(k, rate_hz);
    if (t_ns > end_ns) break;
    ImuEpoch e{k, t_ns, ns_to_s(t_ns)};
    if (c.offset_s != 0.0) e.t_true_s = ns_to_s(t_ns) - c.offset_s;
    if (levels.jitter_s > 0.0 && k > 0) {
      e.stamp_ns += s_to_ns(std::clamp(rng(levels.jitter_s), -max_jitter_s, max_jitter_s));
    }
    if (levels.drop_probability > 0.0 && k > 0 && rng.uniform(0.0, 1.0) < levels.drop_probability) {
      ++c.dropped;
      continue;
    }
    c.epochs.push_back(e);
  }
  return c;
}

}  // namespace navd::sim
