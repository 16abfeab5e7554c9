// The output predictor (compare PX4 EKF2's output_predictor): the delayed
// estimate carried to the newest IMU sample through the samples still in the
// delay line, with the delayed filter's own mechanization, so that between
// corrections it is exactly the state the delayed filter will reach.
//
// After a correction of the delayed estimate (an update or a reset) it is
// carried through the whole delay line again; otherwise it takes one step per
// sample. Each such re-carry moves the output against where one step would
// have put it: that jump is published (OutputJump, as ArduPilot EKF3's
// getLastPosNorthEastReset and getLastYawResetAngle do), so that a consumer
// can tell a jump from motion.
#pragma once

#include <cstdint>

#include "core/samples.h"
#include "filter/imu_correction.h"
#include "filter/ring_buffer.h"
#include "filter/solution.h"
#include "filter/strapdown.h"

namespace navd {

/// One mechanization step from prev to cur with the estimated sensor errors
/// of x; an interval longer than max_gap_s is coasted (docs/filter.md, "IMU
/// gaps"): position advances with the velocity, velocity and attitude hold.
/// Returns true when it coasted.
bool navigation_step(NavState& s, const ImuIncrement& inc, earth::GravityCache& gravity, double max_gap_s);

/// The compensated increment of the interval (prev, cur] with x's sensor
/// errors, under the IMU's sample timing (SampleTiming): instant rates as
/// linear between the samples, a mean before the stamp as cur's value held
/// over the interval (two-sample coning and sculling with prev's), a mean
/// after it as prev's value held.
ImuIncrement imu_increment(const ImuCorrector& imu, const FilterState& x, const ImuSample& prev,
                           const ImuSample& cur);

class OutputPredictor {
 public:
  OutputPredictor(const ImuCorrector& imu, const Eigen::Matrix3d& C_b_v, double max_gap_s);

  /// Before alignment: s is the newest sample, there is no output yet.
  void observe(const ImuSample& s);
  /// The newest sample s is in; pending is the delay line after the delayed
  /// filter took what was due (its newest element is s, unless it is empty),
  /// x the delayed estimate at delayed_prev. corrected: x was corrected
  /// since the last call.
  void advance(const FilterState& x, const ImuSample& delayed_prev, const RingBuffer<ImuSample>& pending,
               const ImuSample& s, bool corrected);

  const NavState& state() const { return out_; }
  /// The newest sample (the output's time).
  const ImuSample& newest() const { return newest_; }
  bool has_newest() const { return have_newest_; }
  const OutputJump& last_jump() const { return jump_; }

 private:
  void carry_through(const FilterState& x, const ImuSample& delayed_prev, const RingBuffer<ImuSample>& pending);
  void record_jump(const NavState& stepped);

  const ImuCorrector& imu_;
  const Eigen::Matrix3d C_b_v_;
  const double max_gap_s_;
  earth::GravityCache gravity_;  // along the output's track
  NavState out_;
  ImuSample newest_;
  bool have_newest_ = false;
  bool have_out_ = false;
  OutputJump jump_;
};

}  // namespace navd
