// Which messages of a receiver's output cycle belong to one epoch, in the
// manner of gpsd's "cycle ender": messages carrying the same time tag merge;
// a message with a new tag closes the previous epoch, and the message type
// seen last before that (learned each time the tag changes) closes later
// epochs as soon as it arrives, so an epoch is not held back a whole cycle.
// Untimed messages (NMEA VTG, GSA) merge into the open epoch; after the epoch
// was closed they open the next one. Limitation (as in gpsd): a cycle that
// begins with untimed messages gives them to the previous epoch.
#pragma once

#include <cstdint>

namespace navd::drv::gps {

class CycleTracker {
 public:
  enum class Begin {
    Merge,        // add the message to the open epoch
    CloseAndNew,  // close (hand on) the open epoch, then open a new one with it
    New,          // the open epoch was already handed on: open a new one with it
    Ignore,       // same tag as an epoch already handed on (the learned ender was wrong)
  };

  /// Called for each message before its fields are merged.
  Begin begin(bool timed, std::int64_t tag, int type);
  /// Called after the merge; true when the message completes the open epoch
  /// (it is the learned ender): hand it on now.
  bool complete(int type);

 private:
  bool has_tag_ = false, closed_ = false;
  std::int64_t tag_ = 0;
  int last_type_ = -1, ender_ = -1;
};

}  // namespace navd::drv::gps
