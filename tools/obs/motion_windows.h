// The motion of a run, chunk by chunk, and the windows of one kind of motion
// (static, straight, turning, manoeuvre) that the observability analysis
// reports on. Turning and manoeuvring come from the IMU; rest against a
// steady straight drive from the filter's speed, because an IMU cannot tell a
// constant velocity from rest.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/samples.h"
#include "core/units.h"

namespace navd::obs {

enum class Motion : int { Static = 0, Straight, Turning, Manoeuvre };
constexpr int kMotionCount = 4;
const char* motion_name(Motion m);

/// Thresholds of the classification.
struct MotionThresholds {
  double static_speed_mps = 0.2;      // the filter's speed below: at rest
  double turn_rate_radps = 3.0 * kDegToRad;  // |mean body z rate| above: turning
  double tilt_rate_radps = 3.0 * kDegToRad;  // rms roll/pitch rate above: manoeuvre
  double specific_force_mps2 = 1.0;   // |mean |f| - g| above: manoeuvre (braking, accelerating)
};

/// The motion over [t0_ns, t1_ns] from the IMU samples in it (rates or
/// increments) and the filter's speed there.
Motion classify_motion(const std::vector<ImuSample>& imu, std::int64_t t0_ns, std::int64_t t1_ns, double speed_mps,
                       const MotionThresholds& th);

/// A run of consecutive chunks [begin, end) of one motion.
struct MotionWindow {
  std::size_t begin = 0, end = 0;
  Motion motion = Motion::Static;
};

/// Consecutive chunks of the same motion merged into windows.
std::vector<MotionWindow> merge_motion(const std::vector<Motion>& per_chunk);

}  // namespace navd::obs
