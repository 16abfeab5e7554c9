// Equation 1 of Lorga et al. (the IMU error model), made concrete.
//
//   f_meas = b_a + M_a f_true + w_a,   M_a = I + diag(s_a) + N_a
//   w_meas = b_g + M_g w_true + w_g,   M_g = I + diag(s_g) + A_g
//
// The body frame *is* the accelerometer triad: body x is the accelerometer x
// axis and body y lies in the plane of the accelerometer x and y axes, so the
// triad's own orientation is attitude and only its 3 non-orthogonality terms
// remain, lower-triangular in N_a:
//   N_a = [0 0 0; n_yx 0 0; n_zx n_zy 0],   n_a = (n_yx, n_zx, n_zy).
// The gyro triad is misaligned relative to body by 6 small terms:
//   A_g = [0 g_xy g_xz; g_yx 0 g_yz; g_zx g_zy 0],
//   a_g = (g_xy, g_xz, g_yx, g_yz, g_zx, g_zy).
// Scale factors are written as deviations from one (s = 0 is a perfect axis).
// Units: biases in m/s^2 and rad/s; s, n and a are dimensionless.
#pragma once

#include <Eigen/Dense>

namespace navd {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct ImuErrors {
  Eigen::Vector3d b_a_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d s_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_g_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d s_g = Eigen::Vector3d::Zero();
  Vector6d a_g = Vector6d::Zero();
};

/// M_a = I + diag(s_a) + N_a.
inline Eigen::Matrix3d accel_matrix(const Eigen::Vector3d& s_a, const Eigen::Vector3d& n_a) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M.diagonal() += s_a;
  M(1, 0) = n_a(0);
  M(2, 0) = n_a(1);
  M(2, 1) = n_a(2);
  return M;
}

/// M_g = I + diag(s_g) + A_g.
inline Eigen::Matrix3d gyro_matrix(const Eigen::Vector3d& s_g, const Vector6d& a_g) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M.diagonal() += s_g;
  M(0, 1) = a_g(0);
  M(0, 2) = a_g(1);
  M(1, 0) = a_g(2);
  M(1, 2) = a_g(3);
  M(2, 0) = a_g(4);
  M(2, 1) = a_g(5);
  return M;
}

/// The sensor output of equation 1 without noise (used by the simulator).
inline Eigen::Vector3d apply_accel_errors(const ImuErrors& e, const Eigen::Vector3d& f_true) {
  return e.b_a_mps2 + accel_matrix(e.s_a, e.n_a) * f_true;
}
inline Eigen::Vector3d apply_gyro_errors(const ImuErrors& e, const Eigen::Vector3d& w_true) {
  return e.b_g_radps + gyro_matrix(e.s_g, e.a_g) * w_true;
}

}  // namespace navd
