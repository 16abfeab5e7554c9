// The packet lexer, in the manner of gpsd's packet.c: a byte-driven state
// machine over a fixed buffer that finds NMEA 0183 sentences, u-blox UBX
// packets and NovAtel OEM binary logs interleaved on one serial line.
//
// - NMEA: '$' or '!', printable characters, '*', two hex digits of the XOR of
//   the characters between '$' and '*', CR LF (a lone LF and CR CR LF, which
//   one receiver family sends for every line, are accepted).
// - UBX: B5 62, class, id, u16 length, payload, ck_a ck_b: the 8-bit Fletcher
//   sum over class..payload (u-blox 8 / M8 Receiver Description, 32.4).
// - NovAtel: AA 44 12, header length, message id, ..., u16 message length at
//   offset 8, then the message and a CRC-32 over header and message
//   (OEM7 Commands and Logs Reference, "32-Bit CRC").
//
// Any byte that cannot continue the packet, a wrong checksum or an impossible
// length sends the machine back to the ground state and rescans from the byte
// after the failed packet's first sync byte, so a real packet hidden inside a
// false start is found. Bytes outside packets are counted as garbage.
// Rescanning costs O(1) per false start: inside the bytes of a binary
// packet whose checksum failed, UBX checksums come from running (prefix)
// Fletcher sums over the buffer and NovAtel CRCs from running CRCs (a range's
// CRC is the end's running CRC xor the start's shifted over the range), so a
// stream of false maximum-length headers is lexed in linear time. No
// allocation after construction.
#pragma once

#include <cstddef>
#include <cstdint>

namespace navd::drv::gps {

enum class PacketType : std::uint8_t { Nmea, Ubx, Novatel };

/// A whole packet, sync bytes to checksum included; the bytes belong to the
/// lexer and stay valid until its next push().
struct Packet {
  PacketType type = PacketType::Nmea;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

struct LexerCounters {
  std::uint64_t nmea = 0, ubx = 0, novatel = 0;  // packets found
  std::uint64_t checksum_errors = 0;
  std::uint64_t length_errors = 0;  // over-long NMEA, impossible UBX/NovAtel lengths
  std::uint64_t garbage_bytes = 0;  // bytes not part of any packet found
  std::uint64_t packets() const { return nmea + ubx + novatel; }
};

/// Counters accumulated between two snapshots.
LexerCounters operator-(const LexerCounters& after, const LexerCounters& before);

/// NovAtel's CRC-32 (reflected polynomial 0xEDB88320, register starting at 0,
/// no final inversion), computed with zlib as ~crc32(0xFFFFFFFF, ...).
std::uint32_t novatel_crc32(const std::uint8_t* data, std::size_t n);

/// UBX's 8-bit Fletcher checksum over data (class .. payload): ck_a | ck_b << 8.
std::uint16_t ubx_checksum(const std::uint8_t* data, std::size_t n);

/// Which packets the lexer looks for; the sync bytes of the others are garbage.
struct LexerProtocols {
  bool nmea = true, ubx = true, novatel = true;
};

class PacketLexer {
 public:
  static constexpr std::size_t kMaxNmea = 200;     // NMEA says 82; survey receivers print more
  static constexpr std::size_t kMaxPacket = 4096;  // UBX/NovAtel: longer lengths are impossible

  explicit PacketLexer(LexerProtocols accept = {});

  /// Takes bytes into the buffer; returns how many it took (fewer than n only
  /// when the buffer is full: call next() until false, then push the rest).
  std::size_t push(const std::uint8_t* data, std::size_t n);
  /// Says no more bytes follow (end of file, lost line): a packet still
  /// incomplete is abandoned and its bytes rescanned. The next push() clears it.
  void end_of_input() { eof_ = true; }
  /// Gives up the packet in progress now (the line lost contact): its bytes
  /// after the first sync byte are rescanned by the next next().
  void abandon() {
    if (state_ != State::Ground) fail();
  }
  /// The next packet of the bytes pushed so far; false when more are needed.
  bool next(Packet& out);

  const LexerCounters& counters() const { return counters_; }

 private:
  enum class State : std::uint8_t {
    Ground, NmeaBody, NmeaCk1, NmeaCk2, NmeaCr, NmeaLf,
    UbxSync2, UbxBody, NovSync2, NovSync3, NovBody
  };
  enum class Step : std::uint8_t { More, Fail, Accept };

  Step step();  // advances cur_ over one byte or a run of body bytes
  Step ubx_body();
  Step novatel_body();
  void fail();
  std::uint16_t ubx_checksum_of(std::size_t begin, std::size_t end);
  std::uint32_t novatel_crc_of(std::size_t begin, std::size_t end);
  void move_running(std::size_t by);

  LexerProtocols accept_;
  State state_ = State::Ground;
  bool eof_ = false;
  std::uint8_t nmea_sum_ = 0, nmea_ck_ = 0;
  std::size_t need_ = 0;  // binary packets: total length once known, else header bytes
  std::size_t head_ = 0, cur_ = 0, end_ = 0;  // candidate start, scan position, data end
  LexerCounters counters_;
  std::uint8_t buf_[2 * kMaxPacket];
  // Running Fletcher sums: sum1_[k] = sum1_[k-1] + buf_[k-1] and sum2_[k] =
  // sum2_[k-1] + sum1_[k] (mod 256), valid from sums_from_ to sums_to_; any
  // base value works, only differences are used.
  std::size_t sums_from_ = 0, sums_to_ = 0;
  std::uint8_t sum1_[2 * kMaxPacket + 1]{}, sum2_[2 * kMaxPacket + 1]{};
  std::size_t rescan_end_ = 0;  // end of the last binary packet whose checksum failed
  // Running CRC-32 register (no conditioning), valid from crc_from_ to crc_to_.
  std::size_t crc_from_ = 0, crc_to_ = 0;
  std::uint32_t crc_[2 * kMaxPacket + 1]{};
};

}  // namespace navd::drv::gps
