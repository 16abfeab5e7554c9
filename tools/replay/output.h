// Where one recorded stream is played: a serial line (pty or tty), a Modbus
// server, a CAN interface. Playing never blocks the pace: what the interface
// cannot take at that instant is counted, not waited for.
#pragma once

#include <cstddef>
#include <string>

#include "drivers/raw_record.h"
#include "drivers/sample.h"

namespace navd::replay {

class Output {
 public:
  virtual ~Output() = default;
  /// Plays one record of this output's stream; false when its kind is not
  /// one this interface carries (the caller counts it as not played).
  virtual bool play(const drv::RawRecord& r) = 0;
  /// What a navd config names to reach it, e.g. "pty /dev/pts/4 (link /tmp/gps)".
  virtual std::string endpoint() const = 0;
  virtual void visit_counters(const drv::CounterVisitor& v) const = 0;
  /// Bytes played but not yet taken by the reader (a pty's line): the end
  /// of a replay waits a little for them, since closing the line drops them.
  virtual std::size_t unread() const { return 0; }
};

}  // namespace navd::replay
