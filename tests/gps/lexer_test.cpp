// The packet lexer, table-driven: streams with garbage at known offsets and
// exactly the packets and counters each must give, whether the stream
// arrives in one read or byte by byte.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "drivers/gps/gps_encode.h"
#include "tests/gps/documented.h"

namespace navd::test {
namespace {

using drv::gps::LexerCounters;
using drv::gps::LexerProtocols;
using drv::gps::Packet;
using drv::gps::PacketLexer;

struct Lexed {
  std::vector<Bytes> packets;
  LexerCounters counters;
};

Lexed lex(const Bytes& stream, std::size_t chunk, LexerProtocols accept = {}) {
  PacketLexer lexer(accept);
  Lexed r;
  Packet p;
  for (std::size_t i = 0; i < stream.size(); i += chunk) {
    const std::size_t n = std::min(chunk, stream.size() - i);
    for (std::size_t taken = 0; taken < n;) {
      taken += lexer.push(stream.data() + i + taken, n - taken);
      while (lexer.next(p)) r.packets.emplace_back(p.data, p.data + p.size);
    }
  }
  lexer.end_of_input();
  while (lexer.next(p)) r.packets.emplace_back(p.data, p.data + p.size);
  r.counters = lexer.counters();
  return r;
}

const Bytes N = nmea_line(doc::kGga);
const Bytes U = doc::ubx_mon_ver_poll();
const Bytes V = doc::novatel_bestposb();

Bytes pvt() {
  Bytes b;
  drv::gps::encode_ubx_nav_pvt(reference_epoch(), b);
  return b;
}
Bytes first(const Bytes& b, std::size_t n) { return Bytes(b.begin(), b.begin() + n); }
Bytes insert_at(Bytes b, std::size_t at, const Bytes& what) {
  b.insert(b.begin() + at, what.begin(), what.end());
  return b;
}
Bytes flip(Bytes b, std::size_t at) {
  b[at] ^= 0x01;
  return b;
}
Bytes random_bytes(std::size_t n) {
  std::mt19937 rng(20261213);
  Bytes b(n);
  for (auto& x : b) x = static_cast<std::uint8_t>(rng());
  return b;
}

struct Case {
  const char* name;
  Bytes stream;
  std::vector<Bytes> packets;
  std::uint64_t nmea, ubx, novatel, checksum, length, garbage;
  LexerProtocols accept = {};
};

std::vector<Case> cases() {
  const Bytes P = pvt();
  const Bytes bad_nmea =
      nmea_line("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*48");
  const Bytes too_long = cat({bytes("$GP"), Bytes(250, 'A'), bytes("*00\r\n")});
  const Bytes cr_cr_lf = bytes(std::string(doc::kGga) + "\r\r\n");
  // UBX headers announcing the longest possible payload, one after the other:
  // each false start's checksum fails and the next is found 6 bytes on.
  Bytes false_headers;
  // Those whose 4096 bytes all arrive fail on the checksum, the last ones at
  // the end of input; the packets inside are found.
  for (int i = 0; i < 1500; ++i) {
    false_headers.insert(false_headers.end(), {0xB5, 0x62, 0x01, 0x07, 0xF8, 0x0F});
  }
  const Bytes hidden = cat({false_headers, P, N, P});
  Bytes false_novatel;
  for (int i = 0; i < 900; ++i) {
    false_novatel.insert(false_novatel.end(),
                         {0xAA, 0x44, 0x12, 0x1C, 0xF1, 0x00, 0x00, 0x20, 0xE0, 0x0F});
  }
  const Bytes hidden_v = cat({false_novatel, V, N, V});
  std::uint64_t complete_novatel = 0;
  for (std::size_t at = 0; at < false_novatel.size(); at += 10) {
    if (at + 4096 <= hidden_v.size()) ++complete_novatel;
  }
  std::uint64_t complete_headers = 0;
  for (std::size_t at = 0; at < false_headers.size(); at += 6) {
    if (at + 4096 <= hidden.size()) ++complete_headers;
  }
  return {
      {"clean", cat({N, U, V}), {N, U, V}, 1, 1, 1, 0, 0, 0},
      {"leading_garbage", cat({bytes(std::string("\0\xffhello", 7)), N}), {N}, 1, 0, 0, 0, 0, 7},
      {"between_packets", cat({N, bytes("xx"), U, {1, 2, 3}, V}), {N, U, V}, 1, 1, 1, 0, 0, 5},
      {"inside_nmea", cat({insert_at(N, 20, {0x00}), U}), {U}, 0, 1, 0, 0, 0, N.size() + 1},
      {"inside_ubx", cat({insert_at(U, 6, {0x55}), N}), {N}, 1, 0, 0, 1, 0, U.size() + 1},
      {"nmea_wrong_checksum", cat({bad_nmea, U}), {U}, 0, 1, 0, 1, 0, bad_nmea.size()},
      {"novatel_wrong_crc", cat({flip(V, 50), N}), {N}, 1, 0, 0, 1, 0, V.size()},
      {"ubx_wrong_checksum", cat({flip(P, 40), V}), {V}, 0, 0, 1, 1, 0, P.size()},
      // The truncated NAV-PVT announces 92 payload bytes and takes the next
      // packets' bytes as its own until its checksum fails: the rescan finds them.
      {"truncated_then_good", cat({first(P, 10), N, V}), {N, V}, 1, 0, 1, 1, 0, 10},
      {"truncated_at_end", cat({N, first(V, 60)}), {N}, 1, 0, 0, 0, 0, 60},
      {"false_nmea_start_hides_ubx", cat({bytes("$GPG"), U}), {U}, 0, 1, 0, 0, 0, 4},
      {"false_ubx_start_hides_nmea", cat({{0xB5}, N}), {N}, 1, 0, 0, 0, 0, 1},
      {"false_novatel_start_hides_ubx", cat({{0xAA, 0x44}, U}), {U}, 0, 1, 0, 0, 0, 2},
      {"ubx_impossible_length", cat({{0xB5, 0x62, 0x01, 0x07, 0xFF, 0xFF}, N}), {N},
       1, 0, 0, 0, 1, 6},
      // A header length below 28 is impossible; the NMEA sentence that
      // follows began inside the false header.
      {"novatel_short_header", cat({{0xAA, 0x44, 0x12, 0x05}, N}), {N}, 1, 0, 0, 0, 1, 4},
      {"novatel_impossible_length",
       cat({{0xAA, 0x44, 0x12, 0x1C, 0x2A, 0x00, 0x02, 0x20, 0xFF, 0xFF}, U}), {U},
       0, 1, 0, 0, 1, 10},
      {"nmea_too_long", cat({too_long, U}), {U}, 0, 1, 0, 0, 1, too_long.size()},
      {"nmea_lf_only", cat({bytes(std::string(doc::kGga) + "\n"), U}),
       {bytes(std::string(doc::kGga) + "\n"), U}, 1, 1, 0, 0, 0, 0},
      {"nmea_cr_cr_lf", cat({cr_cr_lf, U, N}), {cr_cr_lf, U, N}, 2, 1, 0, 0, 0, 0},
      {"nmea_three_crs", cat({bytes(std::string(doc::kGga) + "\r\r\r\n"), U}), {U}, 0, 1, 0, 0, 0,
       std::strlen(doc::kGga) + 4},
      {"false_long_ubx_headers", hidden, {P, N, P}, 1, 2, 0, complete_headers, 0,
       false_headers.size()},
      {"false_long_novatel_headers", hidden_v, {V, N, V}, 1, 0, 2, complete_novatel, 0,
       false_novatel.size()},
      {"nmea_only_accepted", cat({N, U, V}), {N}, 1, 0, 0, 0, 0, U.size() + V.size(),
       LexerProtocols{true, false, false}},
  };
}

class LexerTable : public ::testing::TestWithParam<std::size_t> {};

TEST_P(LexerTable, GivesExactlyTheExpectedPacketsAndCounters) {
  const Case c = cases()[GetParam()];
  SCOPED_TRACE(c.name);
  for (std::size_t chunk : {c.stream.size(), std::size_t{1}, std::size_t{7}}) {
    SCOPED_TRACE("chunk " + std::to_string(chunk));
    const Lexed r = lex(c.stream, chunk, c.accept);
    EXPECT_EQ(r.packets, c.packets);
    EXPECT_EQ(r.counters.nmea, c.nmea);
    EXPECT_EQ(r.counters.ubx, c.ubx);
    EXPECT_EQ(r.counters.novatel, c.novatel);
    EXPECT_EQ(r.counters.checksum_errors, c.checksum);
    EXPECT_EQ(r.counters.length_errors, c.length);
    EXPECT_EQ(r.counters.garbage_bytes, c.garbage);
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, LexerTable, ::testing::Range<std::size_t>(0, cases().size()),
                         [](const auto& p) { return std::string(cases()[p.param].name); });

// Bytes read at a wrong baud rate look like random bytes: all garbage, and
// the packets after them still come out.
TEST(Lexer, RandomBytesOfAWrongBaudRateAreGarbageAndResynchronise) {
  const Bytes noise = random_bytes(20000);
  for (std::size_t chunk : {std::size_t{1}, std::size_t{100}, std::size_t{65536}}) {
    const Lexed r = lex(cat({noise, N, U, V}), chunk);
    EXPECT_EQ(r.packets, (std::vector<Bytes>{N, U, V}));
    EXPECT_EQ(r.counters.garbage_bytes, noise.size());
  }
}

// Every packet of a long interleaved stream with garbage between them.
TEST(Lexer, LongInterleavedStreamLosesNothing) {
  const Bytes P = pvt();
  Bytes stream;
  std::vector<Bytes> expected;
  for (int i = 0; i < 500; ++i) {
    const Bytes& p = i % 3 == 0 ? N : i % 3 == 1 ? P : V;
    stream.insert(stream.end(), p.begin(), p.end());
    expected.push_back(p);
    if (i % 7 == 0) stream.insert(stream.end(), {'$', 0xB5, 0xAA, 0x44});
  }
  const Lexed r = lex(stream, 333);
  EXPECT_EQ(r.packets, expected);
  EXPECT_EQ(r.counters.garbage_bytes, 4u * 72);
}

TEST(Lexer, CountersSubtract) {
  LexerCounters a, b;
  a.nmea = 5;
  a.garbage_bytes = 10;
  b.nmea = 2;
  b.garbage_bytes = 4;
  const LexerCounters d = a - b;
  EXPECT_EQ(d.nmea, 3u);
  EXPECT_EQ(d.garbage_bytes, 6u);
  EXPECT_EQ(d.packets(), 3u);
}

}  // namespace
}  // namespace navd::test
