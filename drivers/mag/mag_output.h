// What the three fluxgate decoders share on the way out: the sample's meta
// (source, stream, per-stream sequence number, times, flags), the stale flag
// carried from a loss of contact or a sequence gap to the next sample, and
// the saturation test of the digital sensors.
#pragma once

#include <cstdint>

#include "drivers/mag/mag_config.h"
#include "drivers/mag/mag_sequence.h"
#include "drivers/sample.h"

namespace navd::drv {

class MagOutput {
 public:
  explicit MagOutput(const MagDecoderConfig& c);

  /// The next sample carries kStale.
  void mark_stale() { stale_ = true; }
  /// Classifies the sensor's counter (MagSequence::step); false for a repeat,
  /// which is dropped. A gap or a restart marks the stream stale.
  bool accept_counter(std::uint16_t sensor_seq);
  /// kSaturated when a component is at or beyond the configured range.
  std::uint32_t range_flags(const Eigen::Vector3d& B_m_nT) const;

  /// Hands on B_m_nT, valid at t_ref_ns minus the configured latency, with
  /// the sensor's temperature temp_C (NaN: the frame had none). Never valid
  /// after t_arrival_ns: record times that step back (a damaged navlog) would
  /// otherwise date a sample after its own arrival.
  void emit(SampleSink& out, const Eigen::Vector3d& B_m_nT, double temp_C, std::int64_t t_ref_ns,
            std::int64_t t_arrival_ns, std::uint32_t flags);

  /// "samples", "saturated", "stale", then the sequence's counters where the
  /// transport carries the sensor's counter (serial, CAN).
  void visit_counters(const CounterVisitor& v) const;

 private:
  std::uint16_t stream_;
  std::int64_t latency_ns_;
  double range_nT_;
  bool has_counter_;
  bool stale_ = false;
  MagSequence seq_;
  std::uint64_t samples_ = 0, saturated_ = 0, stale_samples_ = 0;
};

}  // namespace navd::drv
