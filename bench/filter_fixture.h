// A filter in a realistic mid-drive state for the kernel benchmarks: the van
// site (52 N, 4.37 E), driving at 10 m/s, non-zero sensor errors, and a
// covariance whose correlations have filled in by propagating it for 10 s
// from the initial sigmas, so the kernels see the dense P they see in a run.
#pragma once

#include "filter/imu_correction.h"
#include "filter/propagation.h"
#include "filter/strapdown.h"

namespace navd::bench {

/// The state sets benchmarked, by their number of active error states:
/// 15 pos, vel, att, accel bias, gyro bias; 18 adds the accelerometer
/// temperatures (with a third-order thermal model); 21 adds the accelerometer
/// scale factors to the 18; 40 is every block.
FilterConfig config_with_states(int n);

struct FilterFixture {
  explicit FilterFixture(const FilterConfig& cfg);

  FilterConfig cfg;
  StateLayout L;
  ImuCorrector imu;
  CovariancePropagator prop;
  FilterState x;
  StateMatrix P;
  ImuSample prev, cur;  // two consecutive raw samples, 5 ms apart
  double dt_s;

  /// One predict step exactly as Navigator::predict does it: correct both
  /// samples, increments from rates, covariance propagation, strapdown.
  void predict(FilterState& xs, StateMatrix& Ps) const;
};

}  // namespace navd::bench
