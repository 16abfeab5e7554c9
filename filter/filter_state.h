// The filter's nominal (total) state and the error-state algebra on it.
//
// Error convention: x_true = x_est (+) dx, additive for every block except
// attitude, which is a left perturbation in ECEF: C_true = Exp(psi) C_est.
#pragma once

#include "filter/imu_error_model.h"
#include "filter/state_layout.h"
#include "filter/strapdown.h"

namespace navd {

struct FilterState {
  NavState nav;
  ImuErrors imu;
  Eigen::Vector3d temp_a_C = Eigen::Vector3d::Constant(20.0);
  Eigen::Vector3d mag_bias_b_nT = Eigen::Vector3d::Zero();
  Eigen::Vector3d lever_arm_b_m = Eigen::Vector3d::Zero();
  double gps_time_offset_s = 0.0;
  // The IMU's mounting beyond the config's body_to_vehicle rotation, as the
  // rotation vector (0, pitch, yaw) a: C_b_v = C_b_v_config Exp(a). Roll
  // about the vehicle's x axis leaves both NHC components zero: no state.
  Eigen::Vector2d mount_py_rad = Eigen::Vector2d::Zero();
};

/// x (+) dx over the active blocks of the layout.
FilterState boxplus(const FilterState& x, const StateVector& dx, const StateLayout& L);

/// a (-) b: the error state dx with b (+) dx == a (attitude by the SO(3) log).
StateVector boxminus(const FilterState& a, const FilterState& b, const StateLayout& L);

/// The values of one additive block of x (block_size(b) of them) into out.
/// Attitude is not additive: asking for it writes nothing.
void block_values(const FilterState& x, Block b, double* out);

/// Every additive state of block b (block_size(b) values) of x from v.
void set_block_values(FilterState& x, Block b, const double* v);

/// Left Jacobian of SO(3): Exp(phi + e) ~= Exp(J_l(phi) e) Exp(phi).
/// Barfoot, "State Estimation for Robotics", eq. 7.77.
Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& phi);

}  // namespace navd
