// The GPS packet lexer (drivers/gps/gps_lexer.h) on any bytes. Invariants:
// - the packets do not depend on how the bytes were split into reads: the
//   input pushed whole and pushed in chunks of 1..16 bytes give the same
//   packets and counters;
// - every byte is either in a packet or counted as garbage;
// - every packet is of an accepted protocol, within its length limit, and
//   verifies: the NMEA XOR, the UBX Fletcher sum (and append_ubx re-encodes
//   it to the same bytes), the NovAtel CRC-32.
// Input: u8 protocol mask (bit 0 NMEA, 1 UBX, 2 NovAtel; 0 means all),
// u8 chunking seed, then the bytes of the line.
#include <cstring>
#include <vector>

#include "drivers/gps/gps_encode.h"
#include "drivers/gps/gps_lexer.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using navd::drv::gps::LexerCounters;
using navd::drv::gps::Packet;
using navd::drv::gps::PacketLexer;
using navd::drv::gps::PacketType;

struct Found {
  PacketType type;
  std::vector<std::uint8_t> bytes;
  bool operator==(const Found& o) const { return type == o.type && bytes == o.bytes; }
};

int hex(std::uint8_t c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

void check_nmea(const std::uint8_t* p, std::size_t n) {
  FUZZ_CHECK(n >= 6 && (p[0] == '$' || p[0] == '!') && p[n - 1] == '\n');
  const auto* star = static_cast<const std::uint8_t*>(std::memchr(p, '*', n));
  FUZZ_CHECK(star != nullptr && star + 3 < p + n);
  FUZZ_CHECK(static_cast<std::size_t>(star - p) <= PacketLexer::kMaxNmea);
  std::uint8_t sum = 0;
  for (const std::uint8_t* q = p + 1; q < star; ++q) {
    FUZZ_CHECK(*q >= 0x20 && *q <= 0x7E && *q != '$' && *q != '!');
    sum ^= *q;
  }
  FUZZ_CHECK(hex(star[1]) >= 0 && hex(star[2]) >= 0 && (hex(star[1]) << 4 | hex(star[2])) == sum);
}

void check_ubx(const std::uint8_t* p, std::size_t n) {
  FUZZ_CHECK(n >= 8 && n <= PacketLexer::kMaxPacket && p[0] == 0xB5 && p[1] == 0x62);
  const std::size_t len = p[4] | (p[5] << 8);
  FUZZ_CHECK(n == len + 8);
  FUZZ_CHECK(navd::drv::gps::ubx_checksum(p + 2, n - 4) == (p[n - 2] | (p[n - 1] << 8)));
  std::vector<std::uint8_t> again;
  navd::drv::gps::append_ubx(p[2], p[3], p + 6, len, again);
  FUZZ_CHECK(again.size() == n && std::memcmp(again.data(), p, n) == 0);
}

void check_novatel(const std::uint8_t* p, std::size_t n) {
  FUZZ_CHECK(n >= 16 && n <= PacketLexer::kMaxPacket && p[0] == 0xAA && p[1] == 0x44 && p[2] == 0x12);
  const std::size_t len = p[8] | (p[9] << 8);
  FUZZ_CHECK(n == p[3] + len + 4);
  const std::uint32_t crc = p[n - 4] | (p[n - 3] << 8) | (p[n - 2] << 16) |
                            (static_cast<std::uint32_t>(p[n - 1]) << 24);
  FUZZ_CHECK(navd::drv::gps::novatel_crc32(p, n - 4) == crc);
}

void drain(PacketLexer& lx, std::vector<Found>& out) {
  Packet p;
  while (lx.next(p)) out.push_back({p.type, {p.data, p.data + p.size}});
}

// Pushes data in chunks of the given sizes (cycled), draining as it goes.
std::vector<Found> lex(PacketLexer& lx, const std::uint8_t* data, std::size_t n,
                       const std::vector<std::size_t>& chunks) {
  std::vector<Found> out;
  std::size_t at = 0, c = 0;
  while (at < n) {
    std::size_t want = std::min(chunks[c++ % chunks.size()], n - at);
    while (want > 0) {
      const std::size_t took = lx.push(data + at, want);
      at += took;
      want -= took;
      drain(lx, out);
    }
  }
  lx.end_of_input();
  drain(lx, out);
  return out;
}

bool same(const LexerCounters& a, const LexerCounters& b) {
  return a.nmea == b.nmea && a.ubx == b.ubx && a.novatel == b.novatel &&
         a.checksum_errors == b.checksum_errors && a.length_errors == b.length_errors &&
         a.garbage_bytes == b.garbage_bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  navd::fuzz::Input in(data, size);
  const std::uint8_t mask = in.u8() & 7;
  std::uint8_t seed = in.u8();
  navd::drv::gps::LexerProtocols accept;
  if (mask != 0) accept = {(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
  const std::uint8_t* bytes = in.rest();
  const std::size_t n = in.left();

  PacketLexer whole(accept), split(accept);
  const std::vector<Found> a = lex(whole, bytes, n, {n ? n : 1});
  std::vector<std::size_t> chunks;
  for (int i = 0; i < 8; ++i, seed = static_cast<std::uint8_t>(seed * 37 + 11)) chunks.push_back(1 + seed % 16);
  const std::vector<Found> b = lex(split, bytes, n, chunks);

  FUZZ_CHECK(a == b);
  FUZZ_CHECK(same(whole.counters(), split.counters()));
  std::size_t in_packets = 0;
  for (const Found& f : a) {
    in_packets += f.bytes.size();
    switch (f.type) {
      case PacketType::Nmea: FUZZ_CHECK(accept.nmea); check_nmea(f.bytes.data(), f.bytes.size()); break;
      case PacketType::Ubx: FUZZ_CHECK(accept.ubx); check_ubx(f.bytes.data(), f.bytes.size()); break;
      case PacketType::Novatel:
        FUZZ_CHECK(accept.novatel);
        check_novatel(f.bytes.data(), f.bytes.size());
        break;
    }
  }
  FUZZ_CHECK(whole.counters().packets() == a.size());
  FUZZ_CHECK(in_packets + whole.counters().garbage_bytes == n);
  return 0;
}
