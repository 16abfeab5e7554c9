// The sensor's 16-bit sample counter (serial and CAN fluxgates): tells the
// next sample from a repeat, a gap and a restart, and counts them.
#pragma once

#include <cstdint>

#include "drivers/sample.h"

namespace navd::drv {

class MagSequence {
 public:
  enum class Step { Next, Gap, Repeat, Restart };

  /// Classifies counter `seq` against the last one accepted and accepts it
  /// unless it repeats the last one. A forward jump of d (1 < d < 32768,
  /// modulo 2^16) misses d - 1 samples; a backward jump is a sensor restart
  /// (or reordering), accepted. The first counter seen is Next.
  Step step(std::uint16_t seq);

  std::uint64_t missed() const { return missed_; }
  std::uint64_t repeats() const { return repeats_; }
  std::uint64_t restarts() const { return restarts_; }
  /// "missed_seq", "repeated_seq", "seq_restarts".
  void visit_counters(const CounterVisitor& v) const;

 private:
  bool started_ = false;
  std::uint16_t last_ = 0;
  std::uint64_t missed_ = 0, repeats_ = 0, restarts_ = 0;
};

}  // namespace navd::drv
