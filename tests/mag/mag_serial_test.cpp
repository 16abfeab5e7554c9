// The serial fluxgate lexer: which samples come out of which bytes, and the
// counters, for clean, corrupted, truncated, overlong and noisy input.
#include "drivers/mag/mag_serial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "drivers/mag/mag_ascii.h"
#include "drivers/mag/mag_encode.h"
#include "tests/mag/mag_test_util.h"

namespace navd::drv {
namespace {

using Counters = std::map<std::string, std::uint64_t>;
using test::MagCollector;
using test::nonzero_counters;

constexpr std::uint16_t kStream = 2;
constexpr std::size_t kMaxBody = mag_ascii::kMaxFrame - 2;

MagDecoderConfig serial_config() {
  MagDecoderConfig c;
  c.transport = MagTransport::Serial;
  c.stream = kStream;
  return c;
}

// Frame k: X = 1000 k + 0.25 nT, so the samples out name the frames they came from.
std::string frame(int k, std::uint16_t seq) {
  std::vector<std::uint8_t> b;
  encode_mag_ascii(Eigen::Vector3d(1000.0 * k + 0.25, -2.0 * k, 30000.0), seq, 20.5, b);
  return std::string(b.begin(), b.end());
}
std::string frame(int k) { return frame(k, static_cast<std::uint16_t>(k)); }

// A frame around `body` with its correct CRC: the decoder must reject the
// body itself.
std::string with_crc(const std::string& body) {
  char crc[8];
  std::snprintf(crc, sizeof crc, "*%04X",
                mag_ascii::crc16(reinterpret_cast<const std::uint8_t*>(body.data()), body.size()));
  return "$" + body + crc + "\r\n";
}

// Frame k with one digit of X changed and the CRC left as it was.
std::string corrupted(int k) {
  std::string f = frame(k);
  f[f.find(',', 8) + 1] ^= 0x01;
  return f;
}

struct Fed {
  std::vector<MagReading> out;
  Counters counters;
};

Fed feed(const std::string& bytes, MagDecoderConfig c = serial_config(), std::int64_t t_ns = 1000) {
  SerialMagDecoder d(c);
  MagCollector sink;
  const std::vector<std::uint8_t> v(bytes.begin(), bytes.end());
  d.feed(test::record(kStream, RecordKind::SerialBytes, t_ns, v), sink);
  return {sink.out, nonzero_counters(d)};
}

std::vector<double> xs(const std::vector<MagReading>& out) {
  std::vector<double> x;
  for (const auto& r : out) x.push_back(r.payload.B_m_nT.x());
  return x;
}

struct LexCase {
  const char* name;
  std::string input;
  std::vector<double> x_out;  // X of each sample handed on, in order
  Counters counters;          // every non-zero counter
};

std::vector<LexCase> lex_cases() {
  const std::string F1 = frame(1), F2 = frame(2), F3 = frame(3);
  const std::string overlong = "$MAGXYZ," + std::string(100, 'A') + "\r\n";
  // Bytes after '$' up to '\n': those beyond kMaxBody and the '\n' are hunted.
  const std::uint64_t overlong_garbage = (overlong.size() - 2) - kMaxBody + 1;
  std::string lower = F1;
  for (std::size_t i = lower.find('*'); i < lower.size(); ++i) lower[i] = std::tolower(lower[i]);
  lower.erase(lower.size() - 2, 1);  // "\r\n" -> "\n"
  return {
      {"two clean frames", F1 + F2, {1000.25, 2000.25}, {{"frames", 2}, {"samples", 2}}},
      {"leading garbage",
       std::string("\x00\xffxyz\r\n", 7) + F1,
       {1000.25},
       {{"frames", 1}, {"samples", 1}, {"garbage_bytes", 7}}},
      {"garbage between frames",
       F1 + "ab" + F2 + "*\n" + F3,
       {1000.25, 2000.25, 3000.25},
       {{"frames", 3}, {"samples", 3}, {"garbage_bytes", 4}}},
      {"wrong checksum",
       F1 + corrupted(2) + F3,
       {1000.25, 3000.25},
       {{"frames", 2}, {"samples", 2}, {"checksum_errors", 1}, {"missed_seq", 1}, {"stale", 1}}},
      {"truncated frame then a good one",
       F1.substr(0, 20) + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"truncated", 1}}},
      {"truncated by a control byte",
       F1.substr(0, 20) + "\x01" + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"truncated", 1}, {"garbage_bytes", 1}}},
      {"truncated by a byte above ASCII",
       F1.substr(0, 30) + "\xb5" + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"truncated", 1}, {"garbage_bytes", 1}}},
      {"dollar inside a frame restarts it",
       "$MAGXY" + F1,
       {1000.25},
       {{"frames", 1}, {"samples", 1}, {"truncated", 1}}},
      {"overlong frame",
       overlong + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"overlong", 1}, {"garbage_bytes", overlong_garbage}}},
      {"no CRC",
       "$MAGXYZ,1,1.00,2.00,3.00,\r\n" + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"malformed", 1}}},
      {"CRC not hex",
       "$MAGXYZ,1,1.00,2.00,3.00,*12G4\r\n" + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"malformed", 1}}},
      {"field not a number",
       with_crc("MAGXYZ,1,12a.0,1,2,") + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"malformed", 1}}},
      {"field missing",
       with_crc("MAGXYZ,1,1,2") + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"malformed", 1}}},
      {"field empty",
       with_crc("MAGXYZ,1,1,,3,") + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"malformed", 1}}},
      {"extra field",
       with_crc("MAGXYZ,1,1,2,3,4,5") + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"malformed", 1}}},
      {"other talker",
       with_crc("MAGABC,1,1,2,3,") + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"malformed", 1}}},
      {"four fraction digits",
       with_crc("MAGXYZ,1,1.0001,2,3,") + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"malformed", 1}}},
      {"seven integer digits",
       with_crc("MAGXYZ,1,1000000,2,3,") + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"malformed", 1}}},
      {"counter beyond 16 bits",
       with_crc("MAGXYZ,65536,1,2,3,") + F2,
       {2000.25},
       {{"frames", 1}, {"samples", 1}, {"malformed", 1}}},
      {"bare LF and lower-case CRC", lower, {1000.25}, {{"frames", 1}, {"samples", 1}}},
      {"empty temperature, sign and few digits",
       with_crc("MAGXYZ,9,+1.5,-0.125,7,"),
       {1.5},
       {{"frames", 1}, {"samples", 1}}},
  };
}

TEST(SerialMagLexer, EachCaseHandsOnExactlyTheGoodFramesAndCountsTheRest) {
  for (const LexCase& c : lex_cases()) {
    SCOPED_TRACE(c.name);
    const Fed f = feed(c.input);
    EXPECT_EQ(xs(f.out), c.x_out);
    EXPECT_EQ(f.counters, c.counters);
  }
}

TEST(SerialMagLexer, SameResultWhateverTheReadBoundaries) {
  for (const LexCase& c : lex_cases()) {
    SCOPED_TRACE(c.name);
    SerialMagDecoder d(serial_config());
    MagCollector sink;
    for (std::size_t i = 0; i < c.input.size(); ++i) {  // one byte per read
      const std::vector<std::uint8_t> b{static_cast<std::uint8_t>(c.input[i])};
      d.feed(test::record(kStream, RecordKind::SerialBytes, 1000 + i, b), sink);
    }
    EXPECT_EQ(xs(sink.out), c.x_out);
    EXPECT_EQ(nonzero_counters(d), c.counters);
  }
}

TEST(SerialMagLexer, DecodesTheDocumentedExampleFrames) {
  // docs/drivers_mag.md, "Serial frame": CRCs computed independently.
  const Fed a = feed("$MAGXYZ,1234,18510.25,-1520.50,43012.75,23.40*CF51\r\n");
  ASSERT_EQ(a.out.size(), 1u);
  EXPECT_EQ(a.out[0].payload.B_m_nT, Eigen::Vector3d(18510.25, -1520.5, 43012.75));
  const Fed b = feed("$MAGXYZ,7,-20000.5,0,48000.125,*C2F4\r\n");
  ASSERT_EQ(b.out.size(), 1u);
  EXPECT_EQ(b.out[0].payload.B_m_nT, Eigen::Vector3d(-20000.5, 0.0, 48000.125));
}

TEST(SerialMagLexer, CrcIsCcittFalse) {
  const std::string check = "123456789";
  EXPECT_EQ(mag_ascii::crc16(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()),
            0x29B1);
}

TEST(SerialMagLexer, RandomNoiseGivesNothingAndTheNextFrameDecodes) {
  std::mt19937 rng(42);
  std::string noise(1 << 16, '\0');
  for (char& ch : noise) ch = static_cast<char>(rng() & 0xFF);
  const Fed f = feed(noise + frame(5));
  EXPECT_EQ(xs(f.out), std::vector<double>{5000.25});
  EXPECT_EQ(f.counters.at("frames"), 1u);
  EXPECT_GT(f.counters.at("garbage_bytes"), 0u);
}

// What a UART at `rx_baud` reads from 8N1 characters sent at `tx_baud`.
std::string at_wrong_baud(const std::string& sent, double tx_baud, double rx_baud) {
  std::vector<bool> line(20, true);  // idle high
  for (unsigned char ch : sent) {
    line.push_back(false);
    for (int b = 0; b < 8; ++b) line.push_back((ch >> b) & 1);
    line.push_back(true);
  }
  line.insert(line.end(), 20, true);
  const double r = tx_baud / rx_baud;  // sent bits per received bit
  const auto level = [&](double pos) { return line[static_cast<std::size_t>(pos)]; };
  std::string got;
  for (double pos = 0; pos + 10 * r < line.size();) {
    if (level(pos)) {
      pos += 1;  // hunt for a start bit in steps of a sent bit
      continue;
    }
    unsigned ch = 0;
    for (int b = 0; b < 8; ++b) ch |= unsigned(level(pos + r * (1.5 + b))) << b;
    got.push_back(static_cast<char>(ch));
    pos += r * 9.5;  // to the middle of the stop bit, then hunt for the next start
  }
  return got;
}

TEST(SerialMagLexer, WrongBaudNoiseGivesNoSampleAndTheLexerRecovers) {
  std::string sent;
  for (int k = 0; k < 50; ++k) sent += frame(k);
  for (double rx : {9600.0, 38400.0, 57600.0, 230400.0}) {
    SCOPED_TRACE(rx);
    const std::string noise = at_wrong_baud(sent, 115200.0, rx);
    ASSERT_FALSE(noise.empty());
    const Fed f = feed(noise + frame(7, 0));
    EXPECT_EQ(xs(f.out), std::vector<double>{7000.25});
  }
}

TEST(SerialMagLexer, TimeOfValidityIsTheFirstByteMinusTheLatency) {
  MagDecoderConfig c = serial_config();
  c.latency_ns = 2000000;
  const double char_ns = 1e9 * 10 / 115200;
  const std::string bytes = "xyz" + frame(1) + "ab";
  const std::int64_t t = 5000000000;
  const Fed f = feed(bytes, c, t);
  ASSERT_EQ(f.out.size(), 1u);
  const auto back = std::llround(char_ns * static_cast<double>(bytes.size() - 1 - 3));
  EXPECT_EQ(f.out[0].meta.t_valid_ns, t - back - c.latency_ns);
  EXPECT_EQ(f.out[0].payload.t_ns, f.out[0].meta.t_valid_ns);
  EXPECT_EQ(f.out[0].meta.t_arrival_ns, t);
}

TEST(SerialMagLexer, FrameSplitAcrossReadsAtEveryOffset) {
  MagDecoderConfig c = serial_config();
  c.latency_ns = 1000000;
  c.serial.baud = 9600;
  const double char_ns = 1e9 * 10 / 9600;
  const std::string f1 = frame(1);
  const std::int64_t t1 = 100000000, t2 = 200000000;
  for (std::size_t k = 1; k < f1.size(); ++k) {
    SCOPED_TRACE(k);
    SerialMagDecoder d(c);
    MagCollector sink;
    const std::vector<std::uint8_t> a(f1.begin(), f1.begin() + k), b(f1.begin() + k, f1.end());
    d.feed(test::record(kStream, RecordKind::SerialBytes, t1, a), sink);
    d.feed(test::record(kStream, RecordKind::SerialBytes, t2, b), sink);
    ASSERT_EQ(sink.out.size(), 1u);
    EXPECT_EQ(sink.out[0].meta.t_valid_ns,
              t1 - std::llround(char_ns * static_cast<double>(k - 1)) - c.latency_ns);
    EXPECT_EQ(sink.out[0].meta.t_arrival_ns, t2);
  }
}

std::vector<MagReading> feed_seqs(const std::vector<std::uint16_t>& seqs, Counters& counters) {
  std::string s;
  for (std::size_t i = 0; i < seqs.size(); ++i) s += frame(static_cast<int>(i), seqs[i]);
  Fed f = feed(s);
  counters = f.counters;
  return f.out;
}

std::vector<bool> stale_flags(const std::vector<MagReading>& out) {
  std::vector<bool> v;
  for (const auto& r : out) v.push_back(r.meta.flags & kStale);
  return v;
}

TEST(SerialMagSequence, GapMarksTheNextSampleStale) {
  Counters c;
  const auto out = feed_seqs({1, 2, 5, 6}, c);
  EXPECT_EQ(stale_flags(out), (std::vector<bool>{false, false, true, false}));
  EXPECT_EQ(c, (Counters{{"frames", 4}, {"samples", 4}, {"missed_seq", 2}, {"stale", 1}}));
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].meta.seq, i);
}

TEST(SerialMagSequence, RepeatIsDroppedWrapIsNotAGapRestartIsStale) {
  Counters c;
  const auto out = feed_seqs({65534, 65534, 65535, 0, 1, 0}, c);
  EXPECT_EQ(xs(out), (std::vector<double>{0.25, 2000.25, 3000.25, 4000.25, 5000.25}));
  EXPECT_EQ(stale_flags(out), (std::vector<bool>{false, false, false, false, true}));
  EXPECT_EQ(
      c,
      (Counters{
          {"frames", 6}, {"samples", 5}, {"repeated_seq", 1}, {"seq_restarts", 1}, {"stale", 1}}));
}

TEST(SerialMagDecoder, MarkStaleDropsThePartialFrameAndFlagsTheNextSample) {
  SerialMagDecoder d(serial_config());
  MagCollector sink;
  const std::string f1 = frame(1), f2 = frame(2);
  const std::vector<std::uint8_t> a(f1.begin(), f1.begin() + 10);
  std::vector<std::uint8_t> b(f1.begin() + 10, f1.end());
  b.insert(b.end(), f2.begin(), f2.end());
  d.feed(test::record(kStream, RecordKind::SerialBytes, 1, a), sink);
  d.mark_stale(2);
  d.feed(test::record(kStream, RecordKind::SerialBytes, 3, b), sink);
  EXPECT_EQ(xs(sink.out), std::vector<double>{2000.25});
  EXPECT_EQ(sink.out[0].meta.flags, std::uint32_t{kStale});
  EXPECT_EQ(nonzero_counters(d), (Counters{{"frames", 1},
                                           {"samples", 1},
                                           {"truncated", 1},
                                           {"garbage_bytes", f1.size() - 10},
                                           {"stale", 1}}));
}

TEST(SerialMagDecoder, ComponentAtTheRangeIsSaturated) {
  const Fed f = feed(with_crc("MAGXYZ,1,99999.99,0,0,") + with_crc("MAGXYZ,2,0,-100000,0,"));
  ASSERT_EQ(f.out.size(), 2u);
  EXPECT_EQ(f.out[0].meta.flags, 0u);
  EXPECT_EQ(f.out[1].meta.flags, std::uint32_t{kSaturated});
  EXPECT_EQ(f.counters.at("saturated"), 1u);
}

TEST(SerialMagDecoder, MetaNamesTheSourceAndStream) {
  const Fed f = feed(frame(1) + frame(2));
  ASSERT_EQ(f.out.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(f.out[i].meta.source, Source::Mag);
    EXPECT_EQ(f.out[i].meta.stream, kStream);
    EXPECT_EQ(f.out[i].meta.seq, i);
  }
}

TEST(SerialMagDecoder, RecordsOfOtherStreamsOrKindsAreIgnored) {
  SerialMagDecoder d(serial_config());
  MagCollector sink;
  const std::string f = frame(1);
  const std::vector<std::uint8_t> v(f.begin(), f.end());
  d.feed(test::record(kStream + 1, RecordKind::SerialBytes, 1, v), sink);
  d.feed(test::record(kStream, RecordKind::CanFrame, 1, v), sink);
  EXPECT_TRUE(sink.out.empty());
  EXPECT_EQ(nonzero_counters(d), (Counters{{"ignored_records", 2}}));
}

}  // namespace
}  // namespace navd::drv

namespace navd::drv {
namespace {

TEST(SerialMagDecoder, CarriesTheFrameTemperatureAndNoneWhenTheFieldIsEmpty) {
  const Fed f = feed(frame(1) + with_crc("MAGXYZ,2,0,0,0,"));
  ASSERT_EQ(f.out.size(), 2u);
  EXPECT_TRUE(f.out[0].payload.has_temperature);
  EXPECT_DOUBLE_EQ(f.out[0].payload.temp_C, 20.5);
  EXPECT_FALSE(f.out[1].payload.has_temperature);
}

}  // namespace
}  // namespace navd::drv
