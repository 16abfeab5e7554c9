#include "drivers/gps/gps_cycle.h"

namespace navd::drv::gps {

void CycleTracker::handed_on(const Epoch& e) {
  handed_seen_ = e.seen;
  if (e.has_tag) {
    handed_tags_[handed_count_ % 2] = e.tag;
    ++handed_count_;
  }
}

bool CycleTracker::was_handed_on(std::int64_t tag) const {
  for (int i = 0; i < handed_count_ && i < 2; ++i) {
    if (handed_tags_[i] == tag) return true;
  }
  return false;
}

CycleTracker::Begin CycleTracker::begin(bool timed, std::int64_t tag, int type) {
  const std::uint64_t bit = std::uint64_t{1} << type;
  Begin b;
  if (!timed) {
    if (!open_.active) {
      b.open_new = true;
      open_ = Epoch{true, false, 0, 0};
    }
    open_.seen |= bit;
    return b;
  }
  if (open_.active && open_.has_tag && tag == open_.tag) {
    open_.seen |= bit;
    return b;
  }
  if (prev_.active && tag == prev_.tag) {
    prev_.seen |= bit;
    b.slot = Slot::Previous;
    return b;
  }
  if (was_handed_on(tag)) {
    cycle_ = (cycle_ != 0 ? cycle_ : handed_seen_) | bit;
    b.slot = Slot::Late;
    return b;
  }
  if (open_.active && !open_.has_tag) {  // untimed messages so far: the tag is this one
    open_.has_tag = true;
    open_.tag = tag;
    open_.seen |= bit;
    return b;
  }
  if (prev_.active) {  // two tags on: it will get nothing more
    b.close_previous = true;
    cycle_ = prev_.seen;
    handed_on(prev_);
    prev_.active = false;
  }
  if (open_.active) {
    if (cycle_ == 0) {
      b.close_open = true;
      cycle_ = open_.seen;
      handed_on(open_);
    } else {
      b.shift = true;
      prev_ = open_;
    }
  }
  b.open_new = true;
  open_ = Epoch{true, true, tag, bit};
  return b;
}

CycleTracker::Complete CycleTracker::complete(bool whole) {
  Complete c;
  const auto full = [this](const Epoch& e) { return (e.seen & cycle_) == cycle_; };
  if (prev_.active && cycle_ != 0 && full(prev_)) c.previous = true;
  if (open_.active && open_.has_tag && (cycle_ == 0 ? whole : full(open_))) {
    c.open = true;
    c.previous = prev_.active;  // epochs are handed on in time order
  }
  if (c.previous) {
    handed_on(prev_);
    prev_.active = false;
  }
  if (c.open) {
    handed_on(open_);
    open_.active = false;
  }
  return c;
}

}  // namespace navd::drv::gps
