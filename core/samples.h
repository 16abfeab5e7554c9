// The measurement samples the filter consumes. Times are time of validity on
// one monotonic time base, in integer nanoseconds, so that equal inputs give
// bit-equal runs; units are SI.
#pragma once

#include <Eigen/Dense>
#include <cstdint>

#include "core/time.h"

namespace navd {

/// What a driver knows about a sample beyond its values (drivers/sample.h
/// SampleMeta::flags, copied here by the runtime). What the filter does with
/// them: docs/filter.md, "Flagged samples".
struct SampleFlags {
  bool saturated = false;  // a channel read at its converter's rail: the value is clipped
  bool stale = false;      // the stream lost data just before this sample
};

/// One IMU sample in the body (accelerometer triad) frame, forward-right-down.
/// As rates: w_ib_b_radps and f_b_mps2 are the instantaneous outputs at t_ns.
/// As increments: dtheta_b_rad and dv_b_mps integrate over (t_prev, t_ns].
/// Both are the sensor's raw outputs, before the filter's error model is applied.
struct ImuSample {
  std::int64_t t_ns = 0;
  Eigen::Vector3d w_ib_b_radps = Eigen::Vector3d::Zero();  // or delta-angle (rad)
  Eigen::Vector3d f_b_mps2 = Eigen::Vector3d::Zero();      // or delta-velocity (m/s)
  bool increments = false;
  bool has_temperature = false;
  Eigen::Vector3d temp_a_C = Eigen::Vector3d::Zero();  // accelerometer temperature sensors
  SampleFlags flags;
};

/// GPS fix class, numbered as in the gps.csv `fix` column (GGA's quality
/// indicator where it has the class); DeadReckoning to Unverified are the
/// receivers' own classes, below Single in trust (docs/gps.md, fix classes).
enum class GpsFix : int {
  None = 0, Single = 1, Differential = 2, RtkFixed = 4, RtkFloat = 5,
  DeadReckoning = 6, Manual = 7, Simulator = 8, TimeOnly = 10, Unverified = 11
};

/// A GPS position/velocity solution of the antenna at its time of validity.
struct GpsSample {
  std::int64_t t_ns = 0;     // time of validity
  std::int64_t t_rx_ns = 0;  // arrival time (== t_ns when unknown)
  double lat_rad = 0.0, lon_rad = 0.0, h_m = 0.0;
  Eigen::Vector3d v_n_mps = Eigen::Vector3d::Zero();      // NED
  Eigen::Vector3d sigma_r_n_m = Eigen::Vector3d::Ones();  // NED one-sigma
  double sigma_v_mps = 0.1;
  bool has_velocity = true;
  // False when the receiver gives speed and course only (NMEA): v_n_mps.z()
  // is then 0 and unknown, and only the horizontal velocity is fused.
  bool has_vertical_velocity = true;
  GpsFix fix = GpsFix::Single;
  // The receiver's time of validity on the GPS time scale (ns since
  // 1980-01-06), where the protocol gives one; the filter does not use it,
  // the daemon's NAV and NMEA outputs do (UTC = GPS - leap_s).
  bool has_gps_time = false;
  std::int64_t gps_time_ns = 0;
  int leap_s = 18;
  SampleFlags flags;
};

/// A three-axis magnetometer reading in the magnetometer's own axes (nT).
struct MagSample {
  std::int64_t t_ns = 0;
  Eigen::Vector3d B_m_nT = Eigen::Vector3d::Zero();
  // The sensor's own temperature, where its frames carry one (for the
  // status report; the filter does not use it).
  bool has_temperature = false;
  double temp_C = 0.0;
  SampleFlags flags;
};

}  // namespace navd
