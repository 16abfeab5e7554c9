// What an off-line calibration leaves unknown, from its coefficients'
// covariance (docs/calibration.md): the errors of a triad's calibrated output
// at its operating point, in the form of equation 1 of the design paper
// (y = b + (I + E) x for a true input x), so that the filter's sensor-error
// states can start from the calibration's own uncertainty (docs/filter.md,
// "Initial covariance").
//
// For the triad's polynomial y = P(V) (equations 2 and 3, or the
// manufacturer's bias and scale) and coefficient errors dc, to first order at
// the volts V0 of the operating output y0 (P(V0) = y0):
//   b_i = m_i(V0)^T dc_i                       (the output's units)
//   E   = dJ(V0) J(V0)^-1                      (dimensionless)
// with m_i axis i's monomials, J = dP/dV and dJ its error. b is the output's
// error there, E's diagonal the scale-factor error, its off-diagonal terms
// the cross-axis errors. The operating point matters: a tilt table sees only
// |f| = g, and leaves the constant and the even terms nearly interchangeable,
// well known at 1 g and poorly at zero input, which a vehicle never sees. The
// file holds one covariance per axis (each axis is fitted on its own), so
// axes are independent and each variance is a quadratic form in one axis'
// covariance.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstddef>

#include "drivers/imu/calibration.h"

namespace navd::drv {

/// One-sigma errors of a triad's calibrated output at its operating point.
struct TriadUncertainty {
  Eigen::Vector3d bias_sigma = Eigen::Vector3d::Zero();    // units of the output
  Eigen::Matrix3d matrix_sigma = Eigen::Matrix3d::Zero();  // of E(i, j), dimensionless
};

struct CalibrationUncertainty {
  TriadUncertainty accel;  // m/s^2
  TriadUncertainty gyro;   // rad/s
};

/// The triad whose axis i has coefficients fits[i].c in the paper's numbering
/// `terms` (kAccelTerms, kGyroTerms, kManufacturerTerms), at the output y0.
/// All zero when a fit or its covariance is absent (the file calibrates the
/// other sensor only). Throws std::invalid_argument when no volts give y0,
/// the Jacobian there is singular, or a covariance's size is not the model's.
TriadUncertainty triad_uncertainty(const std::array<AxisFit, 3>& fits, const int* terms, std::size_t n,
                                   const Eigen::Vector3d& y0);

template <std::size_t N>
TriadUncertainty triad_uncertainty(const std::array<AxisFit, 3>& fits, const std::array<int, N>& terms,
                                   const Eigen::Vector3d& y0) {
  return triad_uncertainty(fits, terms.data(), N, y0);
}

/// Both triads of the model in use, the accelerometers at the specific force
/// f0_b_mps2 (at rest: minus gravity in body axes), the gyros at rest (zero
/// rate); all zero when the file lacks that model.
CalibrationUncertainty calibration_uncertainty(const ImuCalibration& cal, CalibrationModel model,
                                               const Eigen::Vector3d& f0_b_mps2);

}  // namespace navd::drv
