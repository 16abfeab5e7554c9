#include "tools/sim/vibration.h"

#include <cmath>

namespace navd::sim {
namespace {
enum Stream : std::uint32_t { kVibrationStream = 4 };
}  // namespace

Vibration::Vibration(const VibrationLevels& levels, double rate_hz, std::uint64_t seed)
    : levels_(levels), rate_hz_(rate_hz), normal_(seed, kVibrationStream) {
  f0_hz_ = normal_.uniform(levels_.engine_hz[0], levels_.engine_hz[1]);
  const double sqrt_rate = std::sqrt(rate_hz_);
  for (int axis = 0; axis < 6; ++axis) {
    // Per-sample RMS of the two harmonics: level / sqrt(dt).
    const double level = axis < 3 ? levels_.engine_gyro_rad_per_sqrts : levels_.engine_accel_mps_per_sqrts;
    const double u0 = normal_.uniform(0.5, 1.0), u1 = normal_.uniform(0.5, 1.0);
    const double scale = level * sqrt_rate * std::sqrt(2.0) / std::hypot(u0, u1);
    amplitude_.row(axis) << scale * u0, scale * u1;
    phase_.row(axis) << normal_.uniform(0.0, 2.0 * M_PI), normal_.uniform(0.0, 2.0 * M_PI);
  }
}

Eigen::Matrix<double, 6, 1> Vibration::engine(double t0_s, double t1_s) const {
  Eigen::Matrix<double, 6, 1> out = Eigen::Matrix<double, 6, 1>::Zero();
  if (f0_hz_ <= 0.0) return out;
  for (int h = 0; h < 2; ++h) {
    const double w = 2.0 * M_PI * f0_hz_ * (h + 1);
    for (int axis = 0; axis < 6; ++axis) {
      const double A = amplitude_(axis, h), p = phase_(axis, h);
      out(axis) += t1_s > t0_s
                       ? A * (std::cos(w * t0_s + p) - std::cos(w * t1_s + p)) / (w * (t1_s - t0_s))
                       : A * std::sin(w * t0_s + p);
    }
  }
  return out;
}

Eigen::Matrix<double, 6, 1> Vibration::road(double speed_mps) {
  const double k = std::sqrt(rate_hz_) * speed_mps / levels_.road_ref_speed_mps;
  Eigen::Matrix<double, 6, 1> out;
  out.head<3>() = normal_.vector3(levels_.road_gyro_rad_per_sqrts * k);
  out.tail<3>() = normal_.vector3(levels_.road_accel_mps_per_sqrts * k);
  return out;
}

}  // namespace navd::sim
