#include "drivers/mag/mag_serial.h"

#include <cmath>

namespace navd::drv {
namespace {

// Bytes after '$' and before '\n' that still fit in a frame of kMaxFrame.
constexpr std::size_t kMaxBody = mag_ascii::kMaxFrame - 2;
constexpr std::size_t kCrcDigits = 4;

const MagDecoderConfig& checked(const MagDecoderConfig& c) {
  validate(c);
  if (c.transport != MagTransport::Serial)
    throw MagConfigError("mag.device.transport", "the serial decoder needs transport \"serial\"");
  return c;
}

int hex_value(std::uint8_t c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// Printable ASCII and the '\r' of the terminator; anything else ends a frame.
bool frame_byte(std::uint8_t c) { return (c >= 0x20 && c <= 0x7E) || c == '\r'; }

}  // namespace

SerialMagDecoder::SerialMagDecoder(const MagDecoderConfig& c)
    : stream_(checked(c).stream),
      char_ns_(1e9 * c.serial.bits_per_char / c.serial.baud),
      output_(c) {}

void SerialMagDecoder::feed(const RawRecord& r, SampleSink& out) {
  if (r.stream != stream_ || r.kind != RecordKind::SerialBytes) {
    ++ignored_records_;
    return;
  }
  for (std::size_t i = 0; i < r.size; ++i) {
    const std::uint8_t c = r.data[i];
    if (in_frame_) {
      if (c == '\n') {
        in_frame_ = false;
        finish_frame(r.t_ns, out);
        continue;
      }
      if (c == '$') {
        ++truncated_;
        start_frame(r, i);
        continue;
      }
      if (frame_byte(c) && len_ < kMaxBody) {
        buf_[len_++] = c;
        continue;
      }
      // The byte ends the frame; it is looked at again as the hunt's.
      ++(frame_byte(c) ? overlong_ : truncated_);
      in_frame_ = false;
    }
    if (c == '$')
      start_frame(r, i);
    else
      ++garbage_;
  }
}

void SerialMagDecoder::start_frame(const RawRecord& r, std::size_t i) {
  in_frame_ = true;
  len_ = 0;
  t_first_ns_ = r.t_ns - std::llround(static_cast<double>(r.size - 1 - i) * char_ns_);
}

void SerialMagDecoder::finish_frame(std::int64_t t_arrival_ns, SampleSink& out) {
  std::size_t n = len_;
  if (n > 0 && buf_[n - 1] == '\r') --n;
  if (n < kCrcDigits + 1 || buf_[n - kCrcDigits - 1] != '*') {
    ++malformed_;
    return;
  }
  const std::size_t body = n - kCrcDigits - 1;
  unsigned crc = 0;
  for (std::size_t k = body + 1; k < n; ++k) {
    const int h = hex_value(buf_[k]);
    if (h < 0) {
      ++malformed_;
      return;
    }
    crc = crc << 4 | static_cast<unsigned>(h);
  }
  if (mag_ascii::crc16(buf_.data(), body) != crc) {
    ++checksum_errors_;
    return;
  }
  mag_ascii::Fields f;
  if (!mag_ascii::parse_body(buf_.data(), body, f)) {
    ++malformed_;
    return;
  }
  ++frames_;
  if (!output_.accept_counter(f.seq)) return;
  output_.emit(out, f.B_m_nT, f.has_temperature ? f.temp_C : std::nan(""), t_first_ns_, t_arrival_ns, output_.range_flags(f.B_m_nT));
}

void SerialMagDecoder::mark_stale(std::int64_t) {
  output_.mark_stale();
  if (in_frame_) ++truncated_;
  in_frame_ = false;
}

void SerialMagDecoder::visit_counters(const CounterVisitor& v) const {
  v("frames", frames_);
  v("garbage_bytes", garbage_);
  v("checksum_errors", checksum_errors_);
  v("truncated", truncated_);
  v("overlong", overlong_);
  v("malformed", malformed_);
  v("ignored_records", ignored_records_);
  output_.visit_counters(v);
}

}  // namespace navd::drv
