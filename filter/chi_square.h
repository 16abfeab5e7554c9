// Chi-square distribution quantiles, for innovation gates. Computed once at
// construction, never on the hot path.
// Reference: Press et al., "Numerical Recipes", 3rd ed., sec. 6.2 (incomplete gamma).
#pragma once

namespace navd {

/// P(X <= x) for X ~ chi-square with k degrees of freedom.
double chi_square_cdf(double x, int k);

/// The x with chi_square_cdf(x, k) == p, for 0 < p < 1 (bisection to 1e-12).
double chi_square_quantile(double p, int k);

}  // namespace navd
