// The calibration's errors at an operating point against the analytic answer
// (scale and bias) and against Monte Carlo draws of the coefficients
// (equations 2 and 3 with cross-coupling).
#include "drivers/imu/calibration_uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "imu_fixtures.h"

namespace navd::drv {
namespace {

AxisFit scale_and_bias(double c0, double c1, double s00, double s01, double s11) {
  AxisFit f;
  f.c = {c0, c1};
  f.covariance.resize(2, 2);
  f.covariance << s00, s01, s01, s11;
  return f;
}

TEST(CalibrationUncertainty, ScaleAndBiasByHand) {
  // y = C0 + C1 V is y0 at V0 = (y0 - C0) / C1; dy(V0) = dC0 + V0 dC1, E = dC1 / C1.
  const std::array<AxisFit, 3> fits{scale_and_bias(0.2, 9.8, 1e-6, -2e-7, 4e-6),
                                    scale_and_bias(-0.1, 9.9, 2e-6, 0.0, 1e-6),
                                    scale_and_bias(0.05, 9.7, 1e-6, 1e-7, 9e-6)};
  const Eigen::Vector3d y0(0.5, -1.0, -9.8);
  const TriadUncertainty u = triad_uncertainty(fits, kManufacturerTerms, y0);
  for (int i = 0; i < 3; ++i) {
    const AxisFit& f = fits[i];
    const double V0 = (y0(i) - f.c[0]) / f.c[1];
    const Eigen::MatrixXd& S = f.covariance;
    EXPECT_NEAR(u.bias_sigma(i), std::sqrt(S(0, 0) + 2 * V0 * S(0, 1) + V0 * V0 * S(1, 1)), 1e-12) << i;
    EXPECT_NEAR(u.matrix_sigma(i, i), std::sqrt(S(1, 1)) / f.c[1], 1e-12) << i;
    for (int j = 0; j < 3; ++j) {
      if (j != i) {
        EXPECT_EQ(u.matrix_sigma(i, j), 0.0) << i << j;
      }
    }
  }
}

// A random covariance per axis, small enough that first order holds.
std::array<AxisFit, 3> with_random_covariance(std::array<AxisFit, 3> fits, std::mt19937& rng) {
  std::normal_distribution<double> n01;
  for (AxisFit& f : fits) {
    const Eigen::Index n = static_cast<Eigen::Index>(f.c.size());
    Eigen::MatrixXd A(n, n);
    for (Eigen::Index r = 0; r < n; ++r)
      for (Eigen::Index c = 0; c < n; ++c) A(r, c) = 1e-4 * n01(rng);
    f.covariance = A * A.transpose();
  }
  return fits;
}

template <std::size_t N>
void expect_monte_carlo_agrees(const std::array<AxisFit, 3>& fits, const std::array<int, N>& terms,
                               const Eigen::Vector3d& y0) {
  const TriadUncertainty u = triad_uncertainty(fits, terms, y0);
  const TriadPolynomial P(fits, terms);
  Eigen::Vector3d V0;
  ASSERT_TRUE(P.inverse(y0, V0));
  const Eigen::Matrix3d J_inv = P.jacobian(V0).inverse();
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  std::array<Eigen::LLT<Eigen::MatrixXd>, 3> chol;
  for (int i = 0; i < 3; ++i) chol[i].compute(fits[i].covariance);
  const int draws = 20000;
  Eigen::Vector3d b2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d E2 = Eigen::Matrix3d::Zero();
  for (int k = 0; k < draws; ++k) {
    std::array<AxisFit, 3> drawn = fits;
    for (int i = 0; i < 3; ++i) {
      Eigen::VectorXd z(static_cast<Eigen::Index>(N));
      for (Eigen::Index j = 0; j < z.size(); ++j) z(j) = n01(rng);
      const Eigen::VectorXd dc = chol[i].matrixL() * z;
      for (std::size_t j = 0; j < N; ++j) drawn[i].c[j] += dc(static_cast<Eigen::Index>(j));
    }
    const TriadPolynomial Q(drawn, terms);
    b2 += (Q(V0) - y0).array().square().matrix();
    E2 += ((Q.jacobian(V0) - P.jacobian(V0)) * J_inv).array().square().matrix();
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::sqrt(b2(i) / draws), u.bias_sigma(i), 0.03 * u.bias_sigma(i)) << "bias " << i;
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(std::sqrt(E2(i, j) / draws), u.matrix_sigma(i, j), 0.03 * u.matrix_sigma(i, j))
          << "E " << i << j;
  }
}

TEST(CalibrationUncertainty, Equation2And3AgreeWithMonteCarloDraws) {
  std::mt19937 rng(3);
  const ImuCalibration cal = test::test_calibration();
  expect_monte_carlo_agrees(with_random_covariance(cal.accel, rng), kAccelTerms, Eigen::Vector3d(1.0, -2.0, -9.8));
  expect_monte_carlo_agrees(with_random_covariance(cal.gyro, rng), kGyroTerms, Eigen::Vector3d(0.1, 0.0, -0.3));
}

TEST(CalibrationUncertainty, AbsentFitOrCovarianceIsZeroAndAWrongSizeIsRefused) {
  ImuCalibration cal = test::test_calibration();
  const Eigen::Vector3d rest(0.0, 0.0, -9.8);
  EXPECT_TRUE(calibration_uncertainty(ImuCalibration{}, CalibrationModel::Paper, rest).accel.bias_sigma.isZero());
  cal.accel[1].covariance.resize(0, 0);
  EXPECT_TRUE(triad_uncertainty(cal.accel, kAccelTerms, rest).matrix_sigma.isZero());
  cal.accel[1].covariance = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_THROW(triad_uncertainty(cal.accel, kAccelTerms, rest), std::invalid_argument);
}

}  // namespace
}  // namespace navd::drv
