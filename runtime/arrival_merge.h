// Puts the sensors' samples into arrival order for the FeedLoop: before each
// IMU sample, every GPS sample that had arrived by its time (t_rx_ns) and
// every magnetometer sample up to its time. The batch run (run_inputs, over
// vectors) and the daemon's filter thread (over the buffers it drains its
// queues into) both merge here, which is what makes `navtool run --log` and
// `navd --replay` agree. Each stream must itself be in arrival order.
#pragma once

#include <cstddef>
#include <vector>

#include "runtime/feed_loop.h"

namespace navd::runtime {

/// Fifo: empty(), front(), pop(), as RingBuffer and VectorFifo have them.
template <class GpsFifo, class MagFifo>
void feed_in_arrival_order(const ImuSample& s, GpsFifo& gps, MagFifo& mag, FeedLoop& loop) {
  while (!gps.empty() && gps.front().t_rx_ns <= s.t_ns) {
    loop.gps(gps.front());
    gps.pop();
  }
  while (!mag.empty() && mag.front().t_ns <= s.t_ns) {
    loop.mag(mag.front());
    mag.pop();
  }
  loop.imu(s);
}

/// A vector read front to back as a fifo, without copying it.
template <class T>
class VectorFifo {
 public:
  explicit VectorFifo(const std::vector<T>& v) : v_(v) {}
  bool empty() const { return i_ == v_.size(); }
  const T& front() const { return v_[i_]; }
  void pop() { ++i_; }

 private:
  const std::vector<T>& v_;
  std::size_t i_ = 0;
};

}  // namespace navd::runtime
