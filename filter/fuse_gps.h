// GPS position and velocity of the antenna, in ECEF, with the lever arm
// (rotation term included) and the GPS time offset:
//   r_a = r + C l + v (dt + dt_gps)
//   v_a = v + C (w_ib x l) - Omega_ie C l + a (dt + dt_gps)
// dt is the known gap between the measurement's time of validity and the
// filter state's time; dt_gps the estimated offset. Groves, 2nd ed., 14.3.1.
#pragma once

#include "filter/imu_correction.h"
#include "filter/measurement.h"

namespace navd {

class GpsPositionModel final : public MeasurementModel {
 public:
  explicit GpsPositionModel(const StateLayout& L) : L_(L) {}
  /// z: antenna position (m, ECEF) with covariance R_e; dt_s: t_valid - t_state.
  void set(const Eigen::Vector3d& r_a_e_m, const Eigen::Matrix3d& R_e, double dt_s) {
    z_ = r_a_e_m;
    R_ = R_e;
    dt_ = dt_s;
  }
  MeasType type() const override { return MeasType::GpsPos; }
  int dim() const override { return 3; }
  void evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const override;
  void noise(int row, MeasMatrix& R) const override { R.block<3, 3>(row, row) = R_; }
  double huber_nis() const override { return huber_nis_; }
  /// The NIS above which this fix is down-weighted (0: never).
  void set_huber_nis(double nis) { huber_nis_ = nis; }

 private:
  StateLayout L_;
  Eigen::Vector3d z_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
  double dt_ = 0.0;
  double huber_nis_ = 0.0;
};

class GpsVelocityModel final : public MeasurementModel {
 public:
  GpsVelocityModel(const StateLayout& L, const ImuCorrector& imu) : L_(L), imu_(imu) {}
  /// z: antenna velocity (m/s, ECEF) with covariance R_e; raw: the IMU sample
  /// at the state's time as rates (its rate gives the lever-arm rotation term);
  /// a_e: the state's acceleration (m/s^2, ECEF), for dt and the time offset.
  void set(const Eigen::Vector3d& v_a_e_mps, const Eigen::Matrix3d& R_e, double dt_s, const ImuSample& raw,
           const Eigen::Vector3d& a_e_mps2) {
    z_ = v_a_e_mps;
    R_ = R_e;
    dt_ = dt_s;
    raw_ = raw;
    a_e_ = a_e_mps2;
    horizontal_ = false;
  }
  /// After set(): fuse the north and east components only (the receiver
  /// gives no vertical velocity); C_n_e at the antenna.
  void set_horizontal_only(const Eigen::Matrix3d& C_n_e) {
    C_h_e_ = C_n_e.transpose().topRows<2>();
    horizontal_ = true;
  }
  MeasType type() const override { return MeasType::GpsVel; }
  int dim() const override { return horizontal_ ? 2 : 3; }
  void evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const override;
  void noise(int row, MeasMatrix& R) const override;
  double huber_nis() const override { return huber_nis_; }
  /// The NIS above which this fix is down-weighted (0: never).
  void set_huber_nis(double nis) { huber_nis_ = nis; }

 private:
  StateLayout L_;
  const ImuCorrector& imu_;
  double huber_nis_ = 0.0;
  Eigen::Vector3d z_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
  double dt_ = 0.0;
  ImuSample raw_;
  Eigen::Vector3d a_e_ = Eigen::Vector3d::Zero();
  bool horizontal_ = false;
  Eigen::Matrix<double, 2, 3> C_h_e_ = Eigen::Matrix<double, 2, 3>::Zero();
};

}  // namespace navd
