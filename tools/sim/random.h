// Seeded normal (and uniform) draws. Each sensor model draws from its own stream (seed,
// stream id), so that changing one sensor's settings leaves the noise of the
// others unchanged; the same seed gives the same draws on the same standard
// library.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <random>

namespace navd::sim {

class Normal {
 public:
  Normal(std::uint64_t seed, std::uint32_t stream) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      stream};
    engine_.seed(seq);
  }

  /// One draw with standard deviation sigma (no draw is consumed when sigma is 0,
  /// so an error-free channel does not shift the others).
  double operator()(double sigma) { return sigma == 0.0 ? 0.0 : sigma * unit_(engine_); }

  Eigen::Vector3d vector3(double sigma) { return {(*this)(sigma), (*this)(sigma), (*this)(sigma)}; }

  /// One draw uniform in [lo, hi) from the same engine (none when lo == hi).
  double uniform(double lo, double hi) {
    return lo == hi ? lo : std::uniform_real_distribution<double>(lo, hi)(engine_);
  }

 private:
  std::mt19937_64 engine_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace navd::sim
