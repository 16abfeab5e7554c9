// Initial alignment: roll and pitch by levelling the accelerometers at rest,
// heading from the magnetometer (static), or heading from the GPS course once
// the vehicle moves (in motion), with the roll and pitch of the last static
// window when there was one. Pitch comes from the GPS vertical velocity only
// when the receiver measured it, never from differenced positions. Position
// from GPS; initial covariance from the configuration.
// Reference: Groves, 2nd ed., sec. 5.6 (levelling) and 6.1 (magnetic heading).
#pragma once

#include <cstdint>

#include "filter/filter_config.h"
#include "filter/filter_state.h"
#include "core/samples.h"

namespace navd {

class MagneticReference;

/// The filter's prior covariance at alignment, from the config's initial
/// sigmas: position, velocity and the sensor errors isotropic or per axis,
/// the attitude error rp_sigma in roll and pitch and align.heading_sigma_rad
/// in heading, rotated from NED to ECEF by C_n_e (the identity gives it in
/// NED, as the observability analysis scales by it).
void prior_covariance(const FilterConfig& cfg, const StateLayout& L, const Eigen::Matrix3d& C_n_e,
                      double rp_sigma, StateMatrix& P);

class Aligner {
 public:
  /// mag_ref may be null when the magnetometer is off.
  Aligner(const FilterConfig& cfg, const StateLayout& L, const MagneticReference* mag_ref);

  /// A raw IMU sample (thermally compensated when the filter has no
  /// temperature states) and whether the vehicle is at rest.
  void add_imu(const ImuSample& s, bool is_static);
  /// A calibrated magnetometer reading in body axes (nT).
  void add_mag(const Eigen::Vector3d& B_b_nT);
  void add_gps(const GpsSample& g);

  /// Tries to align at time t_ns; on success writes the initial state and
  /// covariance and returns true.
  bool align(std::int64_t t_ns, FilterState& x, StateMatrix& P);

 private:
  void correlate_with_time_offset(const Eigen::Vector3d& v_e, const Eigen::Vector3d& a_e, StateMatrix& P) const;

  FilterConfig cfg_;
  StateLayout L_;
  const MagneticReference* mag_ref_;
  Eigen::Vector3d sum_f_ = Eigen::Vector3d::Zero(), sum_B_ = Eigen::Vector3d::Zero();
  int n_f_ = 0, n_B_ = 0;
  // The level of the last static window at least static_duration_s long.
  bool have_level_ = false;
  double level_roll_ = 0.0, level_pitch_ = 0.0;
  // Position-only receivers: the fix the track velocity is differenced from
  // (a second back, so that position noise does not swamp it).
  bool have_base_ = false, derived_ = false;
  GpsSample base_;
  std::int64_t static_since_ns_ = -1, last_t_ns_ = 0;
  bool have_gps_ = false;
  GpsSample gps_;
  // The track's acceleration (m/s^2, NED) from the last two fixes with
  // velocity: the velocity's error for an error of the time offset.
  Eigen::Vector3d a_n_mps2_ = Eigen::Vector3d::Zero();
  bool have_temp_ = false;
  Eigen::Vector3d temp_C_ = Eigen::Vector3d::Zero();
};

}  // namespace navd
