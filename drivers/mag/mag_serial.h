// The serial digital fluxgate's decoder: a lexer in the gpsd manner over the
// bytes of the tty, handing on one MagReading per good $MAGXYZ frame
// (mag_ascii.h; docs/drivers_mag.md). Fixed buffer; leading garbage skipped;
// a bad byte, a checksum error, an overlong or a truncated frame is counted
// and the lexer resynchronises on the next '$', so at most the bad frame is lost.
//
// Time of validity: the arrival of the frame's '$' minus latency_ns. A read
// returns once its last byte has arrived, so the byte at offset i of an n-byte
// record arrived (n - 1 - i) character times before the record's t_ns.
#pragma once

#include <array>
#include <cstdint>

#include "drivers/decoder.h"
#include "drivers/mag/mag_ascii.h"
#include "drivers/mag/mag_config.h"
#include "drivers/mag/mag_output.h"

namespace navd::drv {

class SerialMagDecoder : public Decoder {
 public:
  /// Throws MagConfigError for an invalid config or one of another transport.
  explicit SerialMagDecoder(const MagDecoderConfig& c);

  /// Records of other streams or kinds are counted (ignored_records) and skipped.
  void feed(const RawRecord& r, SampleSink& out) override;
  /// Drops a partial frame (counted truncated): the bytes after a reconnect
  /// do not continue it.
  void mark_stale(std::int64_t t_ns) override;
  /// frames, garbage_bytes, checksum_errors, truncated, overlong, malformed,
  /// ignored_records, then MagOutput's (samples, saturated, stale, missed_seq,
  /// repeated_seq, seq_restarts). docs/drivers_mag.md defines each.
  void visit_counters(const CounterVisitor& v) const override;

 private:
  void start_frame(const RawRecord& r, std::size_t i);
  void finish_frame(std::int64_t t_arrival_ns, SampleSink& out);

  std::uint16_t stream_;
  double char_ns_;  // one character's transmission time
  MagOutput output_;
  bool in_frame_ = false;
  std::size_t len_ = 0;  // bytes after '$' in buf_
  std::array<std::uint8_t, mag_ascii::kMaxFrame> buf_{};
  std::int64_t t_first_ns_ = 0;
  std::uint64_t frames_ = 0, garbage_ = 0, checksum_errors_ = 0, truncated_ = 0, overlong_ = 0,
                malformed_ = 0, ignored_records_ = 0;
};

}  // namespace navd::drv
