// A SocketCAN raw socket (PF_CAN, SOCK_RAW, CAN_RAW) bound to one interface:
// the ADC card's and the fluxgate's CAN transport. Frames go through a
// CanReceiver (can_receiver.h) to the RecordSink. Times are the kernel's
// receive timestamps (SO_TIMESTAMPNS, on CLOCK_REALTIME) moved to
// CLOCK_MONOTONIC by the clocks' offset at the read; without them, the read
// time. Bus-off closes the socket: counted, stale, reopened (the interface
// looked up and bound again) on the reconnect backoff, as are read errors
// (ENETDOWN, ENODEV: the interface went away).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "drivers/raw_record.h"
#include "drivers/transport/backoff.h"
#include "drivers/transport/can_receiver.h"
#include "drivers/transport/io_status.h"
#include "drivers/transport/reconnector.h"
#include "drivers/transport/stream_health.h"

namespace navd::drv {

/// A receive filter as struct can_filter: a frame passes when
/// (frame.can_id & mask) == (id & mask).
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
};

struct CanConfig {
  std::string interface = "can0";
  std::vector<CanFilter> filters;  // empty: every frame
  /// Subscribe to error frames (CAN_RAW_ERR_FILTER: bus-off, restarted,
  /// controller and protocol problems); bus-off is only seen with it.
  bool error_frames = true;
  std::uint16_t stream = 0;
  BackoffConfig reconnect;
  std::int64_t stale_after_ns = 1'000'000'000;
};

class CanSocket {
 public:
  /// Validates the config (std::invalid_argument: empty or over-long name).
  CanSocket(const CanConfig& cfg, RecordSink& sink);
  ~CanSocket();
  CanSocket(const CanSocket&) = delete;
  CanSocket& operator=(const CanSocket&) = delete;

  /// Throws std::runtime_error "CAN interface can0: socket(PF_CAN, SOCK_RAW,
  /// CAN_RAW): Address family not supported by protocol" (no CAN in the
  /// kernel), "CAN interface can0: SIOCGIFINDEX: No such device", ...
  void open();
  void close();
  bool is_open() const { return fd_ >= 0; }
  /// Whether the kernel accepted SO_TIMESTAMPNS (else records carry the read time).
  bool kernel_timestamps() const { return kernel_timestamps_; }

  /// Waits up to timeout_ns for one frame and hands it on (Ok, also for error
  /// frames, which are recorded too); Disconnected on bus-off or a read error.
  IoStatus poll(std::int64_t timeout_ns);

  const std::string& last_error() const { return last_error_; }
  const StreamHealth& health() const { return health_; }
  const Reconnector& reconnector() const { return reconnector_; }
  /// The stream's counters, then error_frames, bus_off, restarts, bad_frames.
  void visit_counters(const CounterVisitor& v) const;

 private:
  bool try_open();
  bool setup();
  IoStatus lose(const std::string& why);

  CanConfig cfg_;
  StreamHealth health_;
  Reconnector reconnector_;
  CanReceiver receiver_;
  std::string last_error_;
  int fd_ = -1;
  bool kernel_timestamps_ = false;
  bool wanted_open_ = false;
};

}  // namespace navd::drv
