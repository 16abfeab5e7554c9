// The delay line of the fused-on-a-delayed-horizon design (PX4 EKF2's
// buffers): the IMU, GPS and magnetometer samples that the delayed filter has
// not reached yet, in fixed-capacity FIFOs allocated at construction.
//
// Capacities, for a horizon h (filter.delay_horizon_s) and a sensor's
// highest rate f:  n = ceil(2 h f) + 16.
// A buffer holds what arrives within one horizon; the factor 2 absorbs
// arrival bursts (a late batch of a serial line, a clock running fast) and
// the 16 the samples that arrive up to half an IMU period ahead, so that a
// buffer that follows its sensor never fills. The rates are imu.rate_hz for
// the IMU and, since the config does not give the aiding rates, the fastest
// rate navd's GPS and magnetometer decoders deliver (kMaxGpsRate_hz,
// kMaxMagRate_hz). A full IMU buffer makes the delayed filter process its
// oldest sample early (the horizon shrinks by one sample, counted as
// imu_overflow); a full GPS or magnetometer buffer drops its oldest sample
// (gps_dropped, mag_dropped).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/samples.h"
#include "filter/filter_config.h"
#include "filter/ring_buffer.h"

namespace navd {

/// Fastest fix rate of the receivers navd decodes (u-blox F9 and the like
/// reach 25 Hz), twice over.
constexpr double kMaxGpsRate_hz = 50.0;
/// Fastest magnetometer output navd decodes (fluxgate modules poll at up to
/// a few hundred Hz).
constexpr double kMaxMagRate_hz = 500.0;

/// ceil(2 h f) + 16, the documented capacity of a buffer.
std::size_t delay_line_capacity(double horizon_s, double rate_hz);

class DelayLine {
 public:
  explicit DelayLine(const FilterConfig& cfg);

  std::int64_t horizon_ns() const { return horizon_ns_; }
  /// True when the oldest waiting IMU sample is a horizon behind newest_t_ns.
  bool imu_due(std::int64_t newest_t_ns) const {
    return !imu.empty() && imu.front().t_ns <= newest_t_ns - horizon_ns_;
  }

  RingBuffer<ImuSample> imu;
  RingBuffer<GpsSample> gps;
  RingBuffer<MagSample> mag;

 private:
  std::int64_t horizon_ns_;
};

}  // namespace navd
