// The IMU's sample clock (docs/simulator.md, "Rough sensors"): which true
// instants the part samples and how its logger stamps them. Sample k is
// taken at the true (receiver) time k / rate - offset and stamped
//   stamp_k = k / rate + jitter_k,
// so the IMU's stamps run `offset` ahead of the receiver's time base
// (offset = IMU stamp - true time); jitter_k is white, clamped to +-1/5 of
// the interval so the stamps stay increasing and a dropped sample's gap
// (at least 1.5 intervals) stays distinct from a jittered interval; each sample is dropped with
// the configured probability (lost by the logger: its stamp is never written
// and, for increments, its interval is lost with it).
#pragma once

#include <cstdint>
#include <vector>

#include "tools/sim/rough_levels.h"

namespace navd::sim {

struct ImuEpoch {
  std::int64_t k = 0;          // index on the nominal grid
  std::int64_t stamp_ns = 0;   // what imu.csv says
  double t_true_s = 0.0;       // when the part sampled, on the receiver's time base
};

struct ImuClock {
  double offset_s = 0.0;
  std::size_t dropped = 0;
  std::vector<ImuEpoch> epochs;  // the samples kept
};

/// Epoch k of a sensor at rate_hz, on the integer-nanosecond time base.
std::int64_t epoch_ns(std::int64_t k, double rate_hz);

/// The clock over [0, duration_s] of the nominal grid. Without offset,
/// jitter and drops, stamp_k = epoch_ns(k, rate) and t_true_s its seconds
/// exactly (the van's IMU).
ImuClock make_imu_clock(double rate_hz, double duration_s, const MemsLevels& levels,
                        std::uint64_t seed);

}  // namespace navd::sim
