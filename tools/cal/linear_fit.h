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
//
// Weak directions (when the columns' monomial degrees are given): a column
// can be well above the noise on its own and yet trade almost exactly with a
// few others (on a tilt table 1 against u^2 + v^2 + w^2, which |f| = g holds
// nearly constant). On unit-norm columns a singular value s of the design is
// the factor by which the residual sigma grows into the uncertainty of the
// coefficients' combination along its right singular vector: off the rows'
// manifold (another |f|) the output inherits about sigma / s. A direction
// with s < 1 / kWeakAmplification is held: the first column of drop_order
// whose share of the direction is at least kWeakShare of the largest is fixed
// at zero, and the test repeated. The held column is not known to be zero, so
// the covariance carries it (a consider parameter, Bierman, "Factorization
// Methods for Discrete Sequential Estimation", 1977) with a prior standard
// deviation equal to the largest fitted coefficient of the same degree
// outside the direction (those in it took up its share): the bias it leaves
// in the fitted ones and its own variance.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace navd::cal {

constexpr double kNoiseFactor = 5.0;
constexpr double kExactTolerance = 1e-9;
constexpr double kWeakAmplification = 30.0;
constexpr double kWeakShare = 0.25;

struct LinearFit {
  Eigen::VectorXd c;           // every coefficient; those not fitted (below) are 0
  Eigen::MatrixXd covariance;  // of c; fixed coefficients: 0, or their consider prior (weak directions)
  std::vector<bool> fitted;    // false: fixed at zero (not identifiable, or held on a weak direction: see notes)
  std::vector<std::string> notes;  // per held weak direction: which term, why, with which prior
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
/// degree: each column's monomial degree; empty: no weak-direction test.
/// Throws std::invalid_argument when there are not more rows than
/// identifiable coefficients, or when a column outside drop_order cannot be
/// identified, naming it; never returns a non-finite coefficient.
LinearFit fit_linear(const Eigen::MatrixXd& A, const Eigen::VectorXd& y,
                     const std::vector<std::string>& names, const std::vector<int>& drop_order,
                     const Eigen::MatrixXd& noise = Eigen::MatrixXd(),
                     const std::vector<int>& degree = {});

/// The names of the columns fit_linear fixed at zero, "C4 C8", empty when none.
std::string fixed_names(const LinearFit& fit, const std::vector<std::string>& names);

}  // namespace navd::cal
