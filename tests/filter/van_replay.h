// A simulated van drive fed to a Navigator in arrival order, for the filter
// tests that need a whole realistic run.
#pragma once

#include <functional>

#include "filter/navigator.h"
#include "tools/sim/simulator.h"

namespace navd::test {

/// Feeds IMU samples [first, last) of s, each GPS fix once the IMU time
/// reaches its arrival time plus gps_extra_delay_ns, each magnetometer sample
/// at its time; calls after(k) after IMU sample k.
inline void replay(Navigator& nav, const sim::Simulation& s, std::size_t first, std::size_t last,
                   std::size_t& gps_next, std::size_t& mag_next, const std::function<void(std::size_t)>& after,
                   std::int64_t gps_extra_delay_ns = 0) {
  for (std::size_t k = first; k < last && k < s.imu.size(); ++k) {
    const std::int64_t t = s.imu[k].t_ns;
    while (gps_next < s.gps.size() && s.gps[gps_next].t_rx_ns + gps_extra_delay_ns <= t)
      nav.push_gps(s.gps[gps_next++]);
    while (mag_next < s.mag.size() && s.mag[mag_next].t_ns <= t) nav.push_mag(s.mag[mag_next++]);
    nav.push_imu(s.imu[k]);
    after(k);
  }
}

inline std::size_t index_at(const sim::Simulation& s, double t_s) {
  return static_cast<std::size_t>(t_s * s.scenario.imu.rate_hz + 0.5);
}

/// 150 s of the van scenario (seed 7): aligned at rest, then driving.
inline const sim::Simulation& van_150s() {
  static const sim::Simulation s = sim::simulate(sim::load_scenario("van"), 7, 150.0);
  return s;
}

}  // namespace navd::test
