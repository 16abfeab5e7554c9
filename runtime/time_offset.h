// The IMU-to-receiver time offset from the recording itself, before any
// alignment: the cross-correlation of the rate of the GNSS speed with the
// specific force along the vehicle's forward axis, and of the GNSS course
// rate with the gyro's rate about the vertical, while moving (docs/filter.md,
// "Time offset"). Reprocessing a recording (navtool run, navd --replay)
// starts the filter's gps_time_offset state from it (gps.time_offset_s),
// and the state then refines it.
#pragma once

#include <string>
#include <vector>

#include "config/config_loader.h"
#include "core/samples.h"
#include "runtime/run_inputs.h"

namespace navd::runtime {

/// One channel's result: the offset at its correlation peak.
struct TimeOffsetChannel {
  bool found = false;
  double offset_s = 0.0;     // a fix stamped t is valid at IMU time t + offset_s
  double sigma_s = 0.0;      // from the correlation peak's curvature and sample count
  double correlation = 0.0;  // at the peak
  int fixes = 0;             // GNSS rates used (moving, above min_speed)
};

struct TimeOffsetEstimate {
  bool found = false;
  double offset_s = 0.0;  // a fix stamped t is valid at IMU time t + offset_s
  double sigma_s = 0.0;
  bool from_speed = false;  // the speed's channel, else the course's
  TimeOffsetChannel speed, course;
};

/// Searches offsets in [-max_offset_s, max_offset_s] in 1 ms steps, in two
/// channels over the intervals between consecutive fixes moving above
/// min_speed_mps, each against the mean of an IMU signal over the same
/// interval, shifted:
///   - speed: the rate of the GNSS horizontal speed against the specific
///     force along forward_b (the vehicle's forward axis in IMU axes; its
///     tilt by grade or mounting only scales the signal or adds a slowly
///     varying term that the correlation removes);
///   - course: the rate of the GNSS course against the gyro's rate about the
///     vertical (the direction of the specific force averaged over 1 s).
/// The speed's channel is used when found: the course leads the heading by
/// the lever arm and the sideslip in turns. A channel is not found with
/// fewer than 20 rates or a peak correlation below 0.5.
TimeOffsetEstimate estimate_time_offset(const std::vector<ImuSample>& imu, const std::vector<GpsSample>& gps,
                                        const Eigen::Vector3d& forward_b = Eigen::Vector3d::UnitX(),
                                        double max_offset_s = 0.5, double min_speed_mps = 0.5);

/// With gps.time_offset_search set, the offset found in the inputs (vehicle
/// forward: imu.body_to_vehicle_rpy_deg) becomes gps.time_offset_s: with the
/// gps_time_offset state on, the state's start (and the search's sigma its
/// sigma when smaller); without, a fixed correction, only when more than 3
/// sigma from the configured one. Not found, time_offset_s stays. Returns
/// what it found and did, for the user; empty when it did not search.
std::string start_time_offset_from_recording(NavdConfig& cfg, const RunInputs& in);

}  // namespace navd::runtime
