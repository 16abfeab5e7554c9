// Recorded CAN frames (the ADC card's or the fluxgate's) sent on a SocketCAN
// interface (a vcan for a bench, the real bus for hardware in the loop): a
// raw socket bound to it, one write(2) of struct can_frame per record, with
// the recorded id and its EFF/RTR/ERR bits. Error frames are the bus's own
// story and are not sent (a raw socket cannot put them on a bus).
#pragma once

#include <linux/can.h>

#include <cstdint>
#include <optional>
#include <string>

#include "tools/replay/output.h"

namespace navd::replay {

/// The frame to send for a CanFrame record; nullopt for an error frame or a
/// length beyond classic CAN's 8.
std::optional<can_frame> to_can_frame(const drv::CanFrame& f);

class CanOutput final : public Output {
 public:
  /// Opens and binds; throws std::runtime_error "CAN interface can0:
  /// socket(PF_CAN, SOCK_RAW, CAN_RAW): Address family not supported by
  /// protocol" (no CAN in the kernel), "... SIOCGIFINDEX: No such device".
  explicit CanOutput(const std::string& interface);
  ~CanOutput() override;
  CanOutput(const CanOutput&) = delete;
  CanOutput& operator=(const CanOutput&) = delete;

  bool play(const drv::RawRecord& r) override;
  std::string endpoint() const override { return "can " + interface_; }
  /// frames, not_sent (error frames, bad lengths), dropped (the queue was full).
  void visit_counters(const drv::CounterVisitor& v) const override;

 private:
  std::string interface_;
  int fd_ = -1;
  std::uint64_t frames_ = 0, not_sent_ = 0, dropped_ = 0;
};

}  // namespace navd::replay
