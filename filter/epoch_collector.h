// The measurements of one delayed epoch: the GPS fix, the magnetometer sample
// and the pseudo-measurements due at a delayed IMU sample, as measurement
// models with their chi-square gates, ready for the iterated update. It
// takes the due GPS and magnetometer samples out of the delay line, decimates
// the magnetometer to mag.fuse_rate_hz and the constraints to
// constraints.nhc_rate_hz, and applies the magnetometer's calibration and
// field gates. No allocation after construction.
#pragma once

#include <cstdint>

#include "filter/delay_line.h"
#include "filter/fuse_constraints.h"
#include "filter/fuse_gps.h"
#include "filter/fuse_mag.h"
#include "filter/imu_correction.h"
#include "filter/solution.h"
#include "filter/static_detector.h"

namespace navd {

class MagneticReference;

class EpochCollector {
 public:
  /// imu and mag_ref must outlive the collector; mag_ref may be null when the
  /// magnetometer is off.
  EpochCollector(const FilterConfig& cfg, const StateLayout& L, const ImuCorrector& imu,
                 const MagneticReference* mag_ref);

  /// What the collection reads and updates of the navigator's.
  struct Context {
    const FilterState& x;  // the delayed estimate at the epoch (the prior)
    const StateMatrix& P;
    DelayLine& delay;
    StaticDetector& statics;       // told the GPS speed
    earth::GravityCache& gravity;  // the delayed track's
    NavCounters& counters;         // late GPS, magnetometer gates
    std::int64_t previous_t_ns;    // the epoch before this one: a fix due at it or before is late
  };

  /// The models due at delayed IMU sample s, written to models and gates
  /// (room for kMaxModelsPerEpoch); returns how many.
  int collect(const ImuSample& s, const Context& ctx, const MeasurementModel** models, double* gates);
  /// Factor on the receiver's position variances (filter/gps_consistency.h).
  void set_gps_variance_scale(double k2) { gps_variance_scale_ = k2; }
  /// Factor on the receiver's velocity variances (the same rule, its own fixes).
  void set_gps_velocity_variance_scale(double k2) { gps_velocity_variance_scale_ = k2; }
  /// The GPS fix of the last collect(), if it had one (for the reset to GPS).
  const GpsSample& epoch_gps() const { return epoch_gps_; }
  /// B in body axes from a raw reading: C_m_b soft_iron^-1 (B_m - hard_iron).
  Eigen::Vector3d calibrated_mag_b(const MagSample& m) const;

 private:
  int collect_gps(const ImuSample& s, const Context& ctx, const MeasurementModel** models, double* gates);
  int collect_mag(const ImuSample& s, const Context& ctx, const MeasurementModel** models, double* gates);
  int collect_constraints(const ImuSample& s, const Context& ctx, const MeasurementModel** models, double* gates);
  const Eigen::Vector3d& reference_field_e(const Eigen::Vector3d& r_e_m, Eigen::Vector3d& B_ref_n);
  /// The raw rates and specific force averaged over kMotionWindow_s centred
  /// on s (the past ones kept here, the coming ones in the delay line).
  ImuSample centred_mean(const ImuSample& s, const DelayLine& delay) const;

  const FilterConfig& cfg_;
  const StateLayout& L_;
  const ImuCorrector& imu_;
  const MagneticReference* mag_ref_;
  const std::int64_t half_period_ns_;
  const Eigen::Matrix3d mag_cal_;  // C_m_b * soft_iron^-1

  GpsPositionModel gps_pos_;
  GpsVelocityModel gps_vel_;
  MagVectorModel mag_vec_;
  MagHeadingModel mag_head_;
  ZuptModel zupt_;
  ZaruModel zaru_;
  NhcModel nhc_;
  TemperatureModel temp_;
  const double gate_gps_pos_, gate_gps_vel_, gate_gps_vel_h_, gate_mag_vec_, gate_mag_head_, gate_nhc_, gate_zupt_;
  const double huber_gps_pos_, huber_gps_vel_, huber_gps_vel_h_;  // NIS above which fixes are down-weighted

  std::int64_t last_mag_fused_ns_ = INT64_MIN, last_constraint_ns_ = INT64_MIN;
  // The reference field at the last evaluation point, in NED and ECEF.
  Eigen::Vector3d ref_r_e_m_ = Eigen::Vector3d::Constant(1e30), ref_B_e_ = Eigen::Vector3d::Zero(),
                  ref_B_n_ = Eigen::Vector3d::Zero();
  bool gps_in_epoch_ = false;
  RingBuffer<ImuSample> past_;  // the last raw samples, s included, for centred_mean
  GpsSample epoch_gps_;
  double gps_variance_scale_ = 1.0;
  double gps_velocity_variance_scale_ = 1.0;
};

}  // namespace navd
