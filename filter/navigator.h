// The navigation filter as its users drive it: samples in, solutions out.
//
// Fusion runs on a delayed horizon (as PX4 EKF2 does): IMU samples wait in
// the delay line (filter/delay_line.h) for delay_horizon_s and the
// error-state filter processes each one when it is that old, so GPS and
// magnetometer samples, which arrive late, are fused at their own time of
// validity. The output predictor (filter/output_predictor.h) carries the
// delayed estimate to the newest IMU sample through the waiting samples, with
// the same mechanization, so between corrections it is exactly the state the
// filter will reach; the jumps corrections cause are published with the
// solution (Solution::jump).
//
// Time comes only from sample timestamps: a run is a deterministic function
// of its inputs. Nothing here allocates after construction, throws, or
// blocks; faults are counted and recovered from.
#pragma once

#include <memory>

#include "filter/alignment.h"
#include "filter/delay_line.h"
#include "filter/epoch_collector.h"
#include "filter/gps_consistency.h"
#include "filter/iekf.h"
#include "filter/output_predictor.h"
#include "filter/propagation.h"
#include "filter/sensor_errors.h"
#include "filter/solution.h"
#include "filter/static_detector.h"

namespace navd {

class MagneticReference;

/// Receives the filter's own linearization, step by step (for the
/// observability Gramian of equation 4 and for tests).
class LinearizationObserver {
 public:
  virtual ~LinearizationObserver() = default;
  virtual void on_transition(std::int64_t t_ns, const StateMatrix& Phi) = 0;
  /// H of the accepted measurements of one epoch, evaluated at the posterior.
  virtual void on_measurement(std::int64_t t_ns, const JacobianMatrix& H, const MeasMatrix& R) = 0;
};

/// Update records kept for drain_updates(): a caller that drains after each
/// IMU sample never loses one (an epoch has at most kMaxModelsPerEpoch).
constexpr std::size_t kMaxUpdateRecords = 1024;

class Navigator {
 public:
  /// Validates cfg (throws std::invalid_argument naming the key). mag_ref
  /// must outlive the navigator; it may be null when the magnetometer is off.
  Navigator(const FilterConfig& cfg, const MagneticReference* mag_ref);
  ~Navigator();
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  /// Raw IMU sample; samples must come in time order (one not after the
  /// previous is rejected). A non-finite or implausible rate or force
  /// (core/plausibility.h) is rejected and degrades the status for 5 s; an
  /// implausible temperature is left out and the sample used. Without
  /// temperature states the sample must already be thermally compensated.
  void push_imu(const ImuSample& s);
  /// GPS solution; fused when the delayed horizon reaches its t_ns. One not
  /// after the previous fix taken (duplicate, out of order) is counted late.
  void push_gps(const GpsSample& g);
  /// Raw magnetometer reading in magnetometer axes; one not after the
  /// previous reading taken is counted late, a non-finite or implausible
  /// field invalid.
  void push_mag(const MagSample& m);

  bool aligned() const { return aligned_; }
  NavStatus status() const;
  /// The solution at the newest IMU sample; false while aligning. It costs a
  /// covariance step over the horizon: ask only when one is due.
  bool solution(Solution& out) const;
  /// The time solution() would give (the newest accepted IMU sample's), so
  /// that a caller can tell whether a solution is due without computing it.
  std::int64_t output_t_ns() const { return out_.state().t_ns; }
  const NavCounters& counters() const { return counters_; }
  const StateLayout& layout() const { return L_; }
  /// The delayed-horizon estimate and its covariance.
  const FilterState& state() const { return x_; }
  const StateMatrix& covariance() const { return P_; }

  /// The estimated sensor errors now (delayed horizon) with their
  /// covariance, for a warm start of a later run; n = 0 while aligning.
  SensorErrors sensor_errors() const;
  /// Starts the next alignment's sensor errors from e (a warm start; the
  /// caller inflates e.P) instead of zero with the config's initial sigmas.
  /// The accelerometer temperature states are not taken: they start from
  /// the sensors' readings, as always. False, and nothing changes, when e
  /// is not usable() for this layout or the filter is already aligned.
  bool set_initial_sensor_errors(const SensorErrors& e);

  /// Moves up to max pending update records (NIS log) to out; returns how many.
  int drain_updates(UpdateRecord* out, int max);
  void set_observer(LinearizationObserver* obs) { observer_ = obs; }

 private:
  void accept_imu(const ImuSample& s);  // a plausible sample, after the previous one
  // False (late) when due before the delayed state or not after the last one
  // taken of its sensor (last_in_ns, advanced when true).
  bool in_order(std::int64_t t_ns, std::int64_t& last_in_ns) const;
  // A fix stamped t is valid at IMU time t plus this: the time-offset
  // state's value, or before alignment its configured start.
  std::int64_t gps_offset_ns() const;
  void process_delayed(const ImuSample& s);
  void predict(const ImuSample& s);
  void linearize_next(const ImuSample& s);
  void add_static(const ImuSample& s);
  void fuse_epoch(const ImuSample& s, std::int64_t previous_t_ns);
  void reset_to_gps(const GpsSample& g);
  void inflate_nav(double factor);
  void record(std::int64_t t_ns, const UpdateStats& st);
  bool healthy() const;
  void apply_initial_sensor_errors();

  FilterConfig cfg_;
  StateLayout L_;
  ImuCorrector imu_;
  CovariancePropagator prop_;
  IteratedUpdate iekf_;
  StaticDetector static_;
  Aligner aligner_;
  std::int64_t half_period_ns_;
  EpochCollector collector_;
  GpsConsistency gps_check_;      // position fixes: sigma scale and inflation
  GpsConsistency gps_vel_check_;  // velocity fixes: sigma scale and inflation
  DelayLine delay_;  // samples the delayed filter has not reached yet
  RingBuffer<UpdateRecord> records_;

  bool aligned_ = false;
  // How far the vehicle has turned about the vertical since alignment (rad):
  // the lever arm is a consider state until it exceeds gps.lever_arm_turn_rad.
  double turned_rad_ = 0.0;
  ImuSample prev_;  // last sample processed by the delayed filter
  FilterState x_;
  StateMatrix P_;
  SensorErrors initial_errors_;  // n = 0: none (cold start)

  earth::GravityCache gravity_;  // along the delayed filter's track
  OutputPredictor out_;          // at the newest sample
  // The delayed filter's next step (the oldest waiting sample), linearized
  // once the newest sample is in: the solution's covariance and the step
  // itself share it. t_ns is INT64_MIN when there is none.
  struct NextStep {
    std::int64_t t_ns = INT64_MIN, prev_t_ns = INT64_MIN;
    ImuIncrement inc;
    CovariancePropagator::Step step;
  };
  NextStep next_;
  bool corrected_ = false;

  std::int64_t last_gps_ok_ns_ = INT64_MIN, last_fault_ns_ = INT64_MIN;
  std::int64_t last_reset_ns_ = INT64_MIN;
  std::int64_t last_gps_in_ns_ = INT64_MIN, last_mag_in_ns_ = INT64_MIN;  // newest taken by push_*
  NavCounters counters_;
  LinearizationObserver* observer_ = nullptr;
};

}  // namespace navd
