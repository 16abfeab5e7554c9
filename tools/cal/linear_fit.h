// Linear least squares for the calibration polynomials (Lorga et al., sec.
// 3.1): y = A c, with the coefficients the data cannot separate detected,
// fixed at zero and named, instead of fitted to noise.
//
// Identifiability: a column is not identifiable when the part of it that the
// other columns cannot explain (its least-squares residual on them) is no
// larger than kNoiseFactor times what the noise of the regressors alone would
// give (`noise`: the standard deviation of every element of A, e.g. the volts'
// standard error propagated through the monomial), or than
// kExactTolerance of the column when the regressors are exact. Columns are
// tried and fixed at zero in the caller's preference order, each judged
// against those still kept. The rest is solved with column-pivoting
// Householder QR on unit-norm columns; standard errors sigma^2 (A^T A)^-1 with
// sigma^2 = SSR / (m - n) (Golub and Van Loan, "Matrix Computations", 5.3).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace navd::cal {

constexpr double kNoiseFactor = 5.0;
constexpr double kExactTolerance = 1e-9;

struct LinearFit {
  Eigen::VectorXd c;           // every coefficient; the unidentifiable ones are 0
  Eigen::MatrixXd covariance;  // of c; rows and columns of fixed coefficients are 0
  std::vector<bool> fitted;    // false: fixed at zero (not identifiable)
  Eigen::VectorXd residual;    // y - A c, per row
  double sigma = 0.0;          // sqrt(SSR / (rows - fitted coefficients))
  double condition = 0.0;      // of the column-scaled design of the fitted coefficients
  int rows = 0;

  Eigen::VectorXd standard_error() const { return covariance.diagonal().cwiseSqrt(); }
  double rms() const { return rows ? std::sqrt(residual.squaredNorm() / rows) : 0.0; }
};

/// Fits y = A c. drop_order: the columns to fix at zero first when the data
/// cannot separate them (columns not listed are never dropped: a deficiency
/// among them is an error). names: one per column, for the messages.
/// Throws std::invalid_argument when there are not more rows than
/// identifiable coefficients, or when a column outside drop_order cannot be
/// identified, naming it; never returns a non-finite coefficient.
LinearFit fit_linear(const Eigen::MatrixXd& A, const Eigen::VectorXd& y,
                     const std::vector<std::string>& names, const std::vector<int>& drop_order,
                     const Eigen::MatrixXd& noise = Eigen::MatrixXd());

/// The names of the columns fit_linear fixed at zero, "C4 C8", empty when none.
std::string fixed_names(const LinearFit& fit, const std::vector<std::string>& names);

}  // namespace navd::cal
