#include "drivers/imu/calibration_uncertainty.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace navd::drv {
namespace {

// sqrt(g^T S g), g the model's terms of the 12-monomial vector m.
double sigma_of(const Monomials& m, const int* terms, std::size_t n, const Eigen::MatrixXd& S) {
  Eigen::VectorXd g(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) g(static_cast<Eigen::Index>(k)) = m[terms[k]];
  return std::sqrt(std::max(0.0, g.dot(S * g)));
}

}  // namespace

TriadUncertainty triad_uncertainty(const std::array<AxisFit, 3>& fits, const int* terms, std::size_t n,
                                   const Eigen::Vector3d& y0) {
  TriadUncertainty out;
  for (const AxisFit& f : fits) {
    if (f.c.empty() || f.covariance.size() == 0) return out;
    if (f.covariance.rows() != static_cast<Eigen::Index>(n) || f.covariance.cols() != static_cast<Eigen::Index>(n))
      throw std::invalid_argument("IMU calibration: a covariance is not " + std::to_string(n) + " x " +
                                  std::to_string(n) + ", the size of its model");
  }
  const TriadPolynomial P(fits, terms, n);
  Eigen::Vector3d V0;
  if (!P.inverse(y0, V0))
    throw std::invalid_argument("IMU calibration: no volts give the output at rest, so its uncertainty there "
                                "is undefined (check the coefficients)");
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(P.jacobian(V0));
  if (!lu.isInvertible())
    throw std::invalid_argument("IMU calibration: the polynomial's Jacobian at rest is singular");
  const Eigen::Matrix3d J_inv = lu.inverse();
  for (int i = 0; i < 3; ++i) {
    const int a = kOtherAxes[i][0], b = kOtherAxes[i][1];
    const double u = V0(i), v = V0(a), w = V0(b);
    const Eigen::MatrixXd& S = fits[i].covariance;
    out.bias_sigma(i) = sigma_of(equation2_monomials(u, v, w), terms, n, S);
    // Row i of dJ is dc_i^T [dm/du, dm/dv, dm/dw] (volts of axes i, a, b).
    const Monomials du = d_du(u, v, w), dv = d_dv(u, v, w), dw = d_dw(u, v, w);
    for (int j = 0; j < 3; ++j) {
      Monomials g;
      for (int k = 0; k < kPolyTerms; ++k) g[k] = du[k] * J_inv(i, j) + dv[k] * J_inv(a, j) + dw[k] * J_inv(b, j);
      out.matrix_sigma(i, j) = sigma_of(g, terms, n, S);
    }
  }
  return out;
}

CalibrationUncertainty calibration_uncertainty(const ImuCalibration& cal, CalibrationModel model,
                                               const Eigen::Vector3d& f0_b_mps2) {
  CalibrationUncertainty u;
  const Eigen::Vector3d w0 = Eigen::Vector3d::Zero();
  if (model == CalibrationModel::Paper && cal.has_paper) {
    u.accel = triad_uncertainty(cal.accel, kAccelTerms, f0_b_mps2);
    u.gyro = triad_uncertainty(cal.gyro, kGyroTerms, w0);
  } else if (model == CalibrationModel::Manufacturer && cal.has_manufacturer) {
    u.accel = triad_uncertainty(cal.accel_mfr, kManufacturerTerms, f0_b_mps2);
    u.gyro = triad_uncertainty(cal.gyro_mfr, kManufacturerTerms, w0);
  }
  return u;
}

}  // namespace navd::drv
