#include "filter/static_detector.h"

#include <cmath>
#include <stdexcept>

namespace navd {

StaticDetector::StaticDetector(const ConstraintConfig& cfg, double imu_rate_hz) : cfg_(cfg) {
  const int n = static_cast<int>(std::lround(cfg.static_window_s * imu_rate_hz));
  if (n < 2) throw std::invalid_argument("constraints.static_window_s must span at least 2 IMU samples");
  window_.resize(n);
  reset();
}

void StaticDetector::reset() {
  next_ = count_ = 0;
  sum_w_.setZero();
  sum_f_.setZero();
  sq_w_.setZero();
  sq_f_.setZero();
}

void StaticDetector::add(const Eigen::Vector3d& w, const Eigen::Vector3d& f) {
  auto& slot = window_[next_];
  if (count_ == static_cast<int>(window_.size())) {
    sum_w_ -= slot.head<3>();
    sum_f_ -= slot.tail<3>();
    sq_w_ -= slot.head<3>().cwiseAbs2();
    sq_f_ -= slot.tail<3>().cwiseAbs2();
  } else {
    ++count_;
  }
  slot << w, f;
  sum_w_ += w;
  sum_f_ += f;
  sq_w_ += w.cwiseAbs2();
  sq_f_ += f.cwiseAbs2();
  next_ = (next_ + 1) % static_cast<int>(window_.size());
}

void StaticDetector::set_gps_speed(double speed_mps, double sigma_mps, std::int64_t t_ns) {
  gps_speed_mps_ = speed_mps;
  gps_sigma_mps_ = sigma_mps;
  gps_t_ns_ = t_ns;
}

bool StaticDetector::is_static(std::int64_t t_ns) const {
  if (count_ < static_cast<int>(window_.size())) return false;
  const double k = 1.0 / count_;
  const Eigen::Vector3d var_w = (sq_w_ * k - (sum_w_ * k).cwiseAbs2()).cwiseMax(0.0);
  const Eigen::Vector3d var_f = (sq_f_ * k - (sum_f_ * k).cwiseAbs2()).cwiseMax(0.0);
  if (std::sqrt(var_w.maxCoeff()) > cfg_.static_gyro_std_radps) return false;
  if (std::sqrt(var_f.maxCoeff()) > cfg_.static_accel_std_mps2) return false;
  if ((sum_w_ * k).norm() > cfg_.static_rate_radps) return false;
  const bool gps_recent = gps_t_ns_ != INT64_MIN && t_ns - gps_t_ns_ < 2'000'000'000;
  // The speed of a receiver at rest is the norm of its velocity noise.
  return !gps_recent || gps_speed_mps_ - 3.0 * gps_sigma_mps_ < cfg_.static_gps_speed_mps;
}

}  // namespace navd
