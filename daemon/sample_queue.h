// Bounded single-producer/single-consumer lock-free queues between a sensor's
// driver thread (producer) and the filter thread (consumer), on
// boost::lockfree::spsc_queue.
//
// Contract: exactly one thread pushes and one thread pops; storage is
// allocated once, in the constructor; push and pop never block, allocate or
// throw. When the queue is full the NEW sample is dropped and counted (the
// filter has already planned around the older ones; the driver thread must
// never wait): see docs/daemon.md. The consumer tracks the high-water mark.
#pragma once

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace navd::daemon {

template <class T>
class SampleQueue {
 public:
  using value_type = T;

  explicit SampleQueue(std::size_t capacity) : q_(check(capacity)), capacity_(capacity) {}

  /// Producer side. False (and counted) when full.
  bool push(const T& v) {
    if (q_.push(v)) return true;
    drops_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  /// Producer side: no room for another sample now.
  bool full() const { return q_.write_available() == 0; }
  /// Consumer side: pops up to max into out; returns how many.
  std::size_t pop(T* out, std::size_t max) {
    const std::size_t waiting = q_.read_available();
    if (waiting > high_water_.load(std::memory_order_relaxed))
      high_water_.store(waiting, std::memory_order_relaxed);
    return q_.pop(out, max);
  }

  std::size_t capacity() const { return capacity_; }
  std::uint64_t drops() const { return drops_.load(std::memory_order_relaxed); }
  std::size_t high_water() const { return high_water_.load(std::memory_order_relaxed); }

 private:
  static std::size_t check(std::size_t capacity) {
    if (capacity == 0) throw std::invalid_argument("a sample queue needs a capacity of at least 1");
    return capacity;
  }
  boost::lockfree::spsc_queue<T> q_;
  const std::size_t capacity_;
  std::atomic<std::uint64_t> drops_{0};
  std::atomic<std::size_t> high_water_{0};
};

}  // namespace navd::daemon
