#include "tools/cal/linear_fit.h"

#include <stdexcept>

namespace navd::cal {
namespace {

// Whether column j of A is, beyond noise, a combination of the columns `others`.
bool dependent(const Eigen::MatrixXd& A, const Eigen::MatrixXd& noise, int j,
               const std::vector<int>& others) {
  const Eigen::VectorXd a = A.col(j);
  Eigen::VectorXd r = a;
  if (!others.empty()) {
    Eigen::MatrixXd O(A.rows(), static_cast<Eigen::Index>(others.size()));
    for (std::size_t k = 0; k < others.size(); ++k) {
      const double n = A.col(others[k]).norm();
      O.col(static_cast<Eigen::Index>(k)) =
          n > 0.0 ? Eigen::VectorXd(A.col(others[k]) / n) : Eigen::VectorXd::Zero(A.rows());
    }
    r = a - O * O.colPivHouseholderQr().solve(a);
  }
  const double floor = noise.size() ? kNoiseFactor * noise.col(j).norm() : 0.0;
  return r.norm() <= std::max(floor, kExactTolerance * a.norm());
}

std::vector<int> without(const std::vector<int>& v, int x) {
  std::vector<int> o;
  for (const int k : v)
    if (k != x) o.push_back(k);
  return o;
}

std::string join(const std::vector<std::string>& names, const std::vector<int>& idx) {
  std::string s;
  for (const int i : idx) s += (s.empty() ? "" : " ") + names[i];
  return s;
}

}  // namespace

LinearFit fit_linear(const Eigen::MatrixXd& A, const Eigen::VectorXd& y,
                     const std::vector<std::string>& names, const std::vector<int>& drop_order,
                     const Eigen::MatrixXd& noise) {
  const int n = static_cast<int>(A.cols());
  if (!A.allFinite() || !y.allFinite()) throw std::invalid_argument("the data hold a non-finite value");
  std::vector<int> keep(n);
  for (int j = 0; j < n; ++j) keep[j] = j;
  for (const int d : drop_order)
    if (dependent(A, noise, d, without(keep, d))) keep = without(keep, d);
  std::vector<int> bad;
  for (const int k : keep)
    if (dependent(A, noise, k, without(keep, k))) bad.push_back(k);
  if (!bad.empty())
    throw std::invalid_argument("the data cannot separate " + join(names, bad) +
                                ": they do not vary independently of the other terms");
  const int m = static_cast<int>(A.rows());
  const int p = static_cast<int>(keep.size());
  if (m <= p)
    throw std::invalid_argument(std::to_string(m) + " rows for " + std::to_string(p) +
                                " identifiable coefficients: need at least " + std::to_string(p + 1) +
                                " (one more for the residual variance)");

  // Solve on the scaled columns (better conditioned), then unscale.
  Eigen::MatrixXd S(m, p);
  Eigen::VectorXd scale(p);
  for (int j = 0; j < p; ++j) {
    scale(j) = A.col(keep[j]).norm();
    S.col(j) = A.col(keep[j]) / scale(j);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(S);
  const Eigen::VectorXd cs = qr.solve(y);
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(S).singularValues();

  LinearFit f;
  f.rows = m;
  f.c = Eigen::VectorXd::Zero(n);
  f.covariance = Eigen::MatrixXd::Zero(n, n);
  f.fitted.assign(n, false);
  const Eigen::VectorXd resid = y - S * cs;
  f.sigma = std::sqrt(resid.squaredNorm() / (m - p));
  f.condition = sv(0) / sv(p - 1);
  // (S^T S)^-1 = P R^-1 R^-T P^T.
  const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd P = qr.colsPermutation();
  const Eigen::MatrixXd cov_s = P * Rinv * Rinv.transpose() * P.transpose();
  for (int a = 0; a < p; ++a) {
    f.c(keep[a]) = cs(a) / scale(a);
    f.fitted[keep[a]] = true;
    for (int b = 0; b < p; ++b)
      f.covariance(keep[a], keep[b]) = f.sigma * f.sigma * cov_s(a, b) / (scale(a) * scale(b));
  }
  f.residual = y - A * f.c;
  if (!f.c.allFinite() || !f.covariance.allFinite())
    throw std::invalid_argument("the fit gave a non-finite coefficient (degenerate data)");
  return f;
}

std::string fixed_names(const LinearFit& fit, const std::vector<std::string>& names) {
  std::vector<int> idx;
  for (std::size_t j = 0; j < fit.fitted.size(); ++j)
    if (!fit.fitted[j]) idx.push_back(static_cast<int>(j));
  return join(names, idx);
}

}  // namespace navd::cal
