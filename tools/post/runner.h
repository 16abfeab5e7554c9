// Runs the navigator forward over recorded samples, causally: every sample is
// handed over when it would have arrived (IMU and magnetometer at their time,
// GPS at its arrival time t_rx), so the solution at t depends on no input
// later than t, and the delayed-horizon filter behaves as it does live.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "config/config_loader.h"
#include "filter/navigator.h"

namespace navd::post {

struct RunInputs {
  std::vector<ImuSample> imu;
  std::vector<GpsSample> gps;
  std::vector<MagSample> mag;
};

struct RunOptions {
  double until_s = std::numeric_limits<double>::infinity();  // ignore inputs after this time
  std::function<void(double fraction)> progress;             // called about every 1%
};

struct RunResult {
  NavCounters counters;
  std::size_t solutions = 0;
  double aligned_at_s = std::numeric_limits<double>::quiet_NaN();
  std::size_t thermal_compensated = 0;  // samples compensated before the filter
};

/// Receives each solution at the output rate, and the update records.
struct RunSinks {
  std::function<void(const Solution&)> solution;
  std::function<void(const UpdateRecord&)> update;  // may be empty
};

/// Thermal compensation happens here when the filter has no temperature
/// states (and the config has a thermal model), never in both places.
RunResult run_navigator(const NavdConfig& cfg, const MagneticReference* mag_ref, const RunInputs& in,
                        const RunOptions& opt, const RunSinks& sinks);

/// A printable multi-line summary of the run's counters.
std::string run_summary(const RunResult& r);

}  // namespace navd::post
