#include "tools/allan/allan.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace navd::allan {
namespace {

constexpr double kFlickerVar = kFlickerFloor * kFlickerFloor;  // 2 ln 2 / pi

// Least-squares slope of log(adev) over log(tau) for the points in [lo, hi].
double log_slope(const AllanCurve& c, double lo, double hi) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < c.tau_s.size(); ++i) {
    if (c.tau_s[i] < lo || c.tau_s[i] > hi || !(c.adev[i] > 0.0)) continue;
    const double x = std::log(c.tau_s[i]), y = std::log(c.adev[i]);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double den = n * sxx - sx * sx;
  if (n < 2 || den <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  return (n * sxy - sx * sy) / den;
}

}  // namespace

AllanCurve overlapping_adev(const std::vector<double>& y, double tau0_s) {
  const std::size_t n = y.size();
  if (n < 8) throw std::invalid_argument("Allan deviation: fewer than 8 samples");
  if (!(tau0_s > 0.0)) throw std::invalid_argument("Allan deviation: sample interval must be positive");
  double mean = 0.0;
  for (const double v : y) mean += v;
  mean /= static_cast<double>(n);
  // Prefix sums of y - mean keep the cluster differences well conditioned
  // even with gravity on an accelerometer axis.
  std::vector<double> S(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) S[k + 1] = S[k] + (y[k] - mean);

  AllanCurve c;
  for (std::size_t m = 1; m <= n / 8; m *= 2) {
    double sum = 0.0;
    const std::size_t terms = n - 2 * m + 1;
    for (std::size_t k = 0; k < terms; ++k) {
      const double d = S[k + 2 * m] - 2.0 * S[k + m] + S[k];
      sum += d * d;
    }
    const double md = static_cast<double>(m);
    c.tau_s.push_back(md * tau0_s);
    c.adev.push_back(std::sqrt(sum / (2.0 * md * md * static_cast<double>(terms))));
    c.clusters.push_back(static_cast<double>(n) / md);
  }
  return c;
}

double NoiseFit::adev_at(double tau_s) const {
  return std::sqrt(white * white / tau_s + kFlickerVar * bias_instability * bias_instability +
                   rate_random_walk * rate_random_walk * tau_s / 3.0);
}

NoiseFit fit_noise(const AllanCurve& c) {
  const auto n = static_cast<Eigen::Index>(c.tau_s.size());
  if (n == 0) throw std::invalid_argument("Allan fit: empty curve");
  // Rows: sqrt(w) / AVAR_i * [1/tau, 2 ln2/pi, tau/3] against sqrt(w): the
  // relative error of the variance, weighted by the cluster count.
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double tau = c.tau_s[i], var = std::max(c.adev[i] * c.adev[i], 1e-300);
    const double w = std::sqrt(c.clusters[i]) / var;
    A.row(i) << w / tau, w * kFlickerVar, w * tau / 3.0;
    b(i) = std::sqrt(c.clusters[i]);
  }
  // Non-negative least squares over three unknowns: the best of the subsets
  // whose unconstrained solution is non-negative.
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_cost = std::numeric_limits<double>::infinity();
  for (int mask = 1; mask < 8; ++mask) {
    std::vector<int> cols;
    for (int j = 0; j < 3; ++j)
      if (mask & (1 << j)) cols.push_back(j);
    Eigen::MatrixXd As(n, static_cast<Eigen::Index>(cols.size()));
    for (std::size_t j = 0; j < cols.size(); ++j) As.col(static_cast<Eigen::Index>(j)) = A.col(cols[j]);
    const Eigen::VectorXd xs = As.colPivHouseholderQr().solve(b);
    if ((xs.array() < 0.0).any()) continue;
    const double cost = (As * xs - b).squaredNorm();
    if (cost < best_cost) {
      best_cost = cost;
      best.setZero();
      for (std::size_t j = 0; j < cols.size(); ++j) best(cols[j]) = xs(static_cast<Eigen::Index>(j));
    }
  }
  NoiseFit f;
  f.white = std::sqrt(best(0));
  f.bias_instability = std::sqrt(best(1));
  f.rate_random_walk = std::sqrt(best(2));
  // The fitted curve is lowest where N^2/tau = K^2 tau/3; without a rate
  // random walk it keeps falling to the longest cluster time.
  f.tau_min_s = best(2) > 0.0 ? std::min(std::sqrt(3.0 * best(0) / best(2)), c.tau_s.back())
                              : c.tau_s.back();
  f.adev_min = c.adev.front();
  for (const double a : c.adev) f.adev_min = std::min(f.adev_min, a);
  f.slope_short = log_slope(c, 0.0, 1.0);
  f.slope_long = log_slope(c, f.tau_min_s * 1.0000001, std::numeric_limits<double>::infinity());
  return f;
}

double window_white_noise(const double* y, std::size_t n, double tau0_s) {
  if (n < 2) throw std::invalid_argument("white-noise window: fewer than 2 samples");
  double mean = 0.0;
  for (std::size_t k = 0; k < n; ++k) mean += y[k];
  mean /= static_cast<double>(n);
  double ss = 0.0;
  for (std::size_t k = 0; k < n; ++k) ss += (y[k] - mean) * (y[k] - mean);
  return std::sqrt(ss / static_cast<double>(n - 1) * tau0_s);
}

}  // namespace navd::allan
