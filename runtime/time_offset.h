// The IMU-to-receiver time offset from the recording itself, before any
// alignment: the cross-correlation of the gyro's rate about the vertical
// with the rate of the GNSS course while moving (docs/filter.md, "Time
// offset"). navtool run uses it to start the filter's gps_time_offset state
// (gps.time_offset_s), which then refines it.
#pragma once

#include <vector>

#include "core/samples.h"

namespace navd::runtime {

struct TimeOffsetEstimate {
  bool found = false;
  double offset_s = 0.0;   // a fix stamped t is valid at IMU time t + offset_s
  double sigma_s = 0.0;    // from the correlation peak's curvature and sample count
  double correlation = 0.0;  // at the peak
  int fixes = 0;             // course-rate samples used (moving, above min_speed)
};

/// Searches offsets in [-max_offset_s, max_offset_s] in 1 ms steps. The
/// vertical is the direction of the specific force averaged over 1 s
/// (walking and driving accelerate far less than gravity on average); the
/// course rate is differenced between consecutive fixes above min_speed_mps
/// and compared with the mean gyro vertical rate over the same interval,
/// shifted. Not found with fewer than 20 such fixes or a peak correlation
/// below 0.5.
TimeOffsetEstimate estimate_time_offset(const std::vector<ImuSample>& imu, const std::vector<GpsSample>& gps,
                                        double max_offset_s = 0.5, double min_speed_mps = 0.5);

}  // namespace navd::runtime
