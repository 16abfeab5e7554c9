// GpsDecoder: records in, GpsReadings out — times of validity through PPS,
// sigma defaults, the NMEA velocity without a vertical component, min_fix,
// stale marking, other records, config validation and counters.
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "tests/support/alloc_counter.h"
#include "drivers/gps/gps_decoder.h"
#include "drivers/gps/gps_encode.h"
#include "tests/gps/gps_test_util.h"

namespace navd::test {
namespace {

using namespace drv;
using namespace drv::gps;

struct Readings : SampleSink {
  std::vector<GpsReading> v;
  void gps(const GpsReading& r) override { v.push_back(r); }
};

RawRecord serial(const Bytes& b, std::int64_t t_ns, std::uint16_t stream = 1) {
  RawRecord r;
  r.stream = stream;
  r.kind = RecordKind::SerialBytes;
  r.t_ns = t_ns;
  r.data = b.data();
  r.size = b.size();
  return r;
}

struct Edge {
  std::vector<std::uint8_t> payload;
  RawRecord record(std::int64_t t_ns, bool rising = true, std::uint16_t stream = 4) {
    encode_gpio(0, rising, payload);
    RawRecord r;
    r.stream = stream;
    r.kind = RecordKind::GpioEdge;
    r.t_ns = t_ns;
    r.data = payload.data();
    r.size = payload.size();
    return r;
  }
};

constexpr std::int64_t kMono0 = 5'000'000'000'000LL;

// UBX epochs at 10 Hz, each arriving 30..70 ms late in two reads, with PPS
// edges at each GPS second: times of validity exact.
TEST(GpsDecoder, UbxWithPpsGivesExactTimesOfValidity) {
  GpsDecoder dec(GpsDecoderConfig{});
  Readings out;
  GpsEpoch e = reference_epoch();
  e.gps_ns -= e.gps_ns % kNsPerS;  // start at the top of a second
  const std::int64_t gps0 = e.gps_ns;
  Edge edge;
  for (int k = 0; k < 50; ++k) {
    const std::int64_t mono = kMono0 + (e.gps_ns - gps0);
    if (k % 10 == 0) dec.feed(edge.record(mono), out);
    dec.feed(edge.record(mono + 100'000, false), out);  // falling edges are not the top
    Bytes b;
    encode_ubx_nav_pvt(e, b);
    const Bytes a(b.begin(), b.begin() + 40), c(b.begin() + 40, b.end());
    const std::int64_t arrival = mono + 30'000'000 + (k % 5) * 10'000'000;
    dec.feed(serial(a, arrival - 1'000'000), out);
    dec.feed(serial(c, arrival), out);
    e.gps_ns += 100'000'000;
  }
  ASSERT_EQ(out.v.size(), 50u);
  for (std::size_t k = 0; k < out.v.size(); ++k) {
    const GpsReading& r = out.v[k];
    EXPECT_EQ(r.meta.seq, k);
    EXPECT_EQ(r.meta.source, Source::Gps);
    EXPECT_EQ(r.meta.stream, 1);
    EXPECT_EQ(r.meta.t_valid_ns, kMono0 + static_cast<std::int64_t>(k) * 100'000'000);
    EXPECT_EQ(r.payload.t_ns, r.meta.t_valid_ns);
    EXPECT_EQ(r.meta.t_arrival_ns, r.meta.t_valid_ns + 30'000'000 + (k % 5) * 10'000'000);
    EXPECT_EQ(r.payload.t_rx_ns, r.meta.t_arrival_ns);
    EXPECT_TRUE(r.payload.has_velocity);
    EXPECT_NEAR(r.payload.v_n_mps.z(), 0.123, 1e-3);
    EXPECT_NEAR(r.payload.sigma_r_n_m.z(), 0.034, 1e-3);
    EXPECT_NEAR(r.payload.sigma_v_mps, 0.03, 1e-3);
    EXPECT_EQ(r.payload.fix, GpsFix::RtkFixed);
    // The receiver's own time of validity, carried for NAV's time.
    EXPECT_TRUE(r.payload.has_gps_time);
    EXPECT_EQ(r.payload.gps_time_ns, gps0 + static_cast<std::int64_t>(k) * 100'000'000);
    EXPECT_EQ(r.payload.leap_s, e.leap_s);
  }
  EXPECT_TRUE(dec.clock().pps_in_use());
}

TEST(GpsDecoder, NmeaHasHorizontalVelocityOnlyAndDefaultSigmasWithoutGst) {
  GpsDecoderConfig c;
  c.protocol = GpsProtocol::Nmea;
  c.default_sigma_h_m = 2.5;
  c.default_sigma_up_m = 4.5;
  c.default_sigma_v_mps = 0.3;
  GpsDecoder dec(c);
  Readings out;
  GpsEpoch e = reference_epoch();
  NmeaSentences no_gst;
  no_gst.gst = false;
  for (int k = 0; k < 3; ++k) {
    Bytes b;
    encode_nmea(e, b, no_gst);
    dec.feed(serial(b, kMono0 + k * 100'000'000), out);
    e.gps_ns += 100'000'000;
  }
  // The first cycle is closed by the second's GGA, which teaches ZDA as the
  // ender: the second and third are handed on at their ZDA.
  ASSERT_EQ(out.v.size(), 3u);
  const GpsSample& s = out.v[0].payload;
  EXPECT_TRUE(s.has_velocity);
  EXPECT_FALSE(s.has_vertical_velocity);
  EXPECT_NEAR(s.v_n_mps.x(), 3.456, 2e-3);
  EXPECT_NEAR(s.v_n_mps.y(), -7.891, 2e-3);
  EXPECT_EQ(s.v_n_mps.z(), 0.0);
  EXPECT_EQ(s.sigma_r_n_m, Eigen::Vector3d(2.5, 2.5, 4.5));
  EXPECT_EQ(s.sigma_v_mps, 0.3);
  EXPECT_NEAR(s.h_m, 592.3456, 1e-3);
}

TEST(GpsDecoder, EpochsBelowMinFixAreCountedNotHandedOn) {
  GpsDecoderConfig c;
  c.min_fix = GpsFix::RtkFloat;
  GpsDecoder dec(c);
  Readings out;
  GpsEpoch e = reference_epoch();
  for (GpsFix f : {GpsFix::Single, GpsFix::Differential, GpsFix::RtkFloat, GpsFix::RtkFixed}) {
    e.fix = f;
    e.gps_ns += 100'000'000;  // one iTOW is one epoch
    Bytes b;
    encode_ubx_nav_pvt(e, b);
    dec.feed(serial(b, kMono0), out);
  }
  ASSERT_EQ(out.v.size(), 2u);
  EXPECT_EQ(out.v[0].payload.fix, GpsFix::RtkFloat);
  EXPECT_EQ(out.v[1].payload.fix, GpsFix::RtkFixed);
  std::map<std::string, std::uint64_t> counters;
  dec.visit_counters([&](const char* n, std::uint64_t v) { counters[n] = v; });
  EXPECT_EQ(counters["below_min_fix"], 2u);
  EXPECT_EQ(counters["ubx_packets"], 4u);
  EXPECT_EQ(counters["samples"], 2u);
}

// A packet cut by a lost line is not completed by the bytes after it; the
// next sample carries kStale; the packet after the loss is not lost.
TEST(GpsDecoder, MarkStaleAbandonsTheCutPacketAndFlagsTheNextSample) {
  GpsDecoder dec(GpsDecoderConfig{});
  Readings out;
  GpsEpoch e = reference_epoch();
  Bytes first, second, third;
  encode_ubx_nav_pvt(e, first);
  e.gps_ns += 100'000'000;
  encode_ubx_nav_pvt(e, second);
  e.gps_ns += 100'000'000;
  encode_ubx_nav_pvt(e, third);
  dec.feed(serial(first, kMono0), out);
  dec.feed(serial(Bytes(second.begin(), second.begin() + 50), kMono0 + 1), out);
  dec.mark_stale(kMono0 + 2);
  dec.feed(serial(third, kMono0 + 3), out);
  ASSERT_EQ(out.v.size(), 2u);
  EXPECT_EQ(out.v[0].meta.flags, 0u);
  EXPECT_EQ(out.v[1].meta.flags, static_cast<std::uint32_t>(kStale));
  EXPECT_EQ(out.v[1].payload.t_rx_ns, kMono0 + 3);
  EXPECT_EQ(dec.epochs().lexer_counters().garbage_bytes, 50u);
  EXPECT_EQ(dec.epochs().lexer_counters().checksum_errors, 0u);
}

TEST(GpsDecoder, RecordsOfOtherStreamsAreCounted) {
  GpsDecoder dec(GpsDecoderConfig{});
  Readings out;
  Bytes b;
  encode_ubx_nav_pvt(reference_epoch(), b);
  dec.feed(serial(b, kMono0, 2), out);
  Edge edge;
  dec.feed(edge.record(kMono0, true, 3), out);
  EXPECT_TRUE(out.v.empty());
  std::map<std::string, std::uint64_t> counters;
  dec.visit_counters([&](const char* n, std::uint64_t v) { counters[n] = v; });
  EXPECT_EQ(counters["other_records"], 2u);
  EXPECT_EQ(counters["pps_edges"], 0u);
}

struct CountingSink : SampleSink {
  std::size_t n = 0;
  void gps(const GpsReading&) override { ++n; }
};

// The lexer's fixed buffer and the parsed messages held by the decoder: no
// heap allocation while decoding, in any protocol.
TEST(GpsDecoder, DecodingAllocatesNothing) {
  for (GpsProtocol p : {GpsProtocol::Nmea, GpsProtocol::Ubx, GpsProtocol::Novatel}) {
    GpsDecoder dec(GpsDecoderConfig{});
    GpsEpoch e = reference_epoch();
    Bytes b;
    for (int k = 0; k < 50; ++k, e.gps_ns += 100'000'000) encode_epoch(p, e, b);
    CountingSink out;
    Edge edge;
    const RawRecord pps = edge.record(kMono0);
    test::start_counting_allocations();
    dec.feed(pps, out);
    for (std::size_t i = 0; i < b.size(); i += 64) {
      RawRecord r;
      r.stream = 1;
      r.t_ns = kMono0 + static_cast<std::int64_t>(i) * 1000;
      r.data = b.data() + i;
      r.size = std::min<std::size_t>(64, b.size() - i);
      dec.feed(r, out);
    }
    EXPECT_EQ(test::stop_counting_allocations(), 0) << protocol_name(p);
    EXPECT_GE(out.n, 49u) << protocol_name(p);
  }
}

TEST(GpsDecoder, ConfigIsValidated) {
  const auto throws_naming = [](GpsDecoderConfig c, const std::string& key) {
    try {
      GpsDecoder d(c);
      ADD_FAILURE() << key << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  GpsDecoderConfig c;
  c.leap_seconds = -1;
  throws_naming(c, "gps.leap_seconds");
  c = {};
  c.latency_s = 3.0;
  throws_naming(c, "gps.latency_s");
  c = {};
  c.clock_window = 0;
  throws_naming(c, "gps.clock_window");
  c = {};
  c.pps_stream = c.gps_stream;
  throws_naming(c, "gps.pps_stream");
  c = {};
  c.default_sigma_h_m = 0.0;
  throws_naming(c, "gps.default_sigma_h_m");
  c = {};
  c.hunt_bauds.clear();
  throws_naming(c, "gps.hunt_bauds");
}

}  // namespace
}  // namespace navd::test
