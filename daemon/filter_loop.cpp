#include "daemon/filter_loop.h"

#include "runtime/arrival_merge.h"

namespace navd::daemon {

FilterLoop::FilterLoop(const NavdConfig& cfg, const MagneticReference* mag_ref, bool imu_compensated,
                       runtime::FeedSinks sinks, SensorQueues& queues)
    : q_(queues),
      feed_(cfg, mag_ref, imu_compensated, std::move(sinks)),
      gps_(queues.gps.capacity()),
      mag_(queues.mag.capacity()),
      imu_batch_(queues.imu.capacity()),
      gps_batch_(queues.gps.capacity()),
      mag_batch_(queues.mag.capacity()) {}

std::size_t FilterLoop::tick() {
  // GPS and magnetometer first: a sample that arrived before an IMU sample
  // this tick drains must be staged before that IMU sample is fed.
  const std::size_t ng = q_.gps.pop(gps_batch_.data(), gps_batch_.size());
  for (std::size_t i = 0; i < ng; ++i)
    if (!gps_.push(gps_batch_[i].payload)) ++staging_drops_;
  const std::size_t nm = q_.mag.pop(mag_batch_.data(), mag_batch_.size());
  for (std::size_t i = 0; i < nm; ++i)
    if (!mag_.push(mag_batch_[i].payload)) ++staging_drops_;
  const std::size_t ni = q_.imu.pop(imu_batch_.data(), imu_batch_.size());
  for (std::size_t i = 0; i < ni; ++i) runtime::feed_in_arrival_order(imu_batch_[i].payload, gps_, mag_, feed_);
  return ni;
}

}  // namespace navd::daemon
