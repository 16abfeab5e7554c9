// The drawn history of a real receiver over a run (docs/simulator.md,
// "Rough sensors"): its rate, the spans of RTK fixed / float / single with
// their true and reported sigmas, multipath jumps and outages. Drawn up
// front from the seed, so the metadata can list them and the GPS model only
// looks them up.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <vector>

#include "tools/sim/rough_levels.h"

namespace navd::sim {

struct FixSpan {
  double t0_s = 0.0, t1_s = 0.0;
  int state = 0;  // 0 RTK fixed, 1 RTK float, 2 single
};

struct MultipathJump {
  double t0_s = 0.0, t1_s = 0.0;
  Eigen::Vector3d dr_n_m = Eigen::Vector3d::Zero();  // NED offset of the reported position
};

/// The gps.csv fix code of a state: 4 RTK fixed, 5 RTK float, 1 single.
int fix_code(int state);

struct ReceiverEvents {
  double rate_hz = 0.0;
  double sigma_factor = 1.0;  // the drawn spread of the true sigmas
  std::vector<FixSpan> fixes;  // covers [0, duration] when fix switching is on
  std::vector<MultipathJump> multipath;
  std::vector<std::array<double, 2>> outages_s;  // drawn ones only

  /// The fix span at t_s (nullptr without fix switching).
  const FixSpan* fix_at(double t_s) const;
  /// The summed multipath offset at t_s.
  Eigen::Vector3d multipath_at(double t_s) const;
};

/// Draws the events over [0, duration_s]: fix spans with exponential
/// durations of the configured means, the next state drawn evenly among the
/// other two; multipath jumps and outages as Poisson events with uniform
/// durations (jump sizes log-uniform, in a random direction, the vertical
/// part halved).
ReceiverEvents draw_receiver_events(const ReceiverLevels& levels, double rate_hz,
                                    double duration_s, std::uint64_t seed);

}  // namespace navd::sim
