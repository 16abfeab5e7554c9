// The config schema (docs/config.md) as one list, shared by the reader, the
// writer and the known-key list so that they cannot disagree. Internal to
// navconfig.
//
// visit_schema(v, config) calls, in file order, v.section(name, comment) and
// per key one of v.flag / number / integer / text / choice / vec3 / rotation /
// matrix3 / optional_vec3 / thermal / int_list / text_list / seconds_ns with the key, a
// reference to the member it sets (const when writing) and, for numbers, the
// factor from the file's unit to SI; integers and integer lists with their range.
#pragma once

#include <array>

#include "config/daemon_schema.h"
#include "config/device_schema.h"
#include "config/output_schema.h"
#include "config/schema_types.h"

namespace navd::config_detail {

constexpr std::array<Choice<BiasProcess>, 2> kBiasProcess{
    {{"random_walk", BiasProcess::RandomWalk}, {"gauss_markov", BiasProcess::GaussMarkov}}};
constexpr std::array<Choice<MagMode>, 3> kMagMode{
    {{"vector", MagMode::Vector}, {"heading", MagMode::Heading}, {"off", MagMode::Off}}};
constexpr std::array<Choice<SampleTiming>, 3> kSampleTiming{{{"instant", SampleTiming::Instant},
                                                             {"mean_before", SampleTiming::MeanBefore},
                                                             {"mean_after", SampleTiming::MeanAfter}}};
constexpr std::array<Choice<AlignMode>, 3> kAlignMode{{{"static", AlignMode::Static},
                                                       {"in_motion", AlignMode::InMotion},
                                                       {"auto", AlignMode::Auto}}};

template <class V, class Config>
void visit_schema(V& v, Config& c) {
  auto& s = c.filter.states;
  v.section("states", "optional error states; position, velocity and attitude are always on");
  v.flag("accel_bias", s.accel_bias, "accelerometer biases (3)");
  v.flag("gyro_bias", s.gyro_bias, "gyro biases (3)");
  v.flag("accel_scale", s.accel_scale, "accelerometer scale-factor deviations (3)");
  v.flag("accel_nonorth", s.accel_nonorth, "accelerometer non-orthogonality (3)");
  v.flag("gyro_scale", s.gyro_scale, "gyro scale-factor deviations (3)");
  v.flag("gyro_misalign", s.gyro_misalign, "gyro misalignments (6)");
  v.flag("accel_temp", s.accel_temp, "accelerometer temperatures (3)");
  v.flag("mag_bias", s.mag_bias, "residual magnetometer bias, body axes (3)");
  v.flag("lever_arm", s.lever_arm, "GPS antenna lever arm (3)");
  v.flag("gps_time_offset", s.gps_time_offset, "GPS time-of-validity offset (1)");
  v.flag("mount", s.mount, "IMU mounting pitch and yaw about body_to_vehicle_rpy_deg, for the NHC (2)");

  auto& imu = c.filter.imu;
  v.section("imu", "inertial sensor");
  v.number("rate_hz", imu.rate_hz, kSI, Range::Positive, "nominal sample rate");
  v.number("max_gap_s", imu.max_gap_s, kSI, Range::Positive,
           "a longer interval between samples is coasted over, not integrated");
  v.choice("sample_timing", imu.sample_timing, kSampleTiming,
           "instant, mean_before or mean_after: a sample's value at its stamp or the mean over the interval before/after it");
  v.rotation("body_to_vehicle_rpy_deg", imu.C_b_v, "IMU body axes to vehicle axes");
  v.number("body_to_vehicle_sigma_deg", imu.mount_sigma_rad, kDeg, Range::NonNegative,
           "initial sigma of the mount state's pitch and yaw");
  v.number("gyro_arw_deg_per_sqrt_h", imu.gyro_arw_rad_per_sqrts, kDegPerSqrtH,
           Range::NonNegative, "angle random walk");
  v.number("accel_vrw_mps_per_sqrt_h", imu.accel_vrw_mps_per_sqrts, kPerSqrtH, Range::NonNegative,
           "velocity random walk");
  v.choice("bias_process", imu.bias_process, kBiasProcess, "random_walk or gauss_markov");
  v.number("bias_tau_s", imu.bias_tau_s, kSI, Range::Positive, "Gauss-Markov correlation time");
  // The process value is a drift rate for a random walk, a steady-state sigma
  // for Gauss-Markov: its unit, hence its conversion, follows bias_process.
  const bool rw = imu.bias_process == BiasProcess::RandomWalk;
  v.number("gyro_bias_sigma_deg_per_h", imu.gyro_bias_sigma_radps, kDegPerH, Range::NonNegative,
           "initial sigma of the gyro bias");
  v.number("gyro_bias_process_deg_per_h", imu.gyro_bias_process,
           rw ? kDegPerHPerSqrtH : kDegPerH, Range::NonNegative,
           "random_walk: deg/h/sqrt(h); gauss_markov: steady-state sigma, deg/h");
  v.number("accel_bias_sigma_mg", imu.accel_bias_sigma_mps2, kMilliG, Range::NonNegative,
           "initial sigma of the accelerometer bias");
  v.number("accel_bias_process_mg", imu.accel_bias_process, rw ? kMilliGPerSqrtH : kMilliG,
           Range::NonNegative, "random_walk: mg/sqrt(h); gauss_markov: steady-state sigma, mg");
  v.number("accel_scale_sigma_ppm", imu.accel_scale_sigma, kMicro, Range::NonNegative,
           "initial sigma of accelerometer scale deviations");
  v.number("accel_nonorth_sigma_urad", imu.accel_nonorth_sigma, kMicro, Range::NonNegative,
           "initial sigma of accelerometer non-orthogonality");
  v.number("gyro_scale_sigma_ppm", imu.gyro_scale_sigma, kMicro, Range::NonNegative,
           "initial sigma of gyro scale deviations");
  v.number("gyro_misalign_sigma_urad", imu.gyro_misalign_sigma, kMicro, Range::NonNegative,
           "initial sigma of gyro misalignments");
  v.number("param_process_ppm_per_sqrt_h", imu.param_process, kMicroPerSqrtH,
           Range::NonNegative, "random walk of the scale and misalignment states (ppm, urad)");
  v.number("temp_initial_sigma_C", imu.temp_initial_sigma_C, kSI, Range::NonNegative,
           "initial sigma of the temperature states");
  v.number("temp_process_C_per_sqrt_s", imu.temp_process_C_per_sqrts, kSI, Range::NonNegative,
           "random walk of the temperature states");
  v.number("temp_sensor_sigma_C", imu.temp_sensor_sigma_C, kSI, Range::NonNegative,
           "temperature-sensor noise");

  v.section("imu.thermal", "accelerometer bias vs temperature: c1 dT + c2 dT^2 + c3 dT^3");
  v.number("reference_C", imu.thermal.T_ref_C, kSI, Range::Any, "T_ref");
  v.thermal("accel_coeff_mps2", imu.thermal, "rows x, y, z of [c1, c2, c3] (m/s^2 per degC^k)");

  auto& gps = c.filter.gps;
  v.section("gps", "GPS receiver");
  v.vec3("lever_arm_b_m", gps.lever_arm_b_m, "antenna position in body axes from the IMU centre");
  v.number("lever_arm_sigma_m", gps.lever_arm_sigma_m, kSI, Range::NonNegative,
           "initial sigma of the lever-arm state");
  v.number("lever_arm_turn_deg", gps.lever_arm_turn_rad, kDeg, Range::NonNegative,
           "the lever-arm state is held (a consider state) until the vehicle has turned this far");
  v.number("time_offset_s", gps.time_offset_s, kSI, Range::Any,
           "a fix stamped t is valid at IMU time t + this: the time-offset state's start, or a fixed correction");
  v.number("time_offset_sigma_s", gps.time_offset_sigma_s, kSI, Range::NonNegative,
           "initial sigma of the time-offset state");
  v.flag("time_offset_search", c.reprocess.time_offset_search,
         "reprocessing a recording: the offset it shows starts the time-offset state, or corrects time_offset_s");
  v.flag("fuse_velocity", gps.fuse_velocity, "fuse GPS velocity with position");
  v.number("gate_probability", gps.gate_probability, kSI, Range::Probability,
           "chi-square gate on the innovations");
  v.number("huber_probability", gps.huber_probability, kSI, Range::NonNegative,
           "fixes whose NIS is above this chi-square quantile are fused down-weighted (Huber); 0: off");
  v.number("reset_after_rejected_s", gps.reset_after_rejected_s, kSI, Range::Positive,
           "reset position and velocity to GPS after rejecting it this long");
  v.number("min_sigma_m", gps.min_sigma_m, kSI, Range::NonNegative,
           "floor on the receiver's reported position sigma");
  v.number("min_sigma_rtk_float_m", gps.min_sigma_rtk_float_m, kSI, Range::NonNegative,
           "floor on the position sigma of an RTK float fix");
  v.number("min_sigma_differential_m", gps.min_sigma_differential_m, kSI, Range::NonNegative,
           "floor on the position sigma of a DGPS/SBAS fix");
  v.number("min_sigma_single_m", gps.min_sigma_single_m, kSI, Range::NonNegative,
           "floor on the position sigma of a single (or unclassified) fix");
  v.integer("consistency_window", gps.consistency_window, 0, 100000,
            "fixes per innovation-consistency test that scales the receiver's sigmas (0: face value)");
  v.number("sigma_scale_max", gps.sigma_scale_max, kSI, Range::Positive,
           "largest factor on the receiver's sigmas from the innovations");
  v.number("sigma_scale_max_rtk", gps.sigma_scale_max_rtk, kSI, Range::Positive,
           "the same over a window of RTK (fixed or float) fixes only");
  v.number("noise_scale_max", gps.noise_scale_max, kSI, Range::Positive,
           "largest factor on the IMU's white-noise sigmas for the innovations' excess the receiver's may not take (1: never)");
  v.integer("inflate_after_rejections", gps.inflate_after_rejections, 0, 100000,
            "consecutive rejected fixes that inflate the position, velocity and attitude covariance (0: never)");

  auto& mag = c.filter.mag;
  v.section("mag", "magnetometer");
  v.choice("mode", mag.mode, kMagMode, "vector (three-axis field), heading, or off");
  v.rotation("mag_to_body_rpy_deg", mag.C_m_b, "magnetometer axes to body axes");
  v.vec3("hard_iron_nT", mag.hard_iron_nT, "calibration: B_meas = soft_iron * B_true + hard_iron");
  v.matrix3("soft_iron", mag.soft_iron, "3x3 rows, same equation");
  v.number("sigma_nT", mag.sigma_nT, kSI, Range::NonNegative, "measurement sigma per axis");
  v.number("heading_sigma_deg", mag.heading_sigma_rad, kDeg, Range::NonNegative,
           "heading-only mode");
  v.number("bias_sigma_nT", mag.bias_sigma_nT, kSI, Range::NonNegative,
           "initial sigma of the mag-bias state");
  v.number("bias_process_nT_per_sqrt_s", mag.bias_process_nT_per_sqrts, kSI, Range::NonNegative,
           "random walk of the mag-bias state");
  v.number("magnitude_gate_nT", mag.magnitude_gate_nT, kSI, Range::Positive,
           "reject when |B| differs from the reference by more");
  v.number("dip_gate_deg", mag.dip_gate_rad, kDeg, Range::Positive,
           "reject when the dip differs from the reference by more");
  v.number("gate_probability", mag.gate_probability, kSI, Range::Probability, "chi-square gate");
  v.number("fuse_rate_hz", mag.fuse_rate_hz, kSI, Range::Positive, "magnetometer fusion rate");

  v.section("mag.reference", "reference Earth field (docs/magnetic.md)");
  v.text("model", c.filter.mag_model_name, "GeographicLib magnetic model name");
  v.text("model_dir", c.filter.mag_model_dir, "empty: navd's data dir, then GeographicLib's path");
  v.optional_vec3("fixed_field_ned_nT", c.filter.mag_fixed_field, c.filter.mag_fixed_field_n_nT,
                  "when given, this fixed local field instead of the model");
  v.number("decimal_year", c.filter.decimal_year, kSI, Range::Any,
           "date at which the model is evaluated");

  auto& con = c.filter.constraints;
  v.section("constraints", "pseudo-measurements");
  v.flag("zupt", con.zupt, "zero-velocity update when static");
  v.flag("zaru", con.zaru, "zero-angular-rate update when static");
  v.flag("nhc", con.nhc, "non-holonomic constraint");
  v.number("zupt_sigma_mps", con.zupt_sigma_mps, kSI, Range::Positive,
           "zero-velocity update sigma");
  v.number("zaru_sigma_deg_per_h", con.zaru_sigma_radps, kDegPerH, Range::Positive,
           "zero-angular-rate update sigma");
  v.number("nhc_sigma_mps", con.nhc_sigma_mps, kSI, Range::Positive,
           "lateral and vertical velocity sigma");
  v.number("nhc_rate_hz", con.nhc_rate_hz, kSI, Range::Positive, "NHC update rate");
  v.number("nhc_min_speed_mps", con.nhc_min_speed_mps, kSI, Range::NonNegative,
           "apply the NHC only above this speed");
  v.number("nhc_gate_probability", con.nhc_gate_probability, kSI, Range::Probability,
           "chi-square gate of the NHC");
  v.number("zupt_gate_probability", con.zupt_gate_probability, kSI, Range::Probability,
           "chi-square gate of ZUPT and ZARU");
  v.number("static_window_s", con.static_window_s, kSI, Range::Positive, "static detection window");
  v.number("static_accel_std_mps2", con.static_accel_std_mps2, kSI, Range::Positive,
           "static when the window's accelerometer std is below");
  v.number("static_gyro_std_deg_per_s", con.static_gyro_std_radps, kDeg, Range::Positive,
           "and the gyro std is below");
  v.number("static_rate_deg_per_s", con.static_rate_radps, kDeg, Range::Positive,
           "and the mean rotation rate is below");
  v.number("static_gps_speed_mps", con.static_gps_speed_mps, kSI, Range::Positive,
           "and the GPS speed, less 3 sigma of its noise, is below");
  v.number("static_max_speed_mps", con.static_max_speed_mps, kSI, Range::Positive,
           "and the filter's own speed, less 3 sigma, is below");

  auto& al = c.filter.align;
  v.section("alignment", "initial alignment");
  v.choice("mode", al.mode, kAlignMode, "static, in_motion, or auto");
  v.number("static_duration_s", al.static_duration_s, kSI, Range::Positive, "levelling window");
  v.number("min_speed_mps", al.min_speed_mps, kSI, Range::Positive, "in-motion alignment speed");
  v.number("roll_pitch_sigma_deg", al.roll_pitch_sigma_rad, kDeg, Range::Positive,
           "initial roll and pitch sigma");
  v.number("heading_sigma_deg", al.heading_sigma_rad, kDeg, Range::Positive,
           "initial heading sigma");
  v.number("position_sigma_m", al.position_sigma_m, kSI, Range::Positive,
           "initial position sigma");
  v.number("velocity_sigma_mps", al.velocity_sigma_mps, kSI, Range::Positive,
           "initial velocity sigma");
  v.optional_vec3("initial_position", al.has_initial_position, al.initial_position_deg_deg_m,
                  "[lat_deg, lon_deg, h_m]: align here when there is no GPS fix");

  auto& f = c.filter.filter;
  v.section("filter", "iterated EKF");
  v.integer("max_iterations", f.max_iterations, 1, 1000000, "IEKF iterations (1 = plain EKF)");
  v.number("convergence_tol", f.convergence_tol, kSI, Range::Positive,
           "stop iterating when no state's step exceeds this many of its prior sigmas");
  v.number("delay_horizon_s", f.delay_horizon_s, kSI, Range::NonNegative,
           "fusion lag behind the newest IMU sample; must exceed the GPS latency");

  v.section("output", "solution output");
  v.number("rate_hz", f.output_rate_hz, kSI, Range::Positive, "solution rate");
  v.vec3("point_b_m", f.output_point_b_m, "output point in body axes");
  v.flag("covariance", c.output.covariance, "add the covariance to solution.csv");
  v.text("nis_log", c.output.nis_log, "per-update normalised innovations file (empty: none)");
  visit_outputs(v, c);

  visit_devices(v, c);
  visit_daemon(v, c);
}

}  // namespace navd::config_detail
