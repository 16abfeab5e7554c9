#include "drivers/mag/mag_sequence.h"

namespace navd::drv {

MagSequence::Step MagSequence::step(std::uint16_t seq) {
  if (!started_) {
    started_ = true;
    last_ = seq;
    return Step::Next;
  }
  const auto d = static_cast<std::uint16_t>(seq - last_);
  if (d == 0) {
    ++repeats_;
    return Step::Repeat;
  }
  last_ = seq;
  if (d == 1) return Step::Next;
  if (d < 0x8000) {
    missed_ += d - 1u;
    return Step::Gap;
  }
  ++restarts_;
  return Step::Restart;
}

void MagSequence::visit_counters(const CounterVisitor& v) const {
  v("missed_seq", missed_);
  v("repeated_seq", repeats_);
  v("seq_restarts", restarts_);
}

}  // namespace navd::drv
