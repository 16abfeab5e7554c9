// Flicker (1/f) bias noise, the bias instability B of an Allan plot: the sum
// of first-order Gauss-Markov processes with correlation times 1/32 s x 4^i
// (i = 0..11, to 1.5 days), each of variance B^2 ln(4) / pi. A process of
// variance s^2 and time T has the one-sided spectrum 4 s^2 T / (1 + (2 pi f
// T)^2); evenly spaced in ln T (step ln 4) they sum to s^2 / (f ln 4) =
// B^2 / (pi f) between about 1e-6 Hz and 5 Hz: the one-sided form of IEEE
// Std 952-1997's two-sided S(f) = B^2 / (2 pi f) (C.1.3), whose Allan
// deviation is flat at 0.664 B, here from about 0.1 s to beyond a day
// (Keshner, "1/f noise", Proc. IEEE 70(3), 1982).
#pragma once

#include <Eigen/Dense>
#include <array>

#include "tools/sim/random.h"

namespace navd::sim {

class FlickerNoise {
 public:
  static constexpr int kTerms = 12;

  /// B per axis; the processes start from their steady state (draws from normal).
  FlickerNoise(double B, Normal& normal);

  /// Advances every process by dt_s (exact discretisation) and returns the sum.
  Eigen::Vector3d step(double dt_s, Normal& normal);

  const Eigen::Vector3d& value() const { return sum_; }

 private:
  double sigma_;  // of each process
  std::array<Eigen::Vector3d, kTerms> x_;
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
  double last_dt_ = -1.0;
  std::array<double, kTerms> phi_{}, q_{};
};

}  // namespace navd::sim
