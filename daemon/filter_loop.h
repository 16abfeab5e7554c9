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
  /// Samples that could not wait for an IMU sample (staging full): counted.
  std::uint64_t staging_drops() const { return staging_drops_; }

 private:
  SensorQueues& q_;
  runtime::FeedLoop feed_;
  RingBuffer<GpsSample> gps_;
  RingBuffer<MagSample> mag_;
  std::vector<drv::ImuReading> imu_batch_;
  std::vector<drv::GpsReading> gps_batch_;
  std::vector<drv::MagReading> mag_batch_;
  std::uint64_t staging_drops_ = 0;
};

}  // namespace navd::daemon
