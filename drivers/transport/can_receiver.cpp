#include "drivers/transport/can_receiver.h"

#include <linux/can/error.h>

namespace navd::drv {

CanFrameStatus classify_can_frame(std::uint32_t can_id) {
  if (!(can_id & CAN_ERR_FLAG)) return CanFrameStatus::Data;
  if (can_id & CAN_ERR_BUSOFF) return CanFrameStatus::BusOff;
  if (can_id & CAN_ERR_RESTARTED) return CanFrameStatus::Restarted;
  return CanFrameStatus::Error;
}

CanReceiver::CanReceiver(std::uint16_t stream, RecordSink& sink, StreamHealth& health)
    : stream_(stream), sink_(sink), health_(health) {
  buf_.reserve(6 + CAN_MAX_DLEN);
}

CanFrameStatus CanReceiver::receive(const can_frame& f, std::int64_t t_ns) {
  std::uint8_t len = f.len;
  if (len > CAN_MAX_DLEN) {
    ++bad_frames_;
    len = CAN_MAX_DLEN;
  }
  encode_can(f.can_id, f.data, len, 0, buf_);
  const CanFrameStatus s = classify_can_frame(f.can_id);
  switch (s) {
    case CanFrameStatus::Data: health_.data(t_ns, len); break;
    case CanFrameStatus::BusOff: ++bus_off_; break;
    case CanFrameStatus::Restarted: ++restarts_; break;
    case CanFrameStatus::Error: break;
  }
  if (s != CanFrameStatus::Data) ++error_frames_;
  if (s == CanFrameStatus::BusOff || s == CanFrameStatus::Restarted) health_.lost();
  sink_.record(RawRecord{stream_, RecordKind::CanFrame, t_ns, buf_.data(), buf_.size()});
  return s;
}

void CanReceiver::visit_counters(const CounterVisitor& v) const {
  v("error_frames", error_frames_);
  v("bus_off", bus_off_);
  v("restarts", restarts_);
  v("bad_frames", bad_frames_);
}

}  // namespace navd::drv
