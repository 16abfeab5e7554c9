// Everything the filter is told at construction. SI units and radians; the
// TOML loader (config/config_loader.h) converts from the units the config
// file names in its keys. The filter validates this in its constructor.
#pragma once

#include <Eigen/Dense>
#include <string>

#include "core/units.h"
#include "core/thermal_model.h"

namespace navd {

enum class BiasProcess { RandomWalk, GaussMarkov };
enum class MagMode { Off, Vector, Heading };
enum class AlignMode { Static, InMotion, Auto };
/// What an IMU sample's value stands for (docs/filter.md, "Sample timing"):
/// the rate at its time stamp (Instant: rates vary linearly between
/// samples), or the mean over the interval before the stamp (MeanBefore) or
/// after it (MeanAfter), held over that interval. Increments always cover an
/// interval: Instant is MeanBefore for them.
enum class SampleTiming { Instant, MeanBefore, MeanAfter };

/// Optional error-state blocks. Position, velocity and attitude are always on.
struct StateSelection {
  bool accel_bias = true;
  bool gyro_bias = true;
  bool accel_scale = false;
  bool accel_nonorth = false;
  bool gyro_scale = false;
  bool gyro_misalign = false;
  bool accel_temp = false;
  bool mag_bias = false;
  bool lever_arm = false;
  bool gps_time_offset = false;
  bool mount = false;  // IMU mounting pitch and yaw for the NHC (harmless without it: nothing observes them)
};

// The off-line calibration's own uncertainty as variances of the sensor-error
// states, in each block's order (docs/filter.md, "Initial covariance"; the
// runtime fills it from the calibration file's covariance). They add to the
// squares of ImuConfig's initial sigmas, which then stand for what changes
// after the calibration (turn-on repeatability, ageing). Zero for inputs that
// come already in physical units.
struct CalibrationPrior {
  Eigen::Vector3d accel_bias_var_mps2_2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_var_radps_2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_scale_var = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_nonorth_var = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_scale_var = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 1> gyro_misalign_var = Eigen::Matrix<double, 6, 1>::Zero();
};

struct ImuConfig {
  double rate_hz = 200.0;
  // Longer intervals between samples are not integrated: the delayed filter
  // coasts over them (docs/filter.md, "IMU gaps").
  double max_gap_s = 0.1;
  SampleTiming sample_timing = SampleTiming::Instant;
  Eigen::Matrix3d C_b_v = Eigen::Matrix3d::Identity();  // body (IMU) to vehicle
  double mount_sigma_rad = 3.0 * M_PI / 180.0;          // initial sigma of the mount states (pitch, yaw)
  double accel_vrw_mps_per_sqrts = 0.05 / 60.0;         // velocity random walk
  double gyro_arw_rad_per_sqrts = 0.1 * M_PI / 180.0 / 60.0;
  BiasProcess bias_process = BiasProcess::RandomWalk;
  double bias_tau_s = 3600.0;  // Gauss-Markov correlation time
  // Initial one-sigma of the sensor-error states and their process noise:
  // for a random walk the rate (unit/sqrt(s)); for Gauss-Markov the
  // steady-state sigma (unit).
  double accel_bias_sigma_mps2 = 1e-3 * kG0_mps2;
  double accel_bias_process = 0.01 * (kMilliG_mps2 / 60.0);  // 0.01 mg/sqrt(h)
  double gyro_bias_sigma_radps = 1.0 * M_PI / 180.0 / 3600.0;
  double gyro_bias_process = 0.01 * (M_PI / 180.0 / 3600.0 / 60.0);  // 0.01 deg/h/sqrt(h)
  double accel_scale_sigma = 1e-4;
  double accel_nonorth_sigma = 1e-4;
  double gyro_scale_sigma = 1e-4;
  double gyro_misalign_sigma = 1e-4;
  double param_process = 0.0;  // random-walk rate of scale and misalignment terms (1/sqrt(s))
  CalibrationPrior calibration_prior;
  // Accelerometer temperatures (the paper's 18-state set).
  double temp_initial_sigma_C = 1.0;
  double temp_process_C_per_sqrts = 0.05;
  double temp_sensor_sigma_C = 0.1;
  ThermalModel thermal;
};

struct GpsConfig {
  Eigen::Vector3d lever_arm_b_m = Eigen::Vector3d::Zero();  // antenna in body axes
  double lever_arm_sigma_m = 0.05;
  // The lever-arm state is a consider state (its sigma enters the
  // innovations, its value is not updated) until the vehicle has turned this
  // far since alignment: before, its fixes cannot tell it from the attitude.
  double lever_arm_turn_rad = M_PI;
  double time_offset_s = 0.0;  // initial value of the time-offset state (else a fixed correction)
  double time_offset_sigma_s = 0.01;
  bool fuse_velocity = true;
  // Chi-square gate: fixes above its quantile are rejected as outliers.
  double gate_probability = 0.999999999;
  // Fixes whose NIS is above this chi-square quantile (below the gate) are
  // fused down-weighted (Huber, filter/iekf.h); 0: off, a hard gate alone.
  double huber_probability = 0.9999;
  double reset_after_rejected_s = 5.0;  // reset position/velocity after this long rejected
  double min_sigma_m = 0.005;  // floor on the receiver's reported sigmas
  // Floors by fix class (above min_sigma_m): an RTK float, DGPS/SBAS or
  // single fix is never better than these, whatever the receiver reports.
  // Files without a fix column are Single.
  double min_sigma_rtk_float_m = 0.1;
  double min_sigma_differential_m = 0.5;
  double min_sigma_single_m = 0.0;
  // Receiver sigmas scaled by the innovations, and the covariance inflated
  // after a run of rejections (filter/gps_consistency.h).
  int consistency_window = 50;
  double sigma_scale_max = 10.0;
  double sigma_scale_max_rtk = 3.0;  // over a window of RTK (fixed or float) fixes only
  double noise_scale_max = 30.0;     // on the IMU's white-noise sigmas, for the excess beyond the receiver's
  int inflate_after_rejections = 3;
};

struct MagConfig {
  MagMode mode = MagMode::Vector;
  Eigen::Matrix3d C_m_b = Eigen::Matrix3d::Identity();  // magnetometer axes to body
  // Off-line calibration: B_m = soft_iron * B_true_m + hard_iron_nT.
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();
  Eigen::Vector3d hard_iron_nT = Eigen::Vector3d::Zero();
  double sigma_nT = 200.0;
  double heading_sigma_rad = 1.0 * M_PI / 180.0;
  double bias_sigma_nT = 200.0;   // initial sigma of the magnetometer bias state
  double bias_process_nT_per_sqrts = 0.0;
  double magnitude_gate_nT = 2000.0;  // reject when | |B| - |B_ref| | exceeds this
  double dip_gate_rad = 3.0 * M_PI / 180.0;
  double gate_probability = 0.9999;
  double fuse_rate_hz = 10.0;
};

struct ConstraintConfig {
  bool zupt = true;
  bool zaru = true;
  bool nhc = true;
  double zupt_sigma_mps = 0.01;
  double zaru_sigma_radps = 20.0 * (M_PI / 180.0 / 3600.0);  // 20 deg/h
  double nhc_sigma_mps = 0.05;
  double nhc_rate_hz = 10.0;
  double nhc_min_speed_mps = 1.0;  // constraint applied only while moving
  double nhc_gate_probability = 0.9999;  // chi-square gates of the pseudo-measurements
  double zupt_gate_probability = 0.9999;  // ZUPT and ZARU
  // Static detection over a window of IMU samples.
  double static_window_s = 0.5;
  double static_accel_std_mps2 = 0.05;
  double static_gyro_std_radps = 0.2 * M_PI / 180.0;
  double static_rate_radps = 0.05 * M_PI / 180.0;
  double static_gps_speed_mps = 0.05;
  double static_max_speed_mps = 0.02;  // the filter's speed, less 3 sigma, must be below
};

struct AlignConfig {
  AlignMode mode = AlignMode::Auto;
  double static_duration_s = 10.0;   // levelling window
  double min_speed_mps = 3.0;        // in-motion alignment from GPS velocity
  double roll_pitch_sigma_rad = 0.5 * M_PI / 180.0;
  double heading_sigma_rad = 2.0 * M_PI / 180.0;
  double position_sigma_m = 1.0;
  double velocity_sigma_mps = 0.1;
  // Where to align without GPS (a static start with the magnetometer):
  // latitude and longitude in degrees, height in m, as the config gives them.
  bool has_initial_position = false;
  Eigen::Vector3d initial_position_deg_deg_m = Eigen::Vector3d::Zero();
};

struct FilterOptions {
  int max_iterations = 3;              // 1 is the plain EKF
  double convergence_tol = 1e-5;       // on the iterate's change, in prior sigmas of each state
  double delay_horizon_s = 0.2;        // fusion runs this far behind the newest IMU sample
  double output_rate_hz = 200.0;
  Eigen::Vector3d output_point_b_m = Eigen::Vector3d::Zero();  // IMU centre by default
};

struct FilterConfig {
  StateSelection states;
  ImuConfig imu;
  GpsConfig gps;
  MagConfig mag;
  ConstraintConfig constraints;
  AlignConfig align;
  FilterOptions filter;
  // Reference field: a model name in the magnetic model directory, or a fixed
  // NED vector when fixed_field is true.
  std::string mag_model_name = "wmm2025";
  std::string mag_model_dir;  // empty: navd's installed data, then GeographicLib's path
  bool mag_fixed_field = false;
  Eigen::Vector3d mag_fixed_field_n_nT = Eigen::Vector3d::Zero();
  double decimal_year = 2026.95;  // date of the reference field
};

}  // namespace navd
