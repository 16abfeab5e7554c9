// What the filter hands out: the navigation solution at the output point,
// its uncertainty, the estimated sensor errors, the status, and counters.
#pragma once

#include <Eigen/Dense>
#include <cstdint>

#include "filter/earth.h"
#include "filter/filter_state.h"
#include "filter/measurement.h"

namespace navd {

enum class NavStatus : int { Aligning = 0, Aided = 1, Coasting = 2, Degraded = 3 };

const char* nav_status_name(NavStatus s);

/// The last jump of the output: a correction of the delayed estimate (an
/// update, a reset to GPS) moved the output against where its own motion
/// would have put it (ArduPilot EKF3's getLastPosNorthEastReset,
/// getLastVelNorthEastReset, getLastYawResetAngle). Deltas are new minus
/// old, of the IMU centre, in NED at the output's position.
struct OutputJump {
  std::int64_t t_ns = 0;  // output time of the last jump; meaningless while count is 0
  std::int64_t count = 0;  // jumps since alignment: a consumer compares it with the last one it saw
  Eigen::Vector3d dr_n_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv_n_mps = Eigen::Vector3d::Zero();
  double dyaw_rad = 0.0;  // vehicle heading, wrapped to [-pi, pi]
};

struct Solution {
  std::int64_t t_ns = 0;
  NavStatus status = NavStatus::Aligning;
  Geodetic position;                                 // of the output point
  Eigen::Vector3d r_e_m = Eigen::Vector3d::Zero();   // of the output point
  Eigen::Vector3d v_n_mps = Eigen::Vector3d::Zero();  // of the output point, NED
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();  // vehicle roll, pitch, yaw in NED
  Eigen::Vector3d sigma_r_n_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_v_n_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_rpy_rad = Eigen::Vector3d::Zero();
  /// Covariance of (position NED m, velocity NED m/s, attitude error rotation
  /// vector in NED rad), of the delayed-horizon estimate.
  Eigen::Matrix<double, 9, 9> P_nav_n = Eigen::Matrix<double, 9, 9>::Zero();
  FilterState estimate;  // the delayed-horizon state: sensor errors and all
  StateVector sigma;     // one-sigma of every active error state
  OutputJump jump;       // the last correction's jump of the output
};

struct NavCounters {
  std::int64_t imu_samples = 0;
  std::int64_t imu_gaps = 0;        // interval over 1.5 nominal periods
  std::int64_t imu_rejected = 0;    // not after the previous sample, or non-finite or implausible
  std::int64_t imu_temp_invalid = 0;  // temperature non-finite or implausible: left out, sample used
  std::int64_t imu_saturated = 0;   // flagged saturated: not used, bridged like a gap
  std::int64_t imu_stale = 0;       // flagged stale: data lost before it
  std::int64_t imu_coasted = 0;     // intervals over imu.max_gap_s, coasted over
  std::int64_t imu_overflow = 0;    // processed early: the delay line was full
  std::int64_t gps_received = 0;
  std::int64_t gps_invalid = 0;     // non-finite or implausible values or sigmas, or no fix
  std::int64_t gps_late = 0;        // after the delayed horizon, not after the previous fix, or superseded in its epoch
  std::int64_t gps_dropped = 0;     // queue overflow
  std::int64_t gps_resets = 0;      // reset to GPS after staying rejected
  std::int64_t gps_inflations = 0;  // covariance inflated after a run of rejections
  double gps_sigma_scale = 1.0;     // factor on the receiver's position sigmas from the innovations
  double gps_velocity_sigma_scale = 1.0;  // the same for its velocity sigmas
  double imu_noise_scale = 1.0;     // factor on the IMU's white-noise sigmas from the position innovations
  std::int64_t gps_stale = 0;       // flagged stale (fused: the fix itself is whole)
  std::int64_t mag_received = 0;
  std::int64_t mag_invalid = 0;     // non-finite or implausible field
  std::int64_t mag_late = 0;        // after the delayed horizon, or not after the previous reading
  std::int64_t mag_dropped = 0;
  std::int64_t mag_saturated = 0;   // flagged saturated: not fused
  std::int64_t mag_stale = 0;       // flagged stale (fused)
  std::int64_t mag_gate_magnitude = 0;
  std::int64_t mag_gate_dip = 0;
  std::int64_t updates = 0;
  std::int64_t iterations = 0;
  std::int64_t numerical_faults = 0;
  std::int64_t fused[kMeasTypeCount] = {};
  std::int64_t rejected[kMeasTypeCount] = {};  // by the chi-square gate
};

/// One fused or gated measurement, for the NIS log.
struct UpdateRecord {
  std::int64_t t_ns = 0;
  MeasType type = MeasType::GpsPos;
  int dim = 0;
  double nis = 0.0;
  bool accepted = false;
};

}  // namespace navd
