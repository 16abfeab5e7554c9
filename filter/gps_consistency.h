// How far the GPS position fixes are trusted, judged from their own
// innovations (docs/filter.md, "GPS consistency"):
//
// - Receiver sigmas are scaled by what the innovations show. Over windows of
//   `window` position fixes, the sum of the NIS (each clipped at its gate, so
//   that one outlier counts as a rejection, not as evidence) is tested
//   against the chi-square distribution of sum(dim) degrees of freedom. While
//   the scale is 1 it changes only when the sum is above the 1 - 1e-6
//   quantile (consistent fixes leave the filter exactly as without the rule);
//   once above 1 it follows the mean NIS per degree of freedom window by
//   window, within [1, max_scale^2] in variance, or [1, max_scale_rtk^2]
//   over a window of RTK fixes only.
// - What the innovations show beyond that bound is the model's, not the
//   receiver's (motion the IMU's static noise does not describe): it goes
//   to a factor on the IMU's white-noise variance, within [1,
//   max_noise_scale^2]. Both factors follow the innovations down, the IMU's
//   first.
// - A run of rejected fixes means the model, not the fixes, is wrong (the
//   chance that `inflate_after` consecutive honest fixes fail a gate of
//   probability p is (1 - p)^n): the position, velocity and attitude
//   covariance is then
//   inflated by the factor that makes the last innovation consistent (its
//   NIS over its dimension, at most kMaxInflation), so the next fix is fused
//   instead of the filter coasting on an overconfident covariance. The reset
//   to GPS (gps.reset_after_rejected_s) stays the last resort. The navigator
//   keeps one for position fixes and one, without the IMU noise factor, for
//   velocity fixes.
//
// Pure: fixed-size state, no allocation.
#pragma once

#include <cstdint>

#include "core/samples.h"
#include "filter/filter_config.h"

namespace navd {

struct GpsConsistencyConfig {
  int window = 50;                // fixes per consistency test; 0: sigmas at face value
  double max_scale = 10.0;        // largest factor on the reported sigma
  int inflate_after = 3;          // consecutive rejections that inflate P; 0: never
  double max_scale_rtk = 3.0;     // the same as max_scale over a window of RTK (fixed or float) fixes only
  double max_noise_scale = 30.0;  // largest factor on the IMU's white-noise sigmas; 1: never
};

/// The floor on a fix's position sigma: gps.min_sigma_m, or its class's
/// floor when that is higher.
double gps_sigma_floor_m(const GpsConfig& c, GpsFix fix);

/// The consistency settings of the [gps] config for position fixes, or for
/// velocity fixes (their excess never goes to the IMU's noise: a position
/// fix is what shows the motion the model misses).
GpsConsistencyConfig consistency_config(const GpsConfig& c, bool velocity = false);

class GpsConsistency {
 public:
  explicit GpsConsistency(const GpsConsistencyConfig& c);

  /// Factor on the receiver's position variance (>= 1).
  double variance_scale() const { return k2_; }
  /// Factor on the variance of the IMU's white noise (>= 1): the part of the
  /// innovations' excess that the receiver's sigmas may not take.
  double noise_scale() const { return q2_; }

  /// One position fix's outcome: its NIS at the prior, dimension, gate,
  /// whether it was fused and whether it was an RTK (carrier-phase: fixed or
  /// float) fix. Returns the factor (> 1) to inflate the position, velocity
  /// and attitude covariance by, or 1.
  double observe(double nis, int dim, double gate, bool accepted, bool rtk = false);

  std::int64_t inflations() const { return inflations_; }

 private:
  GpsConsistencyConfig c_;
  double k2_ = 1.0, q2_ = 1.0;
  double sum_ = 0.0;
  int dof_ = 0, fixes_ = 0, rejected_run_ = 0;
  bool all_rtk_ = true;  // every fix of the open window an RTK fix
  std::int64_t inflations_ = 0;
  // The 1 - 1e-6 quantile of the window's sum, per degree of freedom, for
  // windows of 3-dimensional fixes (what a position fix is).
  double q_hi_per_dof_ = 0.0;
};

}  // namespace navd
