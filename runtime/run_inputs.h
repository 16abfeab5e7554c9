// A whole recording through the feeding loop, as it would have arrived: the
// solution at t depends on no input that arrived after t, and the delayed-
// horizon filter behaves as it does live (`navtool run`, `navd --replay`).
#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "runtime/feed_loop.h"

namespace navd::runtime {

/// Samples in the order of their own streams (IMU and magnetometer by t_ns,
/// GPS by t_rx_ns).
struct RunInputs {
  std::vector<ImuSample> imu;
  std::vector<GpsSample> gps;
  std::vector<MagSample> mag;
  bool imu_compensated = false;  // the decoder removed the thermal bias already
};

struct RunOptions {
  double until_s = std::numeric_limits<double>::infinity();  // ignore inputs after this time
  std::function<void(double fraction)> progress;             // called about every 1%
};

/// Feeds every input to a FeedLoop built from cfg and returns its result.
FeedResult run_inputs(const NavdConfig& cfg, const MagneticReference* mag_ref, const RunInputs& in,
                      const RunOptions& opt, FeedSinks sinks);

}  // namespace navd::runtime
