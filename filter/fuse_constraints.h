// Pseudo-measurements of a land vehicle and the temperature sensors:
//   ZUPT: v_e = 0 when static                                  (m/s, ECEF)
//   ZARU: w_eb_b = w_ib_b - C_b_e^T w_ie_e = 0 when static      (rad/s, body)
//   NHC:  the lateral and vertical components of C_b_v C_b_e^T v_e are 0
//         (Shin, "Estimation techniques for low-cost inertial navigation",
//         UCGE 20219, 2005, sec. 5.3.2), C_b_v = C_b_v_config Exp((0, pitch,
//         yaw)) with the mount states when they are on (KF-GINS's odometer/NHC
//         installation angles; Shin sec. 5.3.2 for why roll needs none)
//   temperature: the accelerometer temperature states against their sensors.
#pragma once

#include "filter/imu_correction.h"
#include "filter/measurement.h"

namespace navd {

class ZuptModel final : public IsotropicNoiseModel<3> {
 public:
  explicit ZuptModel(const StateLayout& L) : L_(L) {}
  void set(double sigma_mps) { set_sigma(sigma_mps); }
  MeasType type() const override { return MeasType::Zupt; }
  void evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const override;

 private:
  StateLayout L_;
};

class ZaruModel final : public IsotropicNoiseModel<3> {
 public:
  ZaruModel(const StateLayout& L, const ImuCorrector& imu) : L_(L), imu_(imu) {}
  /// w_raw_radps: the raw gyro output averaged over the static window.
  void set(const Eigen::Vector3d& w_raw_radps, double sigma_radps) {
    raw_.w_ib_b_radps = w_raw_radps;
    set_sigma(sigma_radps);
  }
  MeasType type() const override { return MeasType::Zaru; }
  void evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const override;

 private:
  StateLayout L_;
  const ImuCorrector& imu_;
  ImuSample raw_;
};

class NhcModel final : public IsotropicNoiseModel<2> {
 public:
  NhcModel(const StateLayout& L, const Eigen::Matrix3d& C_b_v) : L_(L), C_b_v_(C_b_v) {}
  void set(double sigma_mps) { set_sigma(sigma_mps); }
  MeasType type() const override { return MeasType::Nhc; }
  void evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const override;

 private:
  StateLayout L_;
  Eigen::Matrix3d C_b_v_;
};

class TemperatureModel final : public IsotropicNoiseModel<3> {
 public:
  explicit TemperatureModel(const StateLayout& L) : L_(L) {}
  void set(const Eigen::Vector3d& temp_C, double sigma_C) {
    z_ = temp_C;
    set_sigma(sigma_C);
  }
  MeasType type() const override { return MeasType::Temperature; }
  void evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const override;

 private:
  StateLayout L_;
  Eigen::Vector3d z_ = Eigen::Vector3d::Zero();
};

}  // namespace navd
