// The fluxgate on SocketCAN: assembling the two frames of a sample, frames
// lost, repeated or reordered, foreign and bad frames, saturation, times.
#include "drivers/mag/mag_can.h"

#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>

#include "drivers/mag/mag_encode.h"
#include "drivers/raw_record.h"
#include "tests/mag/mag_test_util.h"

namespace navd::drv {
namespace {

using Counters = std::map<std::string, std::uint64_t>;
using test::MagCollector;
using test::nonzero_counters;

constexpr std::uint16_t kStream = 2;
constexpr std::uint32_t kBase = 0x310;

MagDecoderConfig can_config() {
  MagDecoderConfig c;
  c.transport = MagTransport::Can;
  c.stream = kStream;
  c.latency_ns = 500000;
  c.can.base_id = kBase;
  return c;
}

using Frames = std::array<std::vector<std::uint8_t>, 2>;

// Sample k: X = 100 k nT.
Frames sample(int k, std::uint16_t seq, const MagCanLayout& l = can_config().can) {
  Frames f;
  encode_mag_can(l, Eigen::Vector3d(100.0 * k, -3000.0, 45000.0), seq, 21.0, 100000.0, f);
  return f;
}

struct Bench {
  CanMagDecoder d{can_config()};
  MagCollector sink;
  std::int64_t t_ns = 0;
  void feed(const std::vector<std::uint8_t>& payload) {
    t_ns += 1000000;
    d.feed(test::record(kStream, RecordKind::CanFrame, t_ns, payload), sink);
  }
  std::vector<double> xs() const {
    std::vector<double> x;
    for (const auto& r : sink.out) x.push_back(r.payload.B_m_nT.x());
    return x;
  }
};

TEST(CanMag, DecodesTheDocumentedLayout) {
  // X = 0x0F4240 * 0.02 = 20000 nT, Y = -1 * 0.02, Z = -0x0186A0 * 0.02 = -2000 nT.
  const std::uint8_t f0[8] = {0x34, 0x12, 0x40, 0x42, 0x0F, 0xFF, 0xFF, 0xFF};
  const std::uint8_t f1[8] = {0x34, 0x12, 0x60, 0x79, 0xFE, 0x34, 0x08, 0x00};
  Bench b;
  std::vector<std::uint8_t> p;
  encode_can(kBase, f0, 8, 0, p);
  b.feed(p);
  encode_can(kBase + 1, f1, 8, 0, p);
  b.feed(p);
  ASSERT_EQ(b.sink.out.size(), 1u);
  EXPECT_NEAR(b.sink.out[0].payload.B_m_nT.x(), 20000.0, 1e-9);
  EXPECT_NEAR(b.sink.out[0].payload.B_m_nT.y(), -0.02, 1e-12);
  EXPECT_NEAR(b.sink.out[0].payload.B_m_nT.z(), -2000.0, 1e-9);
  EXPECT_EQ(b.sink.out[0].meta.flags, 0u);
  // The first frame's arrival is the reference, the second's the arrival.
  EXPECT_EQ(b.sink.out[0].meta.t_valid_ns, 1000000 - 500000);
  EXPECT_EQ(b.sink.out[0].meta.t_arrival_ns, 2000000);
}

TEST(CanMag, EitherOrderAssembles) {
  Bench b;
  const Frames s1 = sample(1, 1), s2 = sample(2, 2);
  b.feed(s1[0]);
  b.feed(s1[1]);
  b.feed(s2[1]);
  b.feed(s2[0]);
  EXPECT_EQ(b.xs(), (std::vector<double>{100.0, 200.0}));
  EXPECT_EQ(nonzero_counters(b.d), (Counters{{"frames", 4}, {"samples", 2}, {"out_of_order", 1}}));
}

TEST(CanMag, LostFrameDropsItsSampleAndTheNextIsStale) {
  for (int lost = 0; lost < 2; ++lost) {
    SCOPED_TRACE(lost);
    Bench b;
    const Frames s0 = sample(0, 10), s1 = sample(1, 11), s2 = sample(2, 12);
    b.feed(s0[0]);
    b.feed(s0[1]);
    b.feed(s1[1 - lost]);
    b.feed(s2[0]);
    b.feed(s2[1]);
    EXPECT_EQ(b.xs(), (std::vector<double>{0.0, 200.0}));
    ASSERT_EQ(b.sink.out.size(), 2u);
    EXPECT_EQ(b.sink.out[1].meta.flags, std::uint32_t{kStale});
    EXPECT_EQ(
        nonzero_counters(b.d),
        (Counters{
            {"frames", 5}, {"samples", 2}, {"incomplete", 1}, {"missed_seq", 1}, {"stale", 1}}));
  }
}

TEST(CanMag, RepeatedFrameAndRepeatedSample) {
  Bench b;
  const Frames s1 = sample(1, 1), s2 = sample(2, 2);
  b.feed(s1[0]);
  b.feed(s1[0]);
  b.feed(s1[1]);
  b.feed(s1[0]);  // the same sample sent again: assembled, then dropped as a repeat
  b.feed(s1[1]);
  b.feed(s2[0]);
  b.feed(s2[1]);
  EXPECT_EQ(b.xs(), (std::vector<double>{100.0, 200.0}));
  EXPECT_EQ(nonzero_counters(b.d),
            (Counters{{"frames", 7}, {"samples", 2}, {"repeated_frames", 1}, {"repeated_seq", 1}}));
}

TEST(CanMag, MarkStaleDropsAHalfSample) {
  Bench b;
  const Frames s1 = sample(1, 1), s2 = sample(2, 2);
  b.feed(s1[0]);
  b.d.mark_stale(b.t_ns);
  b.feed(s1[1]);  // alone now: waits for a partner that never comes
  b.feed(s2[0]);
  b.feed(s2[1]);
  EXPECT_EQ(b.xs(), (std::vector<double>{200.0}));
  EXPECT_EQ(b.sink.out[0].meta.flags, std::uint32_t{kStale});
  EXPECT_EQ(nonzero_counters(b.d),
            (Counters{{"frames", 4}, {"samples", 1}, {"incomplete", 2}, {"stale", 1}}));
}

TEST(CanMag, ForeignBadAndErrorFramesAreCountedAndSkipped) {
  Bench b;
  const Frames s1 = sample(1, 1);
  const std::uint8_t data[8] = {};
  std::vector<std::uint8_t> p;
  encode_can(kBase + 2, data, 8, 0, p);  // another device's id
  b.feed(p);
  encode_can(kBase | CAN_EFF_FLAG, data, 8, 0, p);  // same number, extended: not ours
  b.feed(p);
  encode_can(kBase, data, 6, 0, p);  // short
  b.feed(p);
  encode_can(kBase | CAN_RTR_FLAG, data, 0, 0, p);  // remote request
  b.feed(p);
  encode_can(CAN_ERR_FLAG | CAN_ERR_BUSOFF, data, 8, 0, p);
  b.feed(p);
  b.d.feed(test::record(kStream, RecordKind::SerialBytes, 0, s1[0]), b.sink);
  b.feed(s1[0]);
  b.feed(s1[1]);
  EXPECT_EQ(b.xs(), (std::vector<double>{100.0}));
  EXPECT_EQ(nonzero_counters(b.d), (Counters{{"frames", 2},
                                             {"samples", 1},
                                             {"other_ids", 2},
                                             {"bad_frames", 2},
                                             {"error_frames", 1},
                                             {"ignored_records", 1}}));
}

TEST(CanMag, ExtendedIds) {
  MagDecoderConfig c = can_config();
  c.can.extended = true;
  c.can.base_id = 0x18FF5010;
  CanMagDecoder d(c);
  MagCollector sink;
  const Frames s = sample(3, 3, c.can);
  for (const auto& f : s) d.feed(test::record(kStream, RecordKind::CanFrame, 1, f), sink);
  ASSERT_EQ(sink.out.size(), 1u);
  EXPECT_EQ(mag_can::can_id(c.can, 1), (0x18FF5011u | CAN_EFF_FLAG));
}

// Each of the three tests alone: the sensor's status bit (set by the encoder at
// its range), the i24 limits, and the decoder's configured range.
std::uint32_t flags_of(const Eigen::Vector3d& B, double sensor_range_nT, double config_range_nT) {
  MagDecoderConfig c = can_config();
  c.range_nT = config_range_nT;
  CanMagDecoder d(c);
  MagCollector sink;
  Frames f;
  encode_mag_can(c.can, B, 1, 20.0, sensor_range_nT, f);
  for (const auto& p : f) d.feed(test::record(kStream, RecordKind::CanFrame, 1, p), sink);
  return sink.out.at(0).meta.flags;
}

TEST(CanMag, OverRangeStatusRawLimitsAndConfiguredRangeAreSaturated) {
  const std::uint32_t sat = kSaturated;
  EXPECT_EQ(flags_of({99999.0, 0, 0}, 100000.0, 100000.0), 0u);
  EXPECT_EQ(flags_of({10.0, 0, 0}, 5.0, 1e9), sat);            // status bit
  EXPECT_EQ(flags_of({0, 1e6, 0}, 1e9, 1e9), sat);             // clipped to the i24 limit
  EXPECT_EQ(flags_of({0, -167772.0, 0}, 1e9, 1e9), 0u);        // just inside it
  EXPECT_EQ(flags_of({0, 0, -100000.0}, 1e9, 100000.0), sat);  // configured range
}

}  // namespace
}  // namespace navd::drv

namespace navd::drv {
namespace {

TEST(CanMag, CarriesTheSecondFrameTemperatureAndNoneForItsNoValueCode) {
  // Temperature 0x0834 = 2100 * 0.01 = 21.00 degC, then -32768: none.
  const std::uint8_t f0[8] = {0x34, 0x12, 0x40, 0x42, 0x0F, 0xFF, 0xFF, 0xFF};
  const std::uint8_t f1[8] = {0x34, 0x12, 0x60, 0x79, 0xFE, 0x34, 0x08, 0x00};
  const std::uint8_t g0[8] = {0x35, 0x12, 0x40, 0x42, 0x0F, 0xFF, 0xFF, 0xFF};
  const std::uint8_t g1[8] = {0x35, 0x12, 0x60, 0x79, 0xFE, 0x00, 0x80, 0x00};
  Bench b;
  std::vector<std::uint8_t> p;
  for (const auto& [id, f] : {std::pair{kBase, f0}, {kBase + 1, f1}, {kBase, g0}, {kBase + 1, g1}}) {
    encode_can(id, f, 8, 0, p);
    b.feed(p);
  }
  ASSERT_EQ(b.sink.out.size(), 2u);
  EXPECT_TRUE(b.sink.out[0].payload.has_temperature);
  EXPECT_NEAR(b.sink.out[0].payload.temp_C, 21.0, 1e-12);
  EXPECT_FALSE(b.sink.out[1].payload.has_temperature);
}

}  // namespace
}  // namespace navd::drv
