// Vibration of the vehicle body at the IMU (docs/simulator.md, "Rough
// sensors"): two engine harmonics, f0 and 2 f0 with f0 drawn per seed, on
// every gyro and accelerometer axis with drawn amplitudes and phases, running
// also at rest; and broadband road noise, white, growing in proportion to the
// speed. The engine part is a closed-form signal, so a sample at the stamp
// takes it at that instant (aliased into the output band exactly as a part
// without an anti-alias filter does) and a mean-over-interval sample takes
// its exact mean over the interval.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>

#include "tools/sim/random.h"
#include "tools/sim/rough_levels.h"

namespace navd::sim {

class Vibration {
 public:
  /// rate_hz: the IMU's output rate, at which the levels are the white noise
  /// of the same per-sample RMS.
  Vibration(const VibrationLevels& levels, double rate_hz, std::uint64_t seed);

  /// The engine part over [t0_s, t1_s]: its mean, or its value when t1 == t0.
  /// Rows 0-2 gyro x y z (rad/s), 3-5 accelerometer x y z (m/s^2).
  Eigen::Matrix<double, 6, 1> engine(double t0_s, double t1_s) const;

  /// A draw of the road noise at speed_mps (white, per sample).
  Eigen::Matrix<double, 6, 1> road(double speed_mps);

  double fundamental_hz() const { return f0_hz_; }
  /// Amplitude (peak) of harmonic h (0: f0, 1: 2 f0) on each axis.
  const Eigen::Matrix<double, 6, 2>& amplitude() const { return amplitude_; }

 private:
  VibrationLevels levels_;
  double rate_hz_;
  Normal normal_;
  double f0_hz_ = 0.0;
  Eigen::Matrix<double, 6, 2> amplitude_ = Eigen::Matrix<double, 6, 2>::Zero();
  Eigen::Matrix<double, 6, 2> phase_ = Eigen::Matrix<double, 6, 2>::Zero();
};

}  // namespace navd::sim
