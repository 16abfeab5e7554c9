// The simulated GPS receiver: position and velocity of the antenna at the
// lever arm l_b from the IMU centre,
//   r_a = r_e + C_b_e l_b,   v_a = v_e + C_b_e (w_eb_b x l_b),
// with white NED position noise (horizontal, vertical sigma) and white
// velocity noise, the configured fix code, and arrival time t_rx = t + latency.
// The sigma columns report the configured sigmas (also in error-free mode,
// where no noise is added, so that a filter can still weight the fixes).
#pragma once

#include <cstdint>

#include "core/samples.h"
#include "tools/sim/random.h"
#include "tools/sim/scenario.h"
#include "tools/sim/trajectory.h"

namespace navd::sim {

class GpsModel {
 public:
  GpsModel(const GpsLevels& levels, bool perfect, std::uint64_t seed);

  GpsSample sample(const TruthState& truth);

 private:
  GpsLevels levels_;
  bool noise_;
  Normal normal_;
};

}  // namespace navd::sim
