// The truth of every parameter a run drew (beyond the sensor errors of
// truth_sensors.csv), written to DIR/truth_params.json so that tests and
// users can compare estimates with it (docs/simulator.md).
#pragma once

#include <Eigen/Dense>
#include <cstddef>

#include "filter/imu_error_model.h"
#include "tools/sim/receiver_events.h"

namespace navd::sim {

struct DrawnParameters {
  double imu_time_offset_s = 0.0;  // IMU stamp - true (receiver) time
  std::size_t imu_dropped = 0;
  Eigen::Matrix3d C_imu_vehicle = Eigen::Matrix3d::Identity();  // IMU axes to vehicle axes
  Eigen::Vector3d lever_arm_imu_m = Eigen::Vector3d::Zero();     // true, IMU axes
  Eigen::Vector3d lever_arm_config_m = Eigen::Vector3d::Zero();  // what navd.toml says
  ImuErrors turn_on;  // turn-on biases and the equation-1 terms
  Eigen::Matrix3d gyro_g_sensitivity = Eigen::Matrix3d::Zero();  // rad/s per m/s^2
  double engine_hz = 0.0;
  Eigen::Matrix<double, 6, 2> engine_amplitude = Eigen::Matrix<double, 6, 2>::Zero();
  ReceiverEvents receiver;
};

}  // namespace navd::sim
