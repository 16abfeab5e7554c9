// Field-by-field comparison of two NavdConfigs, written out by hand (not from
// the loader's schema) so that a member the schema forgets shows up.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <string>
#include <vector>

#include "config/config_loader.h"

namespace navd::test {

class ConfigDiff {
 public:
  /// Rotation matrices are compared to rot_tol (they pass through roll, pitch,
  /// yaw in the file), doubles to the relative tolerance rel_tol, everything
  /// else exactly.
  ConfigDiff(const NavdConfig& a, const NavdConfig& b, double rot_tol = 0.0, double rel_tol = 0.0)
      : rot_tol_(rot_tol), rel_tol_(rel_tol) {
    const FilterConfig &x = a.filter, &y = b.filter;
#define NAVD_EQ(m) eq(#m, x.m, y.m)
    NAVD_EQ(states.accel_bias), NAVD_EQ(states.gyro_bias), NAVD_EQ(states.accel_scale);
    NAVD_EQ(states.accel_nonorth), NAVD_EQ(states.gyro_scale), NAVD_EQ(states.gyro_misalign);
    NAVD_EQ(states.accel_temp), NAVD_EQ(states.mag_bias), NAVD_EQ(states.lever_arm);
    NAVD_EQ(states.gps_time_offset), NAVD_EQ(states.mount), NAVD_EQ(imu.mount_sigma_rad),
    NAVD_EQ(gps.lever_arm_turn_rad);
    NAVD_EQ(imu.rate_hz), NAVD_EQ(imu.max_gap_s), NAVD_EQ(imu.accel_vrw_mps_per_sqrts);
    NAVD_EQ(imu.gyro_arw_rad_per_sqrts), NAVD_EQ(imu.bias_process), NAVD_EQ(imu.bias_tau_s);
    NAVD_EQ(imu.accel_bias_sigma_mps2), NAVD_EQ(imu.accel_bias_process);
    NAVD_EQ(imu.gyro_bias_sigma_radps), NAVD_EQ(imu.gyro_bias_process);
    NAVD_EQ(imu.accel_scale_sigma), NAVD_EQ(imu.accel_nonorth_sigma), NAVD_EQ(imu.gyro_scale_sigma);
    NAVD_EQ(imu.gyro_misalign_sigma), NAVD_EQ(imu.param_process);
    NAVD_EQ(imu.temp_initial_sigma_C), NAVD_EQ(imu.temp_process_C_per_sqrts);
    NAVD_EQ(imu.temp_sensor_sigma_C), NAVD_EQ(imu.thermal.T_ref_C), NAVD_EQ(imu.thermal.order);
    NAVD_EQ(imu.thermal.c);
    NAVD_EQ(gps.lever_arm_b_m), NAVD_EQ(gps.lever_arm_sigma_m), NAVD_EQ(gps.time_offset_sigma_s);
    NAVD_EQ(gps.fuse_velocity), NAVD_EQ(gps.gate_probability), NAVD_EQ(gps.huber_probability), NAVD_EQ(gps.reset_after_rejected_s);
    NAVD_EQ(gps.min_sigma_m);
    NAVD_EQ(mag.mode), NAVD_EQ(mag.soft_iron), NAVD_EQ(mag.hard_iron_nT), NAVD_EQ(mag.sigma_nT);
    NAVD_EQ(mag.heading_sigma_rad), NAVD_EQ(mag.bias_sigma_nT);
    NAVD_EQ(mag.bias_process_nT_per_sqrts);
    NAVD_EQ(mag.magnitude_gate_nT), NAVD_EQ(mag.dip_gate_rad), NAVD_EQ(mag.gate_probability);
    NAVD_EQ(mag.fuse_rate_hz);
    NAVD_EQ(constraints.zupt), NAVD_EQ(constraints.zaru), NAVD_EQ(constraints.nhc);
    NAVD_EQ(constraints.zupt_sigma_mps), NAVD_EQ(constraints.zaru_sigma_radps);
    NAVD_EQ(constraints.nhc_sigma_mps), NAVD_EQ(constraints.nhc_rate_hz);
    NAVD_EQ(constraints.nhc_min_speed_mps), NAVD_EQ(constraints.static_window_s);
    NAVD_EQ(constraints.nhc_gate_probability), NAVD_EQ(constraints.zupt_gate_probability);
    NAVD_EQ(constraints.static_accel_std_mps2), NAVD_EQ(constraints.static_gyro_std_radps);
    NAVD_EQ(constraints.static_gps_speed_mps), NAVD_EQ(constraints.static_rate_radps);
    NAVD_EQ(constraints.static_max_speed_mps);
    NAVD_EQ(align.mode), NAVD_EQ(align.static_duration_s), NAVD_EQ(align.min_speed_mps);
    NAVD_EQ(align.roll_pitch_sigma_rad), NAVD_EQ(align.heading_sigma_rad);
    NAVD_EQ(align.position_sigma_m), NAVD_EQ(align.velocity_sigma_mps);
    NAVD_EQ(align.has_initial_position);
    NAVD_EQ(align.initial_position_deg_deg_m);
    NAVD_EQ(filter.max_iterations), NAVD_EQ(filter.convergence_tol);
    NAVD_EQ(filter.delay_horizon_s);
    NAVD_EQ(filter.output_rate_hz), NAVD_EQ(filter.output_point_b_m);
    NAVD_EQ(mag_model_name), NAVD_EQ(mag_model_dir), NAVD_EQ(mag_fixed_field);
    NAVD_EQ(mag_fixed_field_n_nT), NAVD_EQ(decimal_year);
#undef NAVD_EQ
    rotation("imu.C_b_v", x.imu.C_b_v, y.imu.C_b_v);
    rotation("mag.C_m_b", x.mag.C_m_b, y.mag.C_m_b);
    eq("output.covariance", a.output.covariance, b.output.covariance);
    eq("output.nis_log", a.output.nis_log, b.output.nis_log);
    compare_udp(a.output.udp, b.output.udp);
    compare_devices(a.devices, b.devices);
    compare_daemon(a.daemon, b.daemon);
  }

  /// Names of the members that differ.
  const std::vector<std::string>& differences() const { return diffs_; }
  /// How many members were compared.
  int fields() const { return fields_; }

 private:
  void compare_udp(const UdpOutputConfig& x, const UdpOutputConfig& y) {
#define NAVD_EQ(m) eq("output.udp." #m, x.m, y.m)
    NAVD_EQ(nav.destinations), NAVD_EQ(nav.rate_hz), NAVD_EQ(status.destinations);
    NAVD_EQ(status.rate_hz), NAVD_EQ(nmea.destinations), NAVD_EQ(nmea.rate_hz);
    NAVD_EQ(multicast_ttl), NAVD_EQ(multicast_loop), NAVD_EQ(multicast_interface);
    NAVD_EQ(device), NAVD_EQ(nmea_talker);
#undef NAVD_EQ
  }

  void compare_daemon(const DaemonConfig& x, const DaemonConfig& y) {
#define NAVD_EQ(m) eq("daemon." #m, x.m, y.m)
#define NAVD_THREAD(t) NAVD_EQ(threads.t.priority), NAVD_EQ(threads.t.cpus)
    NAVD_EQ(threads.mlockall);
    NAVD_THREAD(filter), NAVD_THREAD(imu), NAVD_THREAD(gps), NAVD_THREAD(mag), NAVD_THREAD(recorder);
    NAVD_EQ(recording.enabled), NAVD_EQ(recording.directory), NAVD_EQ(recording.flush_interval_s);
    NAVD_EQ(recording.max_file_bytes), NAVD_EQ(recording.max_file_s), NAVD_EQ(recording.min_free_bytes);
    NAVD_EQ(recording.queue_bytes);
    NAVD_EQ(state.file), NAVD_EQ(state.save_interval_s), NAVD_EQ(state.covariance_inflation);
    NAVD_EQ(log_level);
#undef NAVD_THREAD
#undef NAVD_EQ
  }

  // The members the [*.device] keys set; the ones derived from other keys
  // (use_data_ready, thermal_in_filter, the magnetometer's line) are not keys.
  void compare_devices(const DevicesConfig& x, const DevicesConfig& y) {
#define NAVD_EQ(m) eq(#m, x.m, y.m)
#define NAVD_LINK(l)                                                                        \
  NAVD_EQ(l.kind), NAVD_EQ(l.path), NAVD_EQ(l.line.baud), NAVD_EQ(l.line.data_bits);         \
  NAVD_EQ(l.line.parity), NAVD_EQ(l.line.stop_bits), NAVD_EQ(l.flow), NAVD_EQ(l.host);       \
  NAVD_EQ(l.port), NAVD_EQ(l.unit), NAVD_EQ(l.response_timeout_s), NAVD_EQ(l.poll_rate_hz); \
  NAVD_EQ(l.interface)
#define NAVD_EDGE(e) NAVD_EQ(e.enabled), NAVD_EQ(e.chip), NAVD_EQ(e.line)
    NAVD_LINK(imu_link);
    NAVD_LINK(gps_link);
    NAVD_LINK(mag_link);
    NAVD_EDGE(imu_data_ready);
    NAVD_EDGE(gps_pps);
    NAVD_EQ(imu_calibration_file);
    NAVD_EQ(imu.card_stream), NAVD_EQ(imu.can_base_id), NAVD_EQ(imu.model);
    NAVD_EQ(imu.strict_device_id), NAVD_EQ(imu.scan_rate_hz), NAVD_EQ(imu.full_scale_V);
    NAVD_EQ(imu.channel_period_s), NAVD_EQ(imu.scan_start_offset_s), NAVD_EQ(imu.ring_size);
    NAVD_EQ(imu.read_latency_s), NAVD_EQ(imu.clock_leak_ppm), NAVD_EQ(imu.gyro_channel);
    NAVD_EQ(imu.accel_channel), NAVD_EQ(imu.accel_temp_channel), NAVD_EQ(imu.gyro_temp_channel);
    NAVD_EQ(imu.scan_order), NAVD_EQ(imu.data_ready_stream);
    NAVD_EQ(gps.gps_stream), NAVD_EQ(gps.protocol), NAVD_EQ(gps.leap_seconds);
    NAVD_EQ(gps.latency_s), NAVD_EQ(gps.clock_window), NAVD_EQ(gps.default_sigma_h_m);
    NAVD_EQ(gps.default_sigma_up_m), NAVD_EQ(gps.default_sigma_v_mps), NAVD_EQ(gps.min_fix);
    NAVD_EQ(gps.hunt_bauds), NAVD_EQ(gps.setup), NAVD_EQ(gps.rate_hz), NAVD_EQ(gps.ubx_port);
    NAVD_EQ(gps.novatel_port), NAVD_EQ(gps.pps_stream), NAVD_EQ(gps.pps_rising);
    NAVD_EQ(mag.transport), NAVD_EQ(mag.stream), NAVD_EQ(mag.latency_ns), NAVD_EQ(mag.range_nT);
    NAVD_EQ(mag.modbus.first_register), NAVD_EQ(mag.modbus.channels), NAVD_EQ(mag.modbus.coding);
    NAVD_EQ(mag.modbus.full_scale_V), NAVD_EQ(mag.modbus.scale_nT_per_V);
    NAVD_EQ(mag.modbus.offset_nT), NAVD_EQ(mag.modbus.temperature_C_per_V);
    NAVD_EQ(mag.modbus.temperature_offset_C), NAVD_EQ(mag.can.base_id), NAVD_EQ(mag.can.extended);
#undef NAVD_EDGE
#undef NAVD_LINK
#undef NAVD_EQ
  }

  template <class T>
  void eq(const char* name, const T& a, const T& b) {
    ++fields_;
    if (!same(a, b)) diffs_.push_back(name);
  }
  template <class T>
  bool same(const T& a, const T& b) const {
    if constexpr (std::is_base_of_v<Eigen::MatrixBase<T>, T>)
      return ((a - b).array().abs() <= rel_tol_ * a.array().abs().max(b.array().abs())).all();
    else if constexpr (std::is_floating_point_v<T>)
      return std::abs(a - b) <= rel_tol_ * std::max(std::abs(a), std::abs(b));
    else
      return a == b;
  }
  void rotation(const char* name, const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    ++fields_;
    if (!((a - b).cwiseAbs().maxCoeff() <= rot_tol_)) diffs_.push_back(name);
  }

  double rot_tol_, rel_tol_;
  int fields_ = 0;
  std::vector<std::string> diffs_;
};

}  // namespace navd::test
