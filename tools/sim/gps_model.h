// The simulated GPS receiver: position and velocity of the antenna at the
// lever arm l_b from the IMU centre,
//   r_a = r_e + C_b_e l_b,   v_a = v_e + C_b_e (w_eb_b x l_b),
// with white NED position noise (horizontal, vertical sigma) and white
// velocity noise, the configured fix code, and arrival time t_rx = t + latency.
// The sigma columns report the configured sigmas (also in error-free mode,
// where no noise is added, so that a filter can still weight the fixes).
// A real receiver (ReceiverLevels, receiver_events.h) instead takes the fix
// state, its true and reported sigmas and the multipath jumps from the
// run's drawn events, and reports sigmas it does not achieve.
#pragma once

#include <cstdint>

#include "core/samples.h"
#include "tools/sim/random.h"
#include "tools/sim/receiver_events.h"
#include "tools/sim/scenario.h"
#include "tools/sim/trajectory.h"

namespace navd::sim {

class GpsModel {
 public:
  /// events: the drawn receiver history (nullptr: the plain receiver above);
  /// it must outlive the model.
  GpsModel(const GpsLevels& levels, bool perfect, std::uint64_t seed,
           const ReceiverLevels& receiver = {}, const ReceiverEvents* events = nullptr);

  GpsSample sample(const TruthState& truth);

 private:
  GpsLevels levels_;
  bool noise_;
  Normal normal_;
  ReceiverLevels receiver_;
  const ReceiverEvents* events_;
};

}  // namespace navd::sim
