// The GPS receiver's Decoder (drivers/decoder.h): SerialBytes records of the
// GPS stream and GpioEdge records of the PPS stream in, GpsReadings out.
// Each reading is an epoch (gps_assembler.h) at its time of validity on the
// monotonic clock (gps_clock.h); accuracies the protocol does not give come
// from the config's defaults.
//
// When the protocol gives no vertical velocity (NMEA: speed and course),
// the sample has the horizontal velocity only (has_vertical_velocity false,
// down component 0), which the filter fuses as such.
#pragma once

#include <cstdint>

#include "drivers/decoder.h"
#include "drivers/gps/gps_clock.h"
#include "drivers/gps/gps_config.h"
#include "drivers/gps/gps_epoch_decoder.h"

namespace navd::drv::gps {

/// The reading of an epoch whose time of validity on the monotonic clock is
/// t_valid_ns (sigma defaults from c where the epoch has none).
GpsSample to_gps_sample(const GpsEpoch& e, std::int64_t t_valid_ns, const GpsDecoderConfig& c);

class GpsDecoder : public Decoder, private EpochSink {
 public:
  /// Validates the config (throws std::invalid_argument naming the key).
  explicit GpsDecoder(const GpsDecoderConfig& config);

  void feed(const RawRecord& r, SampleSink& out) override;
  void mark_stale(std::int64_t t_ns) override;
  void visit_counters(const CounterVisitor& v) const override;

  const GpsEpochDecoder& epochs() const { return decoder_; }
  const GpsClock& clock() const { return clock_; }

 private:
  void epoch(const GpsEpoch& e) override;

  GpsDecoderConfig config_;
  GpsEpochDecoder decoder_;
  GpsClock clock_;
  SampleSink* sink_ = nullptr;
  std::uint64_t seq_ = 0, below_min_fix_ = 0, no_height_ = 0, other_records_ = 0;
  bool stale_ = false;
};

}  // namespace navd::drv::gps
