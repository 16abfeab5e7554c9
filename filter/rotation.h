// Rotations on SO(3): skew matrices, the exponential and logarithm maps,
// and aerospace Euler angles.
//
// Conventions used throughout navd:
// - A rotation named C_a_b (or q_a_b) takes a vector's coordinates in frame a
//   to coordinates in frame b: v_b = C_a_b * v_a.
// - Euler angles are yaw-pitch-roll (z-y-x), body to local NED:
//   C_b_n = Rz(yaw) * Ry(pitch) * Rx(roll)   (Titterton & Weston, sec. 3.6).
// - Attitude errors are left (global-frame) perturbations:
//   C_true = Exp(psi) * C_est, with psi resolved in the frame C maps into.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace navd {

/// [v x]: the matrix with skew(a) * b == a.cross(b).
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(),
       v.z(), 0.0, -v.x(),
       -v.y(), v.x(), 0.0;
  return S;
}

/// Exponential map: the unit quaternion of the rotation vector phi (rad).
/// Uses the series below 1e-4 rad, where sin(x)/x loses digits.
inline Eigen::Quaterniond quat_exp(const Eigen::Vector3d& phi) {
  const double a2 = phi.squaredNorm();
  const double a = std::sqrt(a2);
  double k, c;
  if (a < 1e-4) {
    k = 0.5 - a2 / 48.0;
    c = 1.0 - a2 / 8.0;
  } else {
    k = std::sin(0.5 * a) / a;
    c = std::cos(0.5 * a);
  }
  return Eigen::Quaterniond(c, k * phi.x(), k * phi.y(), k * phi.z());
}

/// Logarithm map: the rotation vector (rad, |phi| <= pi) of a unit quaternion.
inline Eigen::Vector3d quat_log(const Eigen::Quaterniond& q_in) {
  const Eigen::Quaterniond q = q_in.w() < 0.0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const double s = q.vec().norm();
  if (s < 1e-8) return 2.0 * q.vec() / q.w();
  return 2.0 * std::atan2(s, q.w()) / s * q.vec();
}

inline Eigen::Matrix3d rot_exp(const Eigen::Vector3d& phi) { return quat_exp(phi).toRotationMatrix(); }

inline Eigen::Vector3d rot_log(const Eigen::Matrix3d& C) { return quat_log(Eigen::Quaterniond(C)); }

/// C_b_n from roll, pitch, yaw (rad), aerospace z-y-x order.
inline Eigen::Matrix3d euler_to_C_b_n(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Roll, pitch, yaw (rad) of C_b_n; yaw in (-pi, pi], pitch in [-pi/2, pi/2].
inline Eigen::Vector3d C_b_n_to_euler(const Eigen::Matrix3d& C_b_n) {
  const double pitch = std::asin(std::clamp(-C_b_n(2, 0), -1.0, 1.0));
  const double roll = std::atan2(C_b_n(2, 1), C_b_n(2, 2));
  const double yaw = std::atan2(C_b_n(1, 0), C_b_n(0, 0));
  return {roll, pitch, yaw};
}

/// Wraps an angle (rad) into (-pi, pi].
inline double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace navd
