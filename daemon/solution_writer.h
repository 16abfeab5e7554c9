// `navd --replay --output`: solution.csv formatted and written by a thread of
// its own, so that the filter loop, which produces a solution every few
// microseconds, never waits for number formatting or the disk (in a fast
// replay of the van drive at 200 Hz they are a sixth of the work).
//
// Contract: one thread calls write() (the producer), the writer thread is
// the only consumer; the queue is allocated once, in the constructor. The
// replay must lose nothing and stay deterministic: write() waits while the
// queue is full (never drops), and the rows are written in the order they
// were handed over, by the same SolutionCsvWriter, so the file is byte for
// byte the one a single thread writes.
#pragma once

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstddef>
#include <memory>
#include <string>
#include <thread>

#include "runtime/solution_csv.h"

namespace navd::daemon {

class SolutionWriter {
 public:
  /// Starts the writer thread; `capacity` solutions may wait (at least 1).
  SolutionWriter(std::unique_ptr<runtime::SolutionCsvWriter> csv, std::size_t capacity);
  /// Joins the thread; a writer that was not closed drops its error.
  ~SolutionWriter();
  SolutionWriter(const SolutionWriter&) = delete;
  SolutionWriter& operator=(const SolutionWriter&) = delete;

  /// Producer side: queues a copy of s, waiting while the queue is full.
  void write(const Solution& s);
  /// Writes what is queued, closes the file and joins the thread; throws
  /// what SolutionCsvWriter::close throws (a write error names the file).
  void close();

 private:
  void run();
  void join();

  std::unique_ptr<runtime::SolutionCsvWriter> csv_;
  boost::lockfree::spsc_queue<Solution> q_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace navd::daemon
