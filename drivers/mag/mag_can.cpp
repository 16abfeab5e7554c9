#include "drivers/mag/mag_can.h"

#include <linux/can.h>

#include <cmath>

#include "drivers/byte_order.h"

namespace navd::drv {
namespace {

const MagDecoderConfig& checked(const MagDecoderConfig& c) {
  validate(c);
  if (c.transport != MagTransport::Can)
    throw MagConfigError("mag.device.transport", "the CAN decoder needs transport \"can\"");
  return c;
}

std::int32_t get_i24(const std::uint8_t* p) {
  const std::uint32_t u = p[0] | p[1] << 8 | static_cast<std::uint32_t>(p[2]) << 16;
  return static_cast<std::int32_t>(u ^ 0x800000u) - 0x800000;  // sign-extend bit 23
}
bool at_limit(std::int32_t raw) { return raw == mag_can::kMaxRaw || raw == mag_can::kMinRaw; }

}  // namespace

std::uint32_t mag_can::can_id(const MagCanLayout& l, int part) {
  const std::uint32_t id = l.base_id + static_cast<std::uint32_t>(part);
  return l.extended ? (id | CAN_EFF_FLAG) : id;
}

CanMagDecoder::CanMagDecoder(const MagDecoderConfig& c)
    : stream_(checked(c).stream), layout_(c.can), output_(c) {}

void CanMagDecoder::feed(const RawRecord& r, SampleSink& out) {
  const auto f = r.stream == stream_ ? as_can(r) : std::nullopt;
  if (!f) {
    ++ignored_records_;
    return;
  }
  if (f->can_id & CAN_ERR_FLAG) {
    ++error_frames_;
    return;
  }
  const std::uint32_t id = f->can_id & ~CAN_RTR_FLAG;
  int part = -1;
  for (int k = 0; k < 2; ++k)
    if (id == mag_can::can_id(layout_, k)) part = k;
  if (part < 0) {
    ++other_ids_;
    return;
  }
  if ((f->can_id & CAN_RTR_FLAG) || f->length != mag_can::kFrameLength) {
    ++bad_frames_;
    return;
  }
  ++frames_;
  const std::uint16_t seq = get_le<std::uint16_t>(f->data);
  if ((have_[0] || have_[1]) && seq != pending_seq_) drop_pending();
  if (have_[part]) {
    ++repeated_frames_;
    return;
  }
  if (!have_[0] && !have_[1]) {
    pending_seq_ = seq;
    t_first_ns_ = r.t_ns;
    over_range_ = false;
  } else if (part == 0) {
    ++out_of_order_;
  }
  have_[part] = true;
  const std::int32_t a = get_i24(f->data + 2);
  if (part == 0) {
    const std::int32_t b = get_i24(f->data + 5);
    B_nT_.x() = a * mag_can::kLsb_nT;
    B_nT_.y() = b * mag_can::kLsb_nT;
    over_range_ = over_range_ || at_limit(a) || at_limit(b);
  } else {
    B_nT_.z() = a * mag_can::kLsb_nT;
    const auto t = static_cast<std::int16_t>(get_le<std::uint16_t>(f->data + 5));
    temp_C_ = t == mag_can::kNoTemperature ? std::nan("") : t * mag_can::kTempLsb_C;
    over_range_ = over_range_ || at_limit(a) || (f->data[7] & mag_can::kStatusOverRange);
  }
  if (!have_[0] || !have_[1]) return;
  have_[0] = have_[1] = false;
  if (!output_.accept_counter(seq)) return;
  const std::uint32_t flags = (over_range_ ? kSaturated : 0u) | output_.range_flags(B_nT_);
  output_.emit(out, B_nT_, temp_C_, t_first_ns_, r.t_ns, flags);
}

void CanMagDecoder::drop_pending() {
  if (have_[0] || have_[1]) ++incomplete_;
  have_[0] = have_[1] = false;
}

void CanMagDecoder::mark_stale(std::int64_t) {
  drop_pending();
  output_.mark_stale();
}

void CanMagDecoder::visit_counters(const CounterVisitor& v) const {
  v("frames", frames_);
  v("incomplete", incomplete_);
  v("out_of_order", out_of_order_);
  v("repeated_frames", repeated_frames_);
  v("bad_frames", bad_frames_);
  v("other_ids", other_ids_);
  v("error_frames", error_frames_);
  v("ignored_records", ignored_records_);
  output_.visit_counters(v);
}

}  // namespace navd::drv
