#include "filter/earth.h"

#include <GeographicLib/NormalGravity.hpp>
#include <cmath>

namespace navd::earth {

Eigen::Vector3d gravity_e(const Eigen::Vector3d& r_e_m) {
  Eigen::Vector3d g;
  GeographicLib::NormalGravity::WGS84().U(r_e_m.x(), r_e_m.y(), r_e_m.z(), g.x(), g.y(), g.z());
  return g;
}

Eigen::Vector3d GravityCache::at(const Eigen::Vector3d& r_e_m) {
  if ((r_e_m - r0_).squaredNorm() > kRadius_m * kRadius_m) {
    r0_ = r_e_m;
    g0_ = gravity_e(r0_);
    // A 1 m step keeps both the truncation (~1e-12 1/s^2) and the rounding
    // (~1e-15 m/s^2 over 1 m) of the difference negligible.
    for (int k = 0; k < 3; ++k) G_.col(k) = gravity_e(r0_ + Eigen::Vector3d::Unit(k)) - g0_;
  }
  return g0_ + G_ * (r_e_m - r0_);
}

Eigen::Matrix3d gravity_gradient_e(const Eigen::Vector3d& r_e_m) {
  const double r2 = r_e_m.squaredNorm();
  const double r = std::sqrt(r2);
  const Eigen::Vector3d u = r_e_m / r;
  const Eigen::Vector3d w = omega_ie_e();
  const Eigen::Matrix3d gravitation =
      -kGM_m3ps2 / (r2 * r) * (Eigen::Matrix3d::Identity() - 3.0 * u * u.transpose());
  // Centrifugal acceleration -w x (w x r) has gradient |w|^2 I - w w^T.
  const Eigen::Matrix3d centrifugal = w.squaredNorm() * Eigen::Matrix3d::Identity() - w * w.transpose();
  return gravitation + centrifugal;
}

}  // namespace navd::earth
