// A driver thread's raw records on their way to the recorder thread: a
// bounded single-producer/single-consumer byte queue
// (boost::lockfree::spsc_queue, allocated at construction) holding each
// record as a fixed header and its payload. The driver thread's record()
// never blocks, allocates or throws: a record that does not fit is dropped
// and counted, so a slow or full disk costs a driver nothing but the count.
#pragma once

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "drivers/raw_record.h"

namespace navd::daemon {

class RecordQueue final : public drv::RecordSink {
 public:
  /// capacity_bytes: headers and payloads together ([recording] queue_bytes).
  explicit RecordQueue(std::size_t capacity_bytes);

  /// Producer (the driver thread).
  void record(const drv::RawRecord& r) override;

  /// Consumer (the recorder thread): the next whole record into r, its
  /// payload in `payload` (grown as needed: the recorder thread may
  /// allocate). False when the queue holds no whole record.
  bool pop(drv::RawRecord& r, std::vector<std::uint8_t>& payload);

  std::uint64_t drops() const { return drops_.load(std::memory_order_relaxed); }
  std::size_t capacity() const { return capacity_; }

 private:
  struct Head {
    std::int64_t t_ns;
    std::uint32_t size;
    std::uint16_t stream;
    std::uint8_t kind;
  };
  boost::lockfree::spsc_queue<std::uint8_t> q_;
  const std::size_t capacity_;
  std::atomic<std::uint64_t> drops_{0};
};

}  // namespace navd::daemon
