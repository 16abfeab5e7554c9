#include "drivers/gps/gps_lexer.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>

#include "drivers/byte_order.h"

namespace navd::drv::gps {
namespace {

constexpr std::uint8_t kUbxSync1 = 0xB5, kUbxSync2 = 0x62;
constexpr std::uint8_t kNovSync1 = 0xAA, kNovSync2 = 0x44, kNovSync3 = 0x12;
constexpr std::size_t kNovMinHeader = 28;  // the OEM4-family long header

// The reflected CRC-32 (0xEDB88320) byte table.
struct CrcTable {
  std::uint32_t t[256];
  CrcTable() {
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
  }
};

// zlib's operators that shift a CRC register over n zero bytes, for every
// length a packet can have.
struct CrcShifts {
  uLong op[PacketLexer::kMaxPacket + 1];
  CrcShifts() {
    for (std::size_t n = 0; n <= PacketLexer::kMaxPacket; ++n) {
      op[n] = crc32_combine_gen(static_cast<z_off_t>(n));
    }
  }
};

const CrcTable& crc_table() {
  static const CrcTable t;
  return t;
}
const CrcShifts& crc_shifts() {
  static const CrcShifts s;
  return s;
}

int hex_value(std::uint8_t c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

}  // namespace

LexerCounters operator-(const LexerCounters& a, const LexerCounters& b) {
  LexerCounters d;
  d.nmea = a.nmea - b.nmea;
  d.ubx = a.ubx - b.ubx;
  d.novatel = a.novatel - b.novatel;
  d.checksum_errors = a.checksum_errors - b.checksum_errors;
  d.length_errors = a.length_errors - b.length_errors;
  d.garbage_bytes = a.garbage_bytes - b.garbage_bytes;
  return d;
}

std::uint32_t novatel_crc32(const std::uint8_t* data, std::size_t n) {
  return ~static_cast<std::uint32_t>(crc32(0xFFFFFFFFul, data, static_cast<uInt>(n)));
}

std::uint16_t ubx_checksum(const std::uint8_t* data, std::size_t n) {
  std::uint8_t a = 0, b = 0;
  for (std::size_t i = 0; i < n; ++i) {
    a = static_cast<std::uint8_t>(a + data[i]);
    b = static_cast<std::uint8_t>(b + a);
  }
  return static_cast<std::uint16_t>(a | (b << 8));
}

PacketLexer::PacketLexer(LexerProtocols accept) : accept_(accept) {
  crc_table();  // built here, not on the first packet
  crc_shifts();
}

// The running sums and CRCs move with their bytes when the buffer is compacted.
void PacketLexer::move_running(std::size_t by) {
  rescan_end_ = rescan_end_ > by ? rescan_end_ - by : 0;
  if (sums_from_ >= by) {
    std::memmove(sum1_ + sums_from_ - by, sum1_ + sums_from_, sums_to_ - sums_from_ + 1);
    std::memmove(sum2_ + sums_from_ - by, sum2_ + sums_from_, sums_to_ - sums_from_ + 1);
    sums_from_ -= by;
    sums_to_ -= by;
  } else {
    sums_from_ = sums_to_ = 0;
  }
  if (crc_from_ >= by) {
    std::memmove(crc_ + crc_from_ - by, crc_ + crc_from_,
                 (crc_to_ - crc_from_ + 1) * sizeof crc_[0]);
    crc_from_ -= by;
    crc_to_ -= by;
  } else {
    crc_from_ = crc_to_ = 0;
  }
}

std::size_t PacketLexer::push(const std::uint8_t* data, std::size_t n) {
  eof_ = false;
  if (head_ > 0 && end_ + n > sizeof buf_) {
    std::memmove(buf_, buf_ + head_, end_ - head_);
    move_running(head_);
    cur_ -= head_;
    end_ -= head_;
    head_ = 0;
  }
  const std::size_t k = std::min(n, sizeof buf_ - end_);
  std::memcpy(buf_ + end_, data, k);
  end_ += k;
  return k;
}

void PacketLexer::fail() {
  ++counters_.garbage_bytes;
  cur_ = ++head_;
  state_ = State::Ground;
}

bool PacketLexer::next(Packet& out) {
  for (;;) {
    if (cur_ >= end_) {
      if (state_ == State::Ground) {
        head_ = cur_ = end_ = sums_from_ = sums_to_ = crc_from_ = crc_to_ = rescan_end_ = 0;
        return false;
      }
      if (!eof_) return false;
      fail();
      continue;
    }
    const State s = state_;
    switch (step()) {
      case Step::More: break;
      case Step::Fail: fail(); break;
      case Step::Accept:
        out.data = buf_ + head_;
        out.size = cur_ - head_;
        if (s == State::UbxBody) {
          out.type = PacketType::Ubx;
          ++counters_.ubx;
        } else if (s == State::NovBody) {
          out.type = PacketType::Novatel;
          ++counters_.novatel;
        } else {
          out.type = PacketType::Nmea;
          ++counters_.nmea;
        }
        head_ = cur_;
        state_ = State::Ground;
        return true;
    }
  }
}

PacketLexer::Step PacketLexer::step() {
  std::uint8_t c = buf_[cur_];
  switch (state_) {
    case State::Ground:
      if ((c == '$' || c == '!') && accept_.nmea) {
        state_ = State::NmeaBody;
        nmea_sum_ = 0;
      } else if (c == kUbxSync1 && accept_.ubx) {
        state_ = State::UbxSync2;
      } else if (c == kNovSync1 && accept_.novatel) {
        state_ = State::NovSync2;
      } else {
        ++counters_.garbage_bytes;
        head_ = cur_ + 1;
      }
      ++cur_;
      return Step::More;
    case State::NmeaBody:
      // The body in one run: the per-byte dispatch dominates otherwise.
      while (cur_ < end_) {
        c = buf_[cur_];
        if (c == '*') {
          ++cur_;
          state_ = State::NmeaCk1;
          return Step::More;
        }
        if (c < 0x20 || c > 0x7E || c == '$' || c == '!') return Step::Fail;
        if (cur_ - head_ >= kMaxNmea) {
          ++counters_.length_errors;
          return Step::Fail;
        }
        nmea_sum_ ^= c;
        ++cur_;
      }
      return Step::More;
    case State::NmeaCk1:
      if (hex_value(c) < 0) return Step::Fail;
      nmea_ck_ = static_cast<std::uint8_t>(hex_value(c) << 4);
      state_ = State::NmeaCk2;
      ++cur_;
      return Step::More;
    case State::NmeaCk2:
      if (hex_value(c) < 0) return Step::Fail;
      if ((nmea_ck_ | hex_value(c)) != nmea_sum_) {
        ++counters_.checksum_errors;
        return Step::Fail;
      }
      state_ = State::NmeaCr;
      ++cur_;
      return Step::More;
    case State::NmeaCr:
      if (c == '\n') {
        ++cur_;
        return Step::Accept;
      }
      if (c != '\r') return Step::Fail;
      state_ = State::NmeaLf;
      ++cur_;
      return Step::More;
    case State::NmeaLf:
      if (c == '\r' && buf_[cur_ - 2] != '\r') {  // CR CR LF
        ++cur_;
        return Step::More;
      }
      if (c != '\n') return Step::Fail;
      ++cur_;
      return Step::Accept;
    case State::UbxSync2:
      if (c != kUbxSync2) return Step::Fail;
      state_ = State::UbxBody;
      need_ = 6;
      ++cur_;
      return Step::More;
    case State::UbxBody: return ubx_body();
    case State::NovSync2:
      if (c != kNovSync2) return Step::Fail;
      state_ = State::NovSync3;
      ++cur_;
      return Step::More;
    case State::NovSync3:
      if (c != kNovSync3) return Step::Fail;
      state_ = State::NovBody;
      need_ = 10;
      ++cur_;
      return Step::More;
    case State::NovBody: return novatel_body();
  }
  return Step::Fail;
}

// Binary bodies are taken in whole runs up to the length they announce; the
// checksum then decides.
PacketLexer::Step PacketLexer::ubx_body() {
  const std::size_t have = end_ - head_;
  if (need_ == 6) {
    if (have < 6) {
      cur_ = end_;
      return Step::More;
    }
    need_ = 8 + get_le<std::uint16_t>(buf_ + head_ + 4);
    if (need_ > kMaxPacket) {
      ++counters_.length_errors;
      return Step::Fail;
    }
  }
  if (have < need_) {
    cur_ = end_;
    return Step::More;
  }
  cur_ = head_ + need_;
  const std::uint16_t ck = head_ < rescan_end_ ? ubx_checksum_of(head_ + 2, cur_ - 2)
                                               : ubx_checksum(buf_ + head_ + 2, need_ - 4);
  if (ck != get_le<std::uint16_t>(buf_ + cur_ - 2)) {
    ++counters_.checksum_errors;
    rescan_end_ = cur_;
    return Step::Fail;
  }
  return Step::Accept;
}

std::uint16_t PacketLexer::ubx_checksum_of(std::size_t begin, std::size_t end) {
  if (begin < sums_from_ || begin > sums_to_) sums_from_ = sums_to_ = begin;
  for (; sums_to_ < end; ++sums_to_) {
    sum1_[sums_to_ + 1] = static_cast<std::uint8_t>(sum1_[sums_to_] + buf_[sums_to_]);
    sum2_[sums_to_ + 1] = static_cast<std::uint8_t>(sum2_[sums_to_] + sum1_[sums_to_ + 1]);
  }
  const auto a = static_cast<std::uint8_t>(sum1_[end] - sum1_[begin]);
  const auto b =
      static_cast<std::uint8_t>(sum2_[end] - sum2_[begin] - (end - begin) * sum1_[begin]);
  return static_cast<std::uint16_t>(a | (b << 8));
}

std::uint32_t PacketLexer::novatel_crc_of(std::size_t begin, std::size_t end) {
  if (begin < crc_from_ || begin > crc_to_) {
    crc_from_ = crc_to_ = begin;
    crc_[begin] = 0;
  }
  const std::uint32_t* t = crc_table().t;
  for (; crc_to_ < end; ++crc_to_) {
    const std::uint32_t c = crc_[crc_to_];
    crc_[crc_to_ + 1] = t[(c ^ buf_[crc_to_]) & 0xFF] ^ (c >> 8);
  }
  return crc_[end] ^ static_cast<std::uint32_t>(
                         crc32_combine_op(crc_[begin], 0, crc_shifts().op[end - begin]));
}

PacketLexer::Step PacketLexer::novatel_body() {
  const std::size_t have = end_ - head_;
  if (need_ == 10) {
    if (have < 10) {
      cur_ = end_;
      return Step::More;
    }
    const std::size_t header = buf_[head_ + 3];
    need_ = header + get_le<std::uint16_t>(buf_ + head_ + 8) + 4;
    if (header < kNovMinHeader || need_ > kMaxPacket) {
      ++counters_.length_errors;
      return Step::Fail;
    }
  }
  if (have < need_) {
    cur_ = end_;
    return Step::More;
  }
  cur_ = head_ + need_;
  const std::uint32_t crc = head_ < rescan_end_ ? novatel_crc_of(head_, cur_ - 4)
                                                : novatel_crc32(buf_ + head_, need_ - 4);
  if (crc != get_le<std::uint32_t>(buf_ + cur_ - 4)) {
    ++counters_.checksum_errors;
    rescan_end_ = cur_;
    return Step::Fail;
  }
  return Step::Accept;
}

}  // namespace navd::drv::gps
