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

namespace {

template <class Reading>
void count_arrivals(const Reading* r, std::size_t n, ArrivalStats& a) {
  if (n == 0) return;
  a.count += n;
  a.last_arrival_ns = r[n - 1].meta.t_arrival_ns;
}

}  // namespace

std::size_t FilterLoop::tick() {
  // GPS and magnetometer first: a sample that arrived before an IMU sample
  // this tick drains must be staged before that IMU sample is fed.
  const std::size_t ng = q_.gps.pop(gps_batch_.data(), gps_batch_.size());
  for (std::size_t i = 0; i < ng; ++i) {
    const GpsSample& g = gps_batch_[i].payload;
    if (g.has_gps_time) {
      have_gps_time_ = true;
      gps_minus_mono_ns_ = g.gps_time_ns - g.t_ns;
      leap_s_ = g.leap_s;
    }
    if (!gps_.push(g)) ++staging_drops_;
  }
  count_arrivals(gps_batch_.data(), ng, arrivals_[static_cast<int>(drv::Source::Gps)]);
  const std::size_t nm = q_.mag.pop(mag_batch_.data(), mag_batch_.size());
  for (std::size_t i = 0; i < nm; ++i)
    if (!mag_.push(mag_batch_[i].payload)) ++staging_drops_;
  ArrivalStats& am = arrivals_[static_cast<int>(drv::Source::Mag)];
  count_arrivals(mag_batch_.data(), nm, am);
  if (nm > 0) {
    am.has_temperature = mag_batch_[nm - 1].payload.has_temperature;
    am.temp_C = mag_batch_[nm - 1].payload.temp_C;
  }
  const std::size_t ni = q_.imu.pop(imu_batch_.data(), imu_batch_.size());
  for (std::size_t i = 0; i < ni; ++i) {
    feeding_arrival_ns_ = imu_batch_[i].meta.t_arrival_ns;
    runtime::feed_in_arrival_order(imu_batch_[i].payload, gps_, mag_, feed_);
  }
  ArrivalStats& ai = arrivals_[static_cast<int>(drv::Source::Imu)];
  count_arrivals(imu_batch_.data(), ni, ai);
  if (ni > 0) {
    const ImuSample& s = imu_batch_[ni - 1].payload;
    ai.has_temperature = s.has_temperature;
    ai.temp_C = s.temp_a_C.mean();
  }
  return ni;
}

runtime::GpsTime FilterLoop::gps_time_at(std::int64_t t_ns) const {
  runtime::GpsTime t;
  t.valid = have_gps_time_;
  t.gps_ns = t_ns + gps_minus_mono_ns_;
  t.leap_s = leap_s_;
  return t;
}

}  // namespace navd::daemon
