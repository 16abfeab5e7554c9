#include "daemon/solution_writer.h"

#include <chrono>
#include <stdexcept>

namespace navd::daemon {
namespace {

std::size_t check(std::size_t capacity) {
  if (capacity == 0) throw std::invalid_argument("a solution writer needs a capacity of at least 1");
  return capacity;
}

// Waiting sides sleep rather than spin: the filter loop fills a queue of a
// few hundred solutions in about a millisecond, and empties none.
constexpr std::chrono::microseconds kWait{50};

}  // namespace

SolutionWriter::SolutionWriter(std::unique_ptr<runtime::SolutionCsvWriter> csv, std::size_t capacity)
    : csv_(std::move(csv)), q_(check(capacity)) {
  thread_ = std::thread([this] { run(); });
}

SolutionWriter::~SolutionWriter() { join(); }

void SolutionWriter::write(const Solution& s) {
  while (!q_.push(s)) std::this_thread::sleep_for(kWait);
}

void SolutionWriter::run() {
  for (;;) {
    const bool last = done_.load(std::memory_order_acquire);
    if (q_.consume_all([this](const Solution& s) { csv_->write(s); }) == 0) {
      // done_ is set after the producer's last push: read as set before a
      // pass that finds nothing, everything has been written.
      if (last) return;
      std::this_thread::sleep_for(kWait);
    }
  }
}

void SolutionWriter::join() {
  done_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
}

void SolutionWriter::close() {
  join();
  csv_->close();
}

}  // namespace navd::daemon
