// The sample a driver hands on: the payload in physical units (core/samples.h)
// with where it came from and when. Both times are on CLOCK_MONOTONIC; the
// filter fuses at the time of validity, the arrival time tells the latency.
// The payload's own t_ns equals meta.t_valid_ns.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/samples.h"

namespace navd::drv {

enum class Source : std::uint8_t { Imu = 0, Gps = 1, Mag = 2 };

/// Bits of SampleMeta::flags.
enum SampleFlag : std::uint32_t {
  kSaturated = 1u << 0,     // a channel read at its converter's rail
  kStale = 1u << 1,         // the stream had lost data just before this sample
  kInterpolated = 1u << 2,  // channels were interpolated to one instant
};

struct SampleMeta {
  Source source = Source::Imu;
  std::uint16_t stream = 0;  // the stream id of the records it was decoded from
  std::uint64_t seq = 0;     // per stream, from 0, +1 per sample handed on
  std::int64_t t_valid_ns = 0;
  std::int64_t t_arrival_ns = 0;
  std::uint32_t flags = 0;
};

template <class Payload>
struct Stamped {
  SampleMeta meta;
  Payload payload;
};

using ImuReading = Stamped<ImuSample>;
using GpsReading = Stamped<GpsSample>;
using MagReading = Stamped<MagSample>;

/// Receives decoded samples; a decoder calls it from within feed().
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void imu(const ImuReading&) {}
  virtual void gps(const GpsReading&) {}
  virtual void mag(const MagReading&) {}
};

/// "saturated|interpolated", "" for none.
std::string flag_names(std::uint32_t flags);

/// Visits a decoder's counters by name (for summaries and the status report).
using CounterVisitor = std::function<void(const char* name, std::uint64_t value)>;

}  // namespace navd::drv
