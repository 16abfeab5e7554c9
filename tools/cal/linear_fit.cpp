#include "tools/cal/linear_fit.h"

#include <algorithm>
#include <cstdio>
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

// The columns `keep` of A scaled to unit norm, and their norms.
Eigen::MatrixXd scaled(const Eigen::MatrixXd& A, const std::vector<int>& keep, Eigen::VectorXd& scale) {
  Eigen::MatrixXd S(A.rows(), static_cast<Eigen::Index>(keep.size()));
  scale.resize(static_cast<Eigen::Index>(keep.size()));
  for (std::size_t j = 0; j < keep.size(); ++j) {
    const auto k = static_cast<Eigen::Index>(j);
    scale(k) = A.col(keep[j]).norm();
    S.col(k) = A.col(keep[j]) / scale(k);
  }
  return S;
}

// The first column of drop_order still kept that carries a weak direction of
// the kept columns (linear_fit.h), or -1. `why` says which direction.
int weak_column(const Eigen::MatrixXd& A, const std::vector<int>& keep, const std::vector<int>& drop_order,
                const std::vector<std::string>& names, std::string& why, std::vector<int>& partners) {
  Eigen::VectorXd scale;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled(A, keep, scale), Eigen::ComputeThinV);
  const Eigen::Index last = svd.singularValues().size() - 1;
  const double s = svd.singularValues()(last);
  if (s * kWeakAmplification >= 1.0) return -1;
  const Eigen::VectorXd v = svd.matrixV().col(last).cwiseAbs();
  for (const int d : drop_order) {
    const auto at = std::find(keep.begin(), keep.end(), d);
    if (at == keep.end() || v(at - keep.begin()) < kWeakShare * v.maxCoeff()) continue;
    std::string with;
    for (std::size_t j = 0; j < keep.size(); ++j)
      if (keep[j] != d && v(static_cast<Eigen::Index>(j)) >= kWeakShare * v.maxCoeff()) {
        with += " " + names[keep[j]];
        partners.push_back(keep[j]);
      }
    char buf[160];
    std::snprintf(buf, sizeof buf, " (singular value %.2g of the unit-norm design: sigma amplified %.3g times)",
                  s, 1.0 / s);
    why = names[d] + " trades with" + with + buf;
    return d;
  }
  return -1;
}

// The prior standard deviation of a held column: the largest fitted
// coefficient of its degree outside its direction (partners took up its
// share), of degree 2 or more when there is none.
double consider_prior(const Eigen::VectorXd& c, const std::vector<bool>& fitted, const std::vector<int>& degree,
                      int h, const std::vector<int>& partners) {
  double same = 0.0, higher = 0.0;
  for (std::size_t j = 0; j < fitted.size(); ++j) {
    if (!fitted[j] || std::find(partners.begin(), partners.end(), static_cast<int>(j)) != partners.end()) continue;
    const double a = std::abs(c(static_cast<Eigen::Index>(j)));
    if (degree[j] == degree[h]) same = std::max(same, a);
    if (degree[j] >= 2) higher = std::max(higher, a);
  }
  return same > 0.0 ? same : higher;
}

}  // namespace

LinearFit fit_linear(const Eigen::MatrixXd& A, const Eigen::VectorXd& y,
                     const std::vector<std::string>& names, const std::vector<int>& drop_order,
                     const Eigen::MatrixXd& noise, const std::vector<int>& degree) {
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
  if (m <= static_cast<int>(keep.size()))
    throw std::invalid_argument(std::to_string(m) + " rows for " + std::to_string(keep.size()) +
                                " identifiable coefficients: need at least " + std::to_string(keep.size() + 1) +
                                " (one more for the residual variance)");
  std::vector<int> held;
  std::vector<std::string> why;
  std::vector<std::vector<int>> partners;
  while (!degree.empty()) {
    std::string w;
    std::vector<int> with;
    const int h = weak_column(A, keep, drop_order, names, w, with);
    if (h < 0) break;
    keep = without(keep, h);
    held.push_back(h);
    why.push_back(w);
    partners.push_back(with);
  }
  const int p = static_cast<int>(keep.size());

  // Solve on the scaled columns (better conditioned), then unscale.
  Eigen::VectorXd scale;
  const Eigen::MatrixXd S = scaled(A, keep, scale);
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
  // Each held column as a consider parameter: the fit returns c_kept + J c_h,
  // J = (A_k^T A_k)^-1 A_k^T a_h, and 0 for c_h; the estimation error's
  // covariance gains J J^T, -J (with the held one) and 1 (its own), times prior^2.
  for (std::size_t k = 0; k < held.size(); ++k) {
    const int h = held[k];
    const double prior = consider_prior(f.c, f.fitted, degree, h, partners[k]);
    const Eigen::VectorXd js = qr.solve(A.col(h));
    Eigen::VectorXd J = Eigen::VectorXd::Zero(n);
    for (int a = 0; a < p; ++a) J(keep[a]) = js(a) / scale(a);
    J(h) = -1.0;
    f.covariance += prior * prior * J * J.transpose();
    char buf[96];
    std::snprintf(buf, sizeof buf, ": fixed at 0, carried in the covariance with a prior sigma of %.2g", prior);
    f.notes.push_back(why[k] + buf);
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
