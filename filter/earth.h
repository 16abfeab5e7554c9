// The WGS84 Earth the filter integrates in: normal gravity and Earth rotation
// (through GeographicLib); the geodetic conversions and the NED frame are in
// geodesy/wgs84.h and core/geodetic.h.
//
// GeographicLib hands out local vectors east-north-up; everything here is
// converted to north-east-down, navd's local frame.
// References: GeographicLib::Geocentric, GeographicLib::NormalGravity
// (Karney; Moritz, "Geodetic Reference System 1980"); Groves, "Principles of
// GNSS, Inertial, and Multisensor Integrated Navigation Systems", 2nd ed., ch. 2.
#pragma once

#include <Eigen/Dense>

#include "core/geodetic.h"
#include "geodesy/wgs84.h"

namespace navd::earth {

/// WGS84 Earth rotation rate (rad/s).
constexpr double kOmega_ie_radps = 7.292115e-5;
/// WGS84 geocentric gravitational constant GM (m^3/s^2).
constexpr double kGM_m3ps2 = 3.986004418e14;

/// omega_ie_e: Earth rotation vector in ECEF (rad/s).
inline Eigen::Vector3d omega_ie_e() { return {0.0, 0.0, kOmega_ie_radps}; }

/// g_e: gravity (gravitation plus centrifugal) of the WGS84 normal gravity
/// field at ECEF position r_e_m, in ECEF (m/s^2). Valid above and below the
/// ellipsoid (closed form, GeographicLib::NormalGravity::U).
Eigen::Vector3d gravity_e(const Eigen::Vector3d& r_e_m);

/// d(g_e)/d(r_e): gradient of gravity_e (1/s^2), point-mass gravitation plus
/// the exact centrifugal term. Its error (the J2 part: 3e-3 relative at the
/// equator, 7e-3 at the poles) is far below what matters for covariance
/// propagation.
Eigen::Matrix3d gravity_gradient_e(const Eigen::Vector3d& r_e_m);

/// gravity_e near a moving point at a fraction of its cost: the first-order
/// expansion g(r0) + G (r - r0) about the last point evaluated, with G from
/// finite differences of gravity_e over 1 m, re-evaluated when r moves more
/// than kRadius_m from r0. The expansion's error grows as |r - r0|^2 times
/// the second derivative (~1.5e-12 1/(m s^2)): below 1e-10 m/s^2 within the
/// radius, far below the rounding of an IMU sample.
class GravityCache {
 public:
  static constexpr double kRadius_m = 5.0;

  Eigen::Vector3d at(const Eigen::Vector3d& r_e_m);

 private:
  Eigen::Vector3d r0_ = Eigen::Vector3d::Constant(1e30);
  Eigen::Vector3d g0_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d G_ = Eigen::Matrix3d::Zero();
};

}  // namespace navd::earth
