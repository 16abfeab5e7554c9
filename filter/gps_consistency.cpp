#include "filter/gps_consistency.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "filter/chi_square.h"

namespace navd {
namespace {
constexpr double kFalseAlarm = 1e-6;  // per window, of scaling consistent sigmas
constexpr double kMaxInflation = 1e6;
constexpr int kPositionDim = 3;
}  // namespace

double gps_sigma_floor_m(const GpsConfig& c, GpsFix fix) {
  switch (fix) {
    case GpsFix::RtkFixed: return c.min_sigma_m;
    case GpsFix::RtkFloat: return std::max(c.min_sigma_m, c.min_sigma_rtk_float_m);
    case GpsFix::Differential: return std::max(c.min_sigma_m, c.min_sigma_differential_m);
    default: return std::max(c.min_sigma_m, c.min_sigma_single_m);
  }
}

GpsConsistencyConfig consistency_config(const GpsConfig& c, bool velocity) {
  return {c.consistency_window, c.sigma_scale_max, c.inflate_after_rejections, c.sigma_scale_max_rtk,
          velocity ? 1.0 : c.noise_scale_max};
}

GpsConsistency::GpsConsistency(const GpsConsistencyConfig& c) : c_(c) {
  if (c.window < 0) throw std::invalid_argument("gps.consistency_window must be >= 0");
  if (!(c.max_scale >= 1.0)) throw std::invalid_argument("gps.sigma_scale_max must be >= 1");
  if (!(c.max_scale_rtk >= 1.0)) throw std::invalid_argument("gps.sigma_scale_max_rtk must be >= 1");
  if (!(c.max_noise_scale >= 1.0)) throw std::invalid_argument("gps.noise_scale_max must be >= 1");
  if (c.inflate_after < 0) throw std::invalid_argument("gps.inflate_after_rejections must be >= 0");
  if (c.window > 0) {
    const int dof = c.window * kPositionDim;
    q_hi_per_dof_ = chi_square_quantile(1.0 - kFalseAlarm, dof) / dof;
  }
}

double GpsConsistency::observe(double nis, int dim, double gate, bool accepted, bool rtk) {
  rejected_run_ = accepted ? 0 : rejected_run_ + 1;
  if (c_.window > 0 && std::isfinite(nis)) {
    sum_ += gate > 0.0 ? std::min(nis, gate) : nis;
    dof_ += dim;
    all_rtk_ &= rtk;
    if (++fixes_ >= c_.window) {
      // The excess goes to the receiver's sigmas first, as far as its fix
      // class allows (an RTK solution is not a metre off), then to
      // the IMU's white noise (the motion, not the sensor, is what the model
      // misses), each bounded; both follow the innovations down again.
      const double ratio = sum_ / dof_;
      if (k2_ > 1.0 || q2_ > 1.0 || ratio > q_hi_per_dof_) {
        const double total = k2_ * q2_ * ratio;
        const double cap = all_rtk_ ? std::min(c_.max_scale_rtk, c_.max_scale) : c_.max_scale;
        k2_ = std::clamp(total, 1.0, cap * cap);
        q2_ = std::clamp(total / k2_, 1.0, c_.max_noise_scale * c_.max_noise_scale);
      }
      sum_ = 0.0;
      dof_ = fixes_ = 0;
      all_rtk_ = true;
    }
  }
  if (c_.inflate_after == 0 || rejected_run_ < c_.inflate_after || !std::isfinite(nis)) return 1.0;
  rejected_run_ = 0;
  ++inflations_;
  return std::clamp(nis / dim, 1.0, kMaxInflation);
}

}  // namespace navd
