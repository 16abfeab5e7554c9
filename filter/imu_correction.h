// Applying the estimated IMU errors (equation 1, and the thermal model when
// the filter carries the temperature states) to raw samples, and the
// Jacobians of the corrected outputs with respect to the error states.
//
//   f = M_a^-1 (f_m - b_a - b_T(T)),   w = M_g^-1 (w_m - b_g)
//   df = -M_a^-1 (db_a + diag(b_T'(T)) dT + dM_a f),
//   dw = -M_g^-1 (db_g + dM_g w)
// For increments the biases multiply the interval length.
#pragma once

#include "filter/filter_config.h"
#include "filter/filter_state.h"
#include "core/samples.h"

namespace navd {

using RowBlock3 = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxStates>;

/// The sample as rates: increments divided by their interval dt_s.
inline ImuSample as_rate(const ImuSample& s, double dt_s) {
  if (!s.increments) return s;
  ImuSample r = s;
  r.w_ib_b_radps /= dt_s;
  r.f_b_mps2 /= dt_s;
  r.increments = false;
  return r;
}

class ImuCorrector {
 public:
  /// With the accelerometer-temperature states on, the thermal model is
  /// applied here; otherwise samples arrive already compensated.
  ImuCorrector(const ImuConfig& cfg, const StateLayout& L);

  /// Corrected rate (rad/s) and specific force (m/s^2), or corrected
  /// increments when the sample carries increments (dt_s is their interval).
  void correct(const FilterState& x, const ImuSample& s, double dt_s, Eigen::Vector3d& w_or_dtheta,
               Eigen::Vector3d& f_or_dv) const;

  /// d(f_true)/d(dx): 3 x n, from the corrected specific force f_b_mps2.
  void accel_jacobian(const FilterState& x, const Eigen::Vector3d& f_b_mps2, RowBlock3& J) const;
  /// d(w_true)/d(dx): 3 x n, from the corrected rate w_ib_b_radps.
  void gyro_jacobian(const FilterState& x, const Eigen::Vector3d& w_ib_b_radps, RowBlock3& J) const;

  bool thermal_in_filter() const { return thermal_in_filter_; }
  SampleTiming timing() const { return timing_; }

 private:
  const ThermalModel thermal_;
  const StateLayout L_;
  const bool thermal_in_filter_;
  const SampleTiming timing_;
};

}  // namespace navd
