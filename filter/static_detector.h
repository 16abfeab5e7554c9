// Detects a vehicle at rest from the spread of the raw IMU outputs over a
// sliding window and, when GPS is available, its speed. Without vibration a
// constant-velocity run looks static to an IMU, so a recent GPS speed above
// the threshold vetoes the decision.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "filter/filter_config.h"

namespace navd {

class StaticDetector {
 public:
  StaticDetector(const ConstraintConfig& cfg, double imu_rate_hz);
  void add(const Eigen::Vector3d& w_raw, const Eigen::Vector3d& f_raw);
  /// speed_mps: GPS speed; sigma_mps: its one-sigma noise per axis.
  void set_gps_speed(double speed_mps, double sigma_mps, std::int64_t t_ns);
  /// At rest at time t_ns (the time of the last sample added).
  bool is_static(std::int64_t t_ns) const;
  Eigen::Vector3d mean_w() const { return sum_w_ / static_cast<double>(count_); }
  Eigen::Vector3d mean_f() const { return sum_f_ / static_cast<double>(count_); }
  int count() const { return count_; }
  void reset();

 private:
  ConstraintConfig cfg_;
  std::vector<Eigen::Matrix<double, 6, 1>> window_;
  int next_ = 0, count_ = 0;
  Eigen::Vector3d sum_w_, sum_f_, sq_w_, sq_f_;
  double gps_speed_mps_ = 0.0, gps_sigma_mps_ = 0.0;
  std::int64_t gps_t_ns_ = INT64_MIN;
};

}  // namespace navd
