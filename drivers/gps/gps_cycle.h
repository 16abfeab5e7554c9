// Which messages of a receiver's output cycle belong to one epoch, after
// gpsd's "cycle ender" but learning a set of message types, not the last
// one. Messages carrying the same time tag merge. The first epoch is closed
// by the first message with a new tag, and its set of types becomes the
// cycle; from then on an epoch is complete, and handed on at once, when every
// type of the cycle has arrived, in any order.
//
// An epoch still incomplete when a new tag comes waits as the previous epoch
// for its missing types (a receiver that prints the RMC of second t after the
// GGA of t + 1), until the tag after that closes it and teaches its set as
// the cycle (a type the receiver stopped sending). A message for an epoch
// already handed on is Late (the caller still takes its date) and joins the
// cycle (a ZDA every few seconds). Until a first cycle was learned, a message
// that is a whole epoch by itself (UBX NAV-PVT) is handed on at once.
// Untimed messages (NMEA VTG, GSA) merge into the open epoch; after it was
// handed on they open the next one. Limitation (as in gpsd): a cycle that
// begins with untimed messages gives them to the previous epoch.
#pragma once

#include <cstdint>

namespace navd::drv::gps {

class CycleTracker {
 public:
  static constexpr int kMaxTypes = 64;

  enum class Slot { Open, Previous, Late };
  struct Begin {
    bool close_previous = false;  // first hand on the previous epoch
    bool close_open = false;      // then hand on the open epoch
    bool shift = false;           // or make the open epoch the previous one
    bool open_new = false;        // then open a new epoch
    Slot slot = Slot::Open;       // where the message goes
  };
  struct Complete {
    bool previous = false, open = false;  // hand on in this order
  };

  /// Called for each message (type in [0, kMaxTypes)) before its fields are merged.
  Begin begin(bool timed, std::int64_t tag, int type);
  /// Called after the merge: the epochs now complete.
  Complete complete(bool whole = false);

 private:
  struct Epoch {
    bool active = false, has_tag = false;
    std::int64_t tag = 0;
    std::uint64_t seen = 0;  // types merged
  };
  void handed_on(const Epoch& e);
  bool was_handed_on(std::int64_t tag) const;

  Epoch open_, prev_;
  std::uint64_t cycle_ = 0;        // 0 until a first epoch was closed by a new tag
  std::uint64_t handed_seen_ = 0;  // the types of the last epoch handed on
  std::int64_t handed_tags_[2] = {0, 0};
  int handed_count_ = 0;
};

}  // namespace navd::drv::gps
