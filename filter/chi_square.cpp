#include "filter/chi_square.h"

#include <cmath>

namespace navd {
namespace {

// Regularized lower incomplete gamma P(a, x): series below a+1, continued
// fraction above (Numerical Recipes gser/gcf).
double gamma_p(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double lg = std::lgamma(a);
  if (x < a + 1.0) {
    double ap = a, sum = 1.0 / a, del = sum;
    for (int i = 0; i < 1000 && std::fabs(del) > std::fabs(sum) * 1e-16; ++i) {
      ap += 1.0;
      del *= x / ap;
      sum += del;
    }
    return sum * std::exp(-x + a * std::log(x) - lg);
  }
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < 1e-16) break;
  }
  return 1.0 - std::exp(-x + a * std::log(x) - lg) * h;
}

}  // namespace

double chi_square_cdf(double x, int k) { return gamma_p(0.5 * k, 0.5 * x); }

double chi_square_quantile(double p, int k) {
  double lo = 0.0, hi = k + 10.0 * std::sqrt(2.0 * k) + 100.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_cdf(mid, k) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace navd
