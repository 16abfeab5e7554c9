// The one feeding loop from samples to solutions, shared by `navtool run`,
// `navd --replay` and navd live: the thermal rule (config/thermal_rule.h),
// the Navigator, its update records, and the output grid (a solution every
// 1 / [output] rate_hz, on the grid of that period, at the IMU sample nearest
// to each grid time). A solution is computed only when one is due.
//
// Samples must come in arrival order: every GPS and magnetometer sample that
// arrived by an IMU sample's time before that sample (ArrivalMerge does
// that). No allocation after construction; never throws after it.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include "config/config_loader.h"
#include "filter/navigator.h"

namespace navd::runtime {

/// Receives each solution at the output rate, and the update records.
struct FeedSinks {
  std::function<void(const Solution&)> solution;
  std::function<void(const UpdateRecord&)> update;  // may be empty
  LinearizationObserver* observer = nullptr;        // the filter's Phi, H, R (navtool obs); may be null
};

struct FeedResult {
  NavCounters counters;
  std::size_t solutions = 0;
  double aligned_at_s = std::numeric_limits<double>::quiet_NaN();
  std::size_t thermal_compensated = 0;  // samples compensated before the filter
};

class FeedLoop {
 public:
  /// imu_compensated: the IMU samples arrive with the thermal bias already
  /// removed (the decoder did it), so this loop must not remove it again.
  /// Throws std::invalid_argument for a config the Navigator rejects.
  FeedLoop(const NavdConfig& cfg, const MagneticReference* mag_ref, bool imu_compensated, FeedSinks sinks);

  void gps(const GpsSample& g) { nav_.push_gps(g); }
  void mag(const MagSample& m) { nav_.push_mag(m); }
  void imu(const ImuSample& s);

  const Navigator& navigator() const { return nav_; }
  /// Navigator::set_initial_sensor_errors (a warm start), before the first sample.
  bool warm_start(const SensorErrors& e) { return nav_.set_initial_sensor_errors(e); }
  FeedResult result() const;

 private:
  Navigator nav_;
  FeedSinks sinks_;
  const ThermalModel thermal_;
  const bool compensate_;
  const double nominal_dt_s_;
  const std::int64_t out_period_ns_, half_imu_ns_;
  std::int64_t next_out_ns_ = std::numeric_limits<std::int64_t>::min();
  std::int64_t prev_imu_ns_ = std::numeric_limits<std::int64_t>::min();
  FeedResult res_;
  Solution sol_;
};

/// A printable multi-line summary of a run's counters.
std::string run_summary(const FeedResult& r);

}  // namespace navd::runtime
