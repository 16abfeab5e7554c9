#include <gtest/gtest.h>

#include <random>

#include "tests/support/alloc_counter.h"
#include "imu_fixtures.h"

namespace navd::drv {
namespace {

using test::counters;
using test::ImuList;
using test::Record;
using test::RecordList;

constexpr std::int64_t kT0 = 1'000'000'000;

// The decoder told the encoder's read latency: the clock model is then exact.
AdcImuConfig matched() {
  AdcImuConfig c;
  c.read_latency_s = AdcEncoderOptions{}.read_latency_s;
  return c;
}

RecordList encode(const AdcImuConfig& config, const AdcEncoderOptions& o, int n,
                  const ImuCalibration& cal = test::test_calibration()) {
  AdcImuEncoder enc(config, cal, o);
  RecordList r;
  for (const ImuSample& s : test::motion(n, config.scan_rate_hz, kT0)) enc.push(s, r);
  enc.finish(r);
  return r;
}

void feed(AdcImuDecoder& d, const std::vector<Record>& rs, ImuList& out) {
  for (const Record& r : rs) d.feed(r.view(), out);
}

TEST(AdcImuDecoder, RingReadsHandEachScanOnceInOrder) {
  const AdcImuConfig config = matched();
  AdcEncoderOptions o;
  o.scans_per_read = 3;
  const RecordList r = encode(config, o, 30);
  AdcImuDecoder d(config, test::test_calibration());
  ImuList out;
  for (const Record& rec : r.list) {
    d.feed(rec.view(), out);
    d.feed(rec.view(), out);  // every transaction twice
  }
  const auto c = counters(d);
  ASSERT_EQ(out.list.size(), 30u);
  for (std::size_t k = 0; k < out.list.size(); ++k) {
    EXPECT_EQ(out.list[k].payload.t_ns, kT0 + s_to_ns(k / 200.0)) << k;
    EXPECT_EQ(out.list[k].meta.seq, k);
    EXPECT_EQ(out.list[k].meta.flags, k == 0 ? 0u : std::uint32_t{kInterpolated}) << k;
  }
  EXPECT_EQ(c.at("scans"), 30u);
  EXPECT_EQ(c.at("missed"), 0u);
  // 10 reads, read i shows min(3 i, 7) scans of which 3 are new; then again,
  // all old: a duplicate transaction each time.
  EXPECT_EQ(c.at("duplicates"), 10u);
  EXPECT_EQ(c.at("reread_slots"), (0u + 3u + 8u * 4u) + (3u + 6u + 8u * 7u));
  EXPECT_EQ(d.device_check(), AdcImuDecoder::DeviceCheck::Match);
}

TEST(AdcImuDecoder, MissedScansAreCountedAndTheNextSampleIsStale) {
  const AdcImuConfig config = matched();
  const RecordList r = encode(config, {}, 40);  // one read per scan
  AdcImuDecoder d(config, test::test_calibration());
  ImuList out;
  std::vector<Record> kept;
  // Drop the reads of scans 10..19: the reads of 20.. show 14..20, so 10..13 are lost.
  for (const Record& rec : r.list) {
    const auto b = as_modbus(rec.view());
    const bool ring = b->address == adc::kNewestRegister;
    const std::uint16_t newest = ring ? b->reg(0) : 0;
    if (!(ring && newest >= 10 && newest < 20)) kept.push_back(rec);
  }
  feed(d, kept, out);
  const auto c = counters(d);
  EXPECT_EQ(c.at("missed"), 4u);
  EXPECT_EQ(c.at("scans"), 36u);
  for (const auto& s : out.list) {
    const bool after_gap = s.meta.seq == 10;  // scan 14
    EXPECT_EQ((s.meta.flags & kStale) != 0, after_gap) << s.meta.seq;
    // The first scan after the gap has no predecessor to interpolate with.
    EXPECT_EQ((s.meta.flags & kInterpolated) != 0, s.meta.seq != 0 && !after_gap) << s.meta.seq;
  }
  EXPECT_EQ(out.list[10].payload.t_ns, kT0 + s_to_ns(14 / 200.0));
}

TEST(AdcImuDecoder, CounterWrapsAroundWithoutLosingAScan) {
  const AdcImuConfig config = matched();
  AdcEncoderOptions o;
  o.first_counter = 65530;
  // Reads every K - 1 or K scans: the wrap must not overwrite an unread slot.
  o.scans_per_read = config.ring_size;
  const RecordList r = encode(config, o, 21);
  AdcImuDecoder d(config, test::test_calibration());
  ImuList out;
  feed(d, r.list, out);
  const auto c = counters(d);
  EXPECT_EQ(c.at("scans"), 21u);
  EXPECT_EQ(c.at("missed"), 0u);
  EXPECT_EQ(c.at("restarts"), 0u);
  EXPECT_EQ(c.at("bad_slots"), 0u);
  for (std::size_t k = 1; k < out.list.size(); ++k)
    EXPECT_EQ(out.list[k].payload.t_ns - out.list[k - 1].payload.t_ns, s_to_ns(0.005)) << k;
}

TEST(AdcImuDecoder, CardRestartStartsTrackingAgain) {
  const AdcImuConfig config = matched();
  const RecordList a = encode(config, {}, 50);
  AdcImuDecoder d(config, test::test_calibration());
  ImuList out;
  feed(d, a.list, out);
  // The card restarts at counter 0 one second later.
  AdcImuEncoder enc(config, test::test_calibration());
  RecordList b;
  for (ImuSample s : test::motion(10, 200.0, kT0 + 1'000'000'000)) enc.push(s, b);
  enc.finish(b);
  feed(d, b.list, out);
  const auto c = counters(d);
  EXPECT_EQ(c.at("restarts"), 1u);
  EXPECT_EQ(c.at("scans"), 60u);
  EXPECT_NE(out.list[50].meta.flags & kStale, 0u);
  EXPECT_EQ(out.list[50].payload.t_ns, kT0 + 1'000'000'000);
}

TEST(AdcImuDecoder, ClockModelIsMinFilteredOverArrivalJitter) {
  AdcImuConfig config;
  AdcEncoderOptions o;
  o.read_latency_s = 1e-3;
  RecordList r = encode(config, o, 400);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(0.0, 2e-3);
  for (std::size_t k = 0; k < r.list.size(); ++k)
    if (k % 10 != 5) r.list[k].t_ns += s_to_ns(jitter(rng));  // every 10th read on time
  config.read_latency_s = 1e-3;
  AdcImuDecoder d(config, test::test_calibration());
  ImuList out;
  feed(d, r.list, out);
  ASSERT_EQ(out.list.size(), 400u);
  // After the first on-time read the offset is exact; leak: 200 ppm of 50 ms.
  for (std::size_t k = 5; k < out.list.size(); ++k)
    EXPECT_LE(std::llabs(out.list[k].payload.t_ns - (kT0 + s_to_ns(k / 200.0))), 10'000) << k;
}

TEST(AdcImuDecoder, DataReadyEdgesGiveTheScanTimes) {
  AdcImuConfig config;
  config.use_data_ready = true;
  AdcEncoderOptions o;
  o.read_latency_s = 1.2e-3;  // not told to the decoder: the edges carry the time
  RecordList r = encode(config, o, 50);
  AdcImuDecoder d(config, test::test_calibration());
  ImuList out;
  feed(d, r.list, out);
  ASSERT_EQ(out.list.size(), 50u);
  for (std::size_t k = 0; k < out.list.size(); ++k)
    EXPECT_EQ(out.list[k].payload.t_ns, kT0 + s_to_ns(k / 200.0)) << k;
  EXPECT_EQ(counters(d).at("edges"), 50u);
  EXPECT_EQ(counters(d).at("edges_unpaired"), 0u);
}

TEST(AdcImuDecoder, CountsAtTheRailsAreSaturated) {
  AdcImuConfig config;
  AdcImuEncoder enc(config, test::test_calibration());
  auto truth = test::motion(10, 200.0, kT0);
  truth[4].f_b_mps2(0) = 200.0;  // ~20 g: beyond the 10 V range
  RecordList r;
  for (const ImuSample& s : truth) enc.push(s, r);
  enc.finish(r);
  AdcImuDecoder d(config, test::test_calibration());
  ImuList out;
  feed(d, r.list, out);
  ASSERT_EQ(out.list.size(), 10u);
  for (const auto& s : out.list) {
    // Scan 4 reads the rail; scan 5 interpolates with it.
    const bool touched = s.meta.seq == 4 || s.meta.seq == 5;
    EXPECT_EQ((s.meta.flags & kSaturated) != 0, touched) << s.meta.seq;
  }
  EXPECT_EQ(counters(d).at("saturated"), 2u);
}

TEST(AdcImuDecoder, IncompleteCanScanIsCountedAndDropped) {
  AdcImuConfig config;
  AdcEncoderOptions o;
  o.transport = AdcEncoderOptions::Transport::Can;
  const RecordList r = encode(config, o, 12);
  std::vector<Record> kept;
  int data_frames = 0;
  for (const Record& rec : r.list) {
    const auto f = as_can(rec.view());
    ASSERT_TRUE(f);
    const bool data = (f->can_id & 0x7FF) < config.can_base_id + 6;
    const int k = data ? data_frames++ : -1;
    if (k == 6 * 5 + 3) continue;  // frame 3 of scan 5 lost
    kept.push_back(rec);
    if (k == 6 * 8 + 2) kept.push_back(rec);  // frame 2 of scan 8 twice
  }
  AdcImuDecoder d(config, test::test_calibration());
  ImuList out;
  feed(d, kept, out);
  const auto c = counters(d);
  EXPECT_EQ(c.at("incomplete_can_scans"), 1u);
  EXPECT_EQ(c.at("scans"), 11u);
  EXPECT_EQ(c.at("missed"), 1u);
  EXPECT_EQ(c.at("duplicate_can_frames"), 1u);
  EXPECT_EQ(d.device_check(), AdcImuDecoder::DeviceCheck::Match);
}

TEST(AdcImuDecoder, ForeignAndMalformedRecordsAreCountedNotFatal) {
  AdcImuConfig config;
  AdcImuDecoder d(config, test::test_calibration());
  ImuList out;
  std::vector<std::uint8_t> b;
  const std::uint8_t data[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  encode_can(0x7F0, data, 8, 0, b);
  d.feed({0, RecordKind::CanFrame, 1, b.data(), b.size()}, out);
  encode_can(config.can_base_id, data, 4, 0, b);
  d.feed({0, RecordKind::CanFrame, 2, b.data(), b.size()}, out);
  const std::uint16_t regs[5] = {1, 2, 3, 4, 5};
  encode_modbus(4, 1, 2, regs, 5, b);  // too short for the ring
  d.feed({0, RecordKind::ModbusRegisters, 3, b.data(), b.size()}, out);
  const std::uint8_t junk[3] = {9, 9, 9};
  d.feed({0, RecordKind::SerialBytes, 4, junk, 3}, out);
  d.feed({9, RecordKind::SerialBytes, 5, junk, 3}, out);  // another stream: not ours
  const auto c = counters(d);
  EXPECT_EQ(c.at("foreign_can_frames"), 1u);
  EXPECT_EQ(c.at("bad_records"), 3u);
  EXPECT_TRUE(out.list.empty());
}

TEST(AdcImuDecoder, AnotherDevicesSerialWarnsLoudly) {
  AdcImuConfig config;
  AdcEncoderOptions o;
  o.serial = 0xCAFEu;
  const RecordList r = encode(config, o, 10);
  AdcImuDecoder d(config, test::test_calibration());
  ImuList out;
  feed(d, r.list, out);
  EXPECT_EQ(d.device_check(), AdcImuDecoder::DeviceCheck::Mismatch);
  EXPECT_EQ(d.device_serial(), 0xCAFEu);
  EXPECT_NE(d.device_warning().find("51966"), std::string::npos) << d.device_warning();
  EXPECT_NE(d.device_warning().find("305419896"), std::string::npos) << d.device_warning();
  EXPECT_EQ(counters(d).at("device_id_mismatches"), 1u);
  EXPECT_EQ(out.list.size(), 10u);  // decoded anyway
}

TEST(AdcImuDecoder, StrictModeRefusesAnotherDeviceAndAnUnverifiedOne) {
  AdcImuConfig config;
  config.strict_device_id = true;
  AdcEncoderOptions o;
  o.serial = 0xCAFEu;
  RecordList r = encode(config, o, 10);
  AdcImuDecoder d(config, test::test_calibration());
  ImuList out;
  feed(d, r.list, out);
  EXPECT_TRUE(out.list.empty());
  EXPECT_EQ(counters(d).at("refused_scans"), 10u);
  EXPECT_NE(d.device_warning().find("refused"), std::string::npos);
  // The right device, but its serial block was not read: refused until it is.
  r = encode(config, {}, 10);
  AdcImuDecoder d2(config, test::test_calibration());
  feed(d2, {r.list.begin() + 1, r.list.end()}, out);
  EXPECT_TRUE(out.list.empty());
  EXPECT_EQ(counters(d2).at("refused_scans"), 10u);
  d2.feed(r.list.front().view(), out);
  EXPECT_EQ(d2.device_check(), AdcImuDecoder::DeviceCheck::Match);
}

TEST(AdcImuDecoder, NoAllocationPerSample) {
  AdcImuConfig config;
  config.use_data_ready = true;
  for (const auto transport : {AdcEncoderOptions::Transport::Modbus,
                               AdcEncoderOptions::Transport::Can}) {
    AdcEncoderOptions o;
    o.transport = transport;
    o.scans_per_read = 2;
    const RecordList r = encode(config, o, 200);
    AdcImuDecoder d(config, test::test_calibration());
    struct Count : SampleSink {
      void imu(const ImuReading&) override { ++n; }
      int n = 0;
    } out;
    test::start_counting_allocations();
    for (const Record& rec : r.list) d.feed(rec.view(), out);
    EXPECT_EQ(test::stop_counting_allocations(), 0);
    EXPECT_EQ(out.n, 200);
  }
}

}  // namespace
}  // namespace navd::drv
