#include "filter/earth.h"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <cmath>

namespace navd::earth {
namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kDegToRad = M_PI / 180.0;
}  // namespace

Eigen::Vector3d geodetic_to_ecef(const Geodetic& g) {
  Eigen::Vector3d r;
  GeographicLib::Geocentric::WGS84().Forward(g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg, g.h_m,
                                             r.x(), r.y(), r.z());
  return r;
}

Geodetic ecef_to_geodetic(const Eigen::Vector3d& r_e_m) {
  double lat, lon, h;
  GeographicLib::Geocentric::WGS84().Reverse(r_e_m.x(), r_e_m.y(), r_e_m.z(), lat, lon, h);
  return {lat * kDegToRad, lon * kDegToRad, h};
}

Eigen::Matrix3d C_n_e(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad), co = std::cos(lon_rad);
  Eigen::Matrix3d C;
  // Columns: north, east, down unit vectors in ECEF (Groves eq. 2.150).
  C << -sl * co, -so, -cl * co,
       -sl * so,  co, -cl * so,
        cl,      0.0, -sl;
  return C;
}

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
