// A simulation scenario: where and when, how the vehicle moves (a list of
// smoothed motion segments) and the error levels of the simulated sensors.
// Scenario files are TOML (docs/simulator.md); every key names its unit and
// every key left out takes the default below (the `van` scenario's sensors).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/units.h"
#include "drivers/gps/gps_epoch.h"
#include "drivers/mag/mag_config.h"
#include "filter/earth.h"
#include "tools/sim/rough_levels.h"

namespace navd::sim {

/// One motion segment. The vehicle's speed (along body x), path heading and
/// path grade, and the body's pitch and roll relative to the path (suspension
/// dive, a tilted mount), each move from the previous segment's end value to
/// the target over the segment with smoothed-trapezoid rates (profile.h).
struct Segment {
  double duration_s = 0.0;
  double ramp_s = 0.0;          // rise/fall time of every channel's rate
  double speed_mps = 0.0;       // target speed at the end
  double yaw_change_rad = 0.0;  // heading change (positive: right turn)
  double grade_rad = 0.0;       // target path grade (positive: uphill)
  double pitch_rad = 0.0;       // target body pitch relative to the path
  double roll_rad = 0.0;        // target body roll
  std::string label;
};

struct Motion {
  Geodetic origin;  // site: origin of the local tangent frame
  double initial_yaw_rad = 0.0;
  std::vector<Segment> segments;
};

struct ImuLevels {
  double rate_hz = 200.0;
  // Turn-on biases: one draw per axis with this sigma, constant over the run.
  double gyro_bias_radps = 1.0 * M_PI / 180.0 / 3600.0;
  double accel_bias_mps2 = 1e-3 * kG0_mps2;
  // Bias instability: first-order Gauss-Markov, steady-state sigma and tau.
  double gyro_bias_instability_radps = 0.01 * M_PI / 180.0 / 3600.0;
  double accel_bias_instability_mps2 = 1e-5 * kG0_mps2;
  double bias_tau_s = 3600.0;
  double gyro_arw_rad_per_sqrts = 0.1 * M_PI / 180.0 / 60.0;
  double accel_vrw_mps_per_sqrts = 0.05 / 60.0;
  // Equation-1 terms: one draw per term with these sigmas.
  double accel_scale_sigma = 0.0;
  double accel_nonorth_sigma = 0.0;
  double gyro_scale_sigma = 0.0;
  double gyro_misalign_sigma = 0.0;
};

/// Accelerometer temperatures: T(t) = initial + warmup (1 - exp(-t/tau)), the
/// same on all three axes, read by sensors with white noise; the thermal bias
/// is b_T = sum_k c_k (T - reference)^k per axis (core/thermal_model.h).
struct TemperatureLevels {
  double initial_C = 20.0;
  double warmup_C = 0.0;
  double warmup_tau_s = 300.0;
  double sensor_sigma_C = 0.05;
  double reference_C = 20.0;
  Eigen::Matrix3d accel_coeff = Eigen::Matrix3d::Zero();  // row: axis, column: c1 c2 c3
};

struct GpsLevels {
  double rate_hz = 10.0;
  Eigen::Vector3d lever_arm_b_m{0.5, 0.0, -1.5};
  double sigma_horizontal_m = 0.02;
  double sigma_vertical_m = 0.04;
  double sigma_velocity_mps = 0.02;
  double latency_s = 0.05;
  int fix = 4;
  // No fix is written with a time of validity in [start, end) of any of these (s).
  std::vector<std::array<double, 2>> outages_s;
};

struct MagLevels {
  bool enabled = true;  // false: no magnetometer (mag.csv has no rows, [mag] mode off)
  double rate_hz = 50.0;
  Eigen::Matrix3d C_m_b = Eigen::Matrix3d::Identity();
  Eigen::Vector3d hard_iron_nT{3000.0, -2000.0, 500.0};
  // clang-format off
  Eigen::Matrix3d soft_iron = (Eigen::Matrix3d() << 1.03, 0.02, -0.01,
                                                    0.02, 0.97, 0.015,
                                                    -0.01, 0.015, 1.01).finished();
  // clang-format on
  double noise_nT = 20.0;
  double model_error_nT = 30.0;  // sigma per axis of the fixed reference-field error
};

/// How the simulated devices put their data on their transports: the raw
/// recording DIR/raw.navlog (docs/simulator.md).
struct RawLevels {
  bool enabled = true;  // false: no raw.navlog nor calibration.toml
  drv::gps::GpsProtocol gps_protocol = drv::gps::GpsProtocol::Novatel;  // nmea, ubx, novatel
  bool imu_can = false;  // the ADC card on CAN instead of Modbus
  drv::MagTransport mag_frames = drv::MagTransport::Serial;
  bool data_ready = true;  // the card's scan-start line is recorded
  bool pps = true;         // the receiver's PPS line is recorded
};

struct Scenario {
  std::string name;
  std::string description;
  double duration_s = 0.0;  // 0: the motion's length; longer: rest at the end
  double decimal_year = 2026.95;
  bool perfect = false;  // no sensor errors and no noise at all
  Motion motion;
  ImuLevels imu;
  TemperatureLevels temperature;
  GpsLevels gps;
  MagLevels mag;
  RawLevels raw;
  // Rough sensors and vehicle (rough_levels.h): all off unless set.
  MemsLevels mems;
  VibrationLevels vibration;
  VehicleLevels vehicle;
  ReceiverLevels receiver;
  UserConfigLevels user_config;
};

/// Parses scenario TOML text; `source` names it in errors. Throws
/// std::runtime_error "SOURCE:LINE: KEY: why" for a syntax error, an unknown
/// key, a key of the wrong type or a value out of range.
Scenario parse_scenario(std::string_view text, const std::string& source);

/// A built-in scenario by name ("van", "static", "thermal") or, when `name`
/// is not one, the scenario file at that path.
Scenario load_scenario(const std::string& name_or_path);

/// Replaces the scenario's motion (segments and initial yaw) by that of the
/// built-in scenario or scenario file `name_or_path` (navtool sim --trajectory).
void use_trajectory(Scenario& scenario, const std::string& name_or_path);

/// Names of the built-in scenarios.
std::vector<std::string> builtin_scenario_names();

}  // namespace navd::sim
