// A sensor decoder in the gpsd manner: records in, samples out, counters kept,
// never throws on bad input. The same object decodes a live transport and a
// navlog file; only the record source differs.
#pragma once

#include "drivers/raw_record.h"
#include "drivers/sample.h"

namespace navd::drv {

class Decoder {
 public:
  virtual ~Decoder() = default;
  /// Decodes one record of this decoder's streams and hands any completed
  /// samples to `out`. Bad bytes are counted and skipped.
  virtual void feed(const RawRecord& r, SampleSink& out) = 0;
  /// Tells the decoder its stream lost contact at t_ns (timeout, EOF, bus-off):
  /// the next sample handed on carries kStale; nothing is invented.
  virtual void mark_stale(std::int64_t t_ns) = 0;
  virtual void visit_counters(const CounterVisitor& v) const = 0;
};

}  // namespace navd::drv
