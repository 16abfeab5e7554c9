#include "tools/sim/flicker.h"

#include <cmath>

namespace navd::sim {
namespace {
double tau_s(int i) { return 0.03125 * std::pow(4.0, i); }
}  // namespace

FlickerNoise::FlickerNoise(double B, Normal& normal)
    : sigma_(B * std::sqrt(std::log(4.0) / M_PI)) {
  for (auto& x : x_) {
    x = normal.vector3(sigma_);
    sum_ += x;
  }
}

Eigen::Vector3d FlickerNoise::step(double dt_s, Normal& normal) {
  if (dt_s != last_dt_) {
    for (int i = 0; i < kTerms; ++i) {
      phi_[i] = std::exp(-dt_s / tau_s(i));
      q_[i] = sigma_ * std::sqrt(1.0 - phi_[i] * phi_[i]);
    }
    last_dt_ = dt_s;
  }
  sum_.setZero();
  for (int i = 0; i < kTerms; ++i) {
    x_[i] = phi_[i] * x_[i] + normal.vector3(q_[i]);
    sum_ += x_[i];
  }
  return sum_;
}

}  // namespace navd::sim
