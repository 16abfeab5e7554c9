// The filter thread's work, one tick at a time: drain every sensor queue,
// put the samples into arrival order (runtime/arrival_merge.h) and feed them
// to the one feeding loop (runtime/feed_loop.h). navd live calls tick() from
// its fixed-rate filter thread; `navd --replay` calls it after pushing each
// slice of a recording into the same queues, so both run this code.
//
// After construction tick() neither allocates nor blocks: the queues, the
// staging buffers and the drain buffer are allocated here.
#pragma once

#include <cstddef>
#include <vector>

#include "daemon/sample_queue.h"
#include "drivers/sample.h"
#include "filter/ring_buffer.h"
#include "runtime/feed_loop.h"
#include "runtime/nav_report.h"

namespace navd::daemon {

struct QueueSizes {
  std::size_t imu = 1024, gps = 64, mag = 256;
};

/// The queues the driver threads push into.
struct SensorQueues {
  explicit SensorQueues(const QueueSizes& n) : imu(n.imu), gps(n.gps), mag(n.mag) {}
  SampleQueue<drv::ImuReading> imu;
  SampleQueue<drv::GpsReading> gps;
  SampleQueue<drv::MagReading> mag;
};

/// What the drained samples of one sensor say, for STATUS.
struct ArrivalStats {
  std::uint64_t count = 0;               // samples drained since start
  std::int64_t last_arrival_ns = INT64_MIN;  // CLOCK_MONOTONIC stamp of the newest one's arrival
  bool has_temperature = false;          // the newest one's sensor temperature
  double temp_C = 0.0;
};

class FilterLoop {
 public:
  /// Throws std::invalid_argument for a config the Navigator rejects.
  FilterLoop(const NavdConfig& cfg, const MagneticReference* mag_ref, bool imu_compensated,
             runtime::FeedSinks sinks, SensorQueues& queues);

  /// Drains the queues and feeds every IMU sample, with what arrived before
  /// it. GPS and magnetometer samples newer than the newest IMU sample wait
  /// for the next tick. Returns the number of IMU samples fed.
  std::size_t tick();

  const runtime::FeedLoop& feed() const { return feed_; }
  bool warm_start(const SensorErrors& e) { return feed_.warm_start(e); }
  /// Samples that could not wait for an IMU sample (staging full): counted.
  std::uint64_t staging_drops() const { return staging_drops_; }
  const ArrivalStats& arrivals(drv::Source s) const { return arrivals_[static_cast<int>(s)]; }
  /// The arrival stamp of the IMU sample being fed (within the solution
  /// sink: the one the solution is at, the newest); 0 before any.
  std::int64_t feeding_arrival_ns() const { return feeding_arrival_ns_; }
  /// GPS time at monotonic time t_ns, from the newest GPS sample that
  /// carried the receiver's time (invalid before the first).
  runtime::GpsTime gps_time_at(std::int64_t t_ns) const;

 private:
  SensorQueues& q_;
  runtime::FeedLoop feed_;
  RingBuffer<GpsSample> gps_;
  RingBuffer<MagSample> mag_;
  std::vector<drv::ImuReading> imu_batch_;
  std::vector<drv::GpsReading> gps_batch_;
  std::vector<drv::MagReading> mag_batch_;
  std::uint64_t staging_drops_ = 0;
  ArrivalStats arrivals_[3];
  std::int64_t feeding_arrival_ns_ = 0;
  bool have_gps_time_ = false;
  std::int64_t gps_minus_mono_ns_ = 0;
  int leap_s_ = 18;
};

}  // namespace navd::daemon
