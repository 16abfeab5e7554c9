#include "tools/sim/profile.h"

#include <algorithm>

namespace navd::sim {

double smoothstep7(double x) {
  const double x2 = x * x;
  return x2 * x2 * (35.0 + x * (-84.0 + x * (70.0 - 20.0 * x)));
}

double smoothstep7_integral(double x) {
  const double x2 = x * x;
  return x2 * x2 * x * (7.0 + x * (-14.0 + x * (10.0 - 2.5 * x)));
}

double smoothstep7_derivative(double x) {
  const double y = x * (1.0 - x);
  return 140.0 * y * y * y;
}

ProfileValue ProfilePiece::at(double tau) const {
  if (delta == 0.0) return {start, 0.0};
  tau = std::clamp(tau, 0.0, duration_s);
  // Peak rate R: the two smoothstep edges each cover R * ramp / 2.
  const double R = delta / (duration_s - ramp_s);
  if (tau < ramp_s) {
    const double x = tau / ramp_s;
    return {start + R * ramp_s * smoothstep7_integral(x), R * smoothstep7(x),
            R / ramp_s * smoothstep7_derivative(x)};
  }
  if (tau > duration_s - ramp_s) {
    const double y = (duration_s - tau) / ramp_s;
    return {start + delta - R * ramp_s * smoothstep7_integral(y), R * smoothstep7(y),
            -R / ramp_s * smoothstep7_derivative(y)};
  }
  return {start + R * (tau - 0.5 * ramp_s), R, 0.0};
}

}  // namespace navd::sim
