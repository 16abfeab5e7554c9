// Receiver setup bytes and baud hunting.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "drivers/gps/gps_encode.h"
#include "drivers/byte_order.h"
#include "drivers/gps/gps_setup.h"
#include "tests/gps/documented.h"

namespace navd::test {
namespace {

using namespace drv::gps;
using drv::get_le;

std::vector<Bytes> ubx_packets(const Bytes& b) {
  PacketLexer lexer;
  lexer.push(b.data(), b.size());
  std::vector<Bytes> v;
  Packet p;
  while (lexer.next(p)) v.emplace_back(p.data, p.data + p.size);
  EXPECT_EQ(lexer.counters().garbage_bytes, 0u);
  EXPECT_EQ(lexer.counters().ubx, v.size());
  return v;
}

bool has(const std::vector<Bytes>& v, const Bytes& packet) {
  return std::find(v.begin(), v.end(), packet) != v.end();
}

Bytes cfg_msg(std::uint8_t cls, std::uint8_t id, std::uint8_t rate) {
  Bytes b;
  const std::uint8_t p[3] = {cls, id, rate};
  append_ubx(0x06, 0x01, p, 3, b);
  return b;
}

TEST(UbloxSetup, UbxOutputAtTenHertz) {
  GpsDecoderConfig c;
  c.protocol = GpsProtocol::Ubx;
  c.rate_hz = 10.0;
  const auto packets = ubx_packets(ublox_setup(c, 115200));
  ASSERT_EQ(packets.size(), 1u + 1u + 1u + 8u);
  // CFG-PRT: UART1, 8N1, the line's baud, in UBX+NMEA, out UBX.
  const Bytes& prt = packets[0];
  EXPECT_EQ(prt[2], 0x06);
  EXPECT_EQ(prt[3], 0x00);
  EXPECT_EQ(prt[6], 1);
  EXPECT_EQ(get_le<std::uint32_t>(prt.data() + 6 + 4), 0x8C0u);
  EXPECT_EQ(get_le<std::uint32_t>(prt.data() + 6 + 8), 115200u);
  EXPECT_EQ(get_le<std::uint16_t>(prt.data() + 6 + 12), 0x03);
  EXPECT_EQ(get_le<std::uint16_t>(prt.data() + 6 + 14), 0x01);
  EXPECT_EQ(packets[1], doc::ubx_cfg_rate_10hz());  // byte for byte the published string
  EXPECT_TRUE(has(packets, cfg_msg(0x01, 0x07, 1)));  // NAV-PVT on
  for (std::uint8_t id : {0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x07, 0x08}) {
    EXPECT_TRUE(has(packets, cfg_msg(0xF0, id, 0))) << int(id);  // NMEA off
  }
}

TEST(UbloxSetup, NmeaOutputAtOneHertz) {
  GpsDecoderConfig c;
  c.protocol = GpsProtocol::Nmea;
  c.rate_hz = 1.0;
  const auto packets = ubx_packets(ublox_setup(c, 9600));
  EXPECT_EQ(get_le<std::uint16_t>(packets[0].data() + 6 + 14), 0x02);  // out NMEA
  EXPECT_EQ(get_le<std::uint16_t>(packets[1].data() + 6), 1000);        // measRate ms
  EXPECT_TRUE(has(packets, cfg_msg(0x01, 0x07, 0)));
  for (std::uint8_t id : {0x00, 0x04, 0x05, 0x07, 0x08}) {
    EXPECT_TRUE(has(packets, cfg_msg(0xF0, id, 1))) << int(id);
  }
  EXPECT_THROW(ublox_setup(c, 0), std::invalid_argument);
}

TEST(NovatelSetup, Commands) {
  GpsDecoderConfig c;
  c.protocol = GpsProtocol::Novatel;
  c.rate_hz = 10.0;
  EXPECT_EQ(novatel_setup(c), "UNLOGALL COM1\r\nLOG COM1 BESTXYZB ONTIME 0.1\r\n");
  c.protocol = GpsProtocol::Nmea;
  c.rate_hz = 1.0;
  c.novatel_port = "COM2";
  EXPECT_EQ(novatel_setup(c),
            "UNLOGALL COM2\r\nLOG COM2 GPGGA ONTIME 1\r\nLOG COM2 GPRMC ONTIME 1\r\n"
            "LOG COM2 GPVTG ONTIME 1\r\nLOG COM2 GPGST ONTIME 1\r\nLOG COM2 GPZDA ONTIME 1\r\n");
}

// The hunt as a transport drives it: a window of bytes at each candidate
// rate through the lexer. The receiver sends at 38400; at other rates the
// line gives noise.
struct Line {
  int receiver_baud = 38400;
  std::mt19937 rng{11};
  Bytes window(int baud) {
    Bytes b;
    if (baud != receiver_baud) {
      for (std::size_t i = 0; i < BaudHunter::kWindowBytes; ++i) b.push_back(std::uint8_t(rng()));
      return b;
    }
    while (b.size() < BaudHunter::kWindowBytes) encode_nmea(reference_epoch(), b);
    return b;
  }
};

LexerCounters listen(PacketLexer& lexer, const Bytes& b) {
  const LexerCounters before = lexer.counters();
  lexer.push(b.data(), b.size());
  Packet p;
  while (lexer.next(p)) {
  }
  return lexer.counters() - before;
}

TEST(BaudHunter, FindsTheRateKeepsItAndHuntsAgainWhenItChanges) {
  BaudHunter hunter({9600, 115200, 38400, 4800});
  PacketLexer lexer;
  Line line;
  std::vector<int> tried;
  for (int i = 0; i < 6 && !hunter.locked(); ++i) {
    tried.push_back(hunter.current());
    hunter.judge(listen(lexer, line.window(hunter.current())));
  }
  EXPECT_EQ(tried, (std::vector<int>{9600, 115200, 38400}));
  EXPECT_EQ(hunter.current(), 38400);
  EXPECT_EQ(hunter.judge(listen(lexer, line.window(38400))), BaudHunter::Verdict::Keep);
  line.receiver_baud = 4800;  // the receiver was reconfigured
  EXPECT_EQ(hunter.judge(listen(lexer, line.window(38400))), BaudHunter::Verdict::TryNext);
  EXPECT_EQ(hunter.current(), 4800);
  EXPECT_EQ(hunter.judge(listen(lexer, line.window(4800))), BaudHunter::Verdict::Keep);
}

TEST(BaudHunter, OneFlukePacketDoesNotLock) {
  BaudHunter hunter({9600, 38400});
  LexerCounters w;
  w.nmea = 1;
  w.garbage_bytes = 1000;
  EXPECT_EQ(hunter.judge(w), BaudHunter::Verdict::TryNext);
  EXPECT_EQ(hunter.current(), 38400);
  EXPECT_THROW(BaudHunter({}), std::invalid_argument);
}

}  // namespace
}  // namespace navd::test
