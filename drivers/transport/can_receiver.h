// The OS-free half of the SocketCAN transport: what one received struct
// can_frame (<linux/can.h>) becomes. Every frame is recorded exactly as read
// (error frames too, CAN_ERR_FLAG in the id: the navlog keeps the bus's
// story); data frames count as good reads; error frames are classified by
// their class bits (<linux/can/error.h>) and counted. CanSocket feeds it from
// recvmsg; tests feed it directly.
#pragma once

#include <linux/can.h>

#include <cstdint>
#include <vector>

#include "drivers/raw_record.h"
#include "drivers/sample.h"
#include "drivers/transport/stream_health.h"

namespace navd::drv {

enum class CanFrameStatus {
  Data,       // a data or remote frame
  BusOff,     // error frame with CAN_ERR_BUSOFF: the controller left the bus
  Restarted,  // error frame with CAN_ERR_RESTARTED (and not bus-off): back on the bus
  Error,      // any other error frame (controller, protocol, transceiver, ack, ...)
};

/// By can_id alone: bus-off wins over restarted over the other classes.
CanFrameStatus classify_can_frame(std::uint32_t can_id);

class CanReceiver {
 public:
  CanReceiver(std::uint16_t stream, RecordSink& sink, StreamHealth& health);

  /// Records the frame at t_ns (CLOCK_MONOTONIC), counts it, returns its
  /// class. Bus-off and restart mark the stream lost (stale until the next
  /// data frame). A length beyond 8 (not from a conforming kernel) is
  /// recorded as 8 and counted as a bad frame.
  CanFrameStatus receive(const can_frame& f, std::int64_t t_ns);

  /// error_frames, bus_off, restarts, bad_frames.
  void visit_counters(const CounterVisitor& v) const;

 private:
  std::uint16_t stream_;
  RecordSink& sink_;
  StreamHealth& health_;
  std::vector<std::uint8_t> buf_;
  std::uint64_t error_frames_ = 0, bus_off_ = 0, restarts_ = 0, bad_frames_ = 0;
};

}  // namespace navd::drv
