// The fluxgate on SocketCAN: one sample in two classic 8-byte frames
// (docs/drivers_mag.md, "CAN frames"), all integers little-endian:
//   base_id + 0: u16 counter, i24 X, i24 Y
//   base_id + 1: u16 counter, i24 Z, i16 temperature (0.01 degC; -32768: none),
//                u8 status (bit 0: over range; other bits 0)
// X, Y, Z in units of kLsb_nT: +-167772 nT at 0.02 nT. The decoder pairs the
// two frames by their counter, in either order; the time of validity is the
// arrival of the first of the pair minus latency_ns.
#pragma once

#include <cstdint>

#include "drivers/decoder.h"
#include "drivers/mag/mag_config.h"
#include "drivers/mag/mag_output.h"

namespace navd::drv {

namespace mag_can {
constexpr double kLsb_nT = 0.02;
constexpr double kTempLsb_C = 0.01;
constexpr std::int16_t kNoTemperature = -32768;
constexpr std::uint8_t kStatusOverRange = 0x01;
constexpr std::int32_t kMaxRaw = 0x7FFFFF, kMinRaw = -0x800000;  // i24; both flag saturation
constexpr std::uint8_t kFrameLength = 8;
/// The can_id (as in <linux/can.h>, CAN_EFF_FLAG included) of frame `part` (0, 1).
std::uint32_t can_id(const MagCanLayout& l, int part);
}  // namespace mag_can

class CanMagDecoder : public Decoder {
 public:
  /// Throws MagConfigError for an invalid config or one of another transport.
  explicit CanMagDecoder(const MagDecoderConfig& c);

  /// Frames of other ids are counted (other_ids) and skipped; error frames
  /// counted (error_frames); remote frames and frames of our ids that are not
  /// 8 bytes counted (bad_frames).
  void feed(const RawRecord& r, SampleSink& out) override;
  /// Drops a half-assembled sample (counted incomplete).
  void mark_stale(std::int64_t t_ns) override;
  /// frames, incomplete, out_of_order, repeated_frames, bad_frames, other_ids,
  /// error_frames, ignored_records, then MagOutput's.
  void visit_counters(const CounterVisitor& v) const override;

 private:
  void drop_pending();

  std::uint16_t stream_;
  MagCanLayout layout_;
  MagOutput output_;
  // The sample being assembled.
  bool have_[2] = {false, false};
  std::uint16_t pending_seq_ = 0;
  std::int64_t t_first_ns_ = 0;
  Eigen::Vector3d B_nT_ = Eigen::Vector3d::Zero();
  double temp_C_ = 0.0;  // of the pending pair's second frame; NaN: none
  bool over_range_ = false;
  std::uint64_t frames_ = 0, incomplete_ = 0, out_of_order_ = 0, repeated_frames_ = 0,
                bad_frames_ = 0, other_ids_ = 0, error_frames_ = 0, ignored_records_ = 0;
};

}  // namespace navd::drv
