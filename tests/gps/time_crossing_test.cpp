// GPS time events inside a drive, through the GpsDecoder (bytes in, readings
// at their times of validity on the monotonic clock out): a GPS week
// rollover (TOW 604799.9 -> 0.0 with week + 1) in UBX NAV-PVT and NovAtel
// BESTXYZB, a UTC day (and year) rollover in NMEA, and a leap second
// inserted at UTC 23:59:60 in NMEA and in UBX. For each, a 10 Hz stream
// arriving 40..50 ms after its epochs: every epoch becomes a reading, the
// times of validity are strictly increasing and continuous (each exactly
// 100 ms after the previous, at a constant offset from the true instant),
// the receiver's GPS time is the true one, and the leap-second change is
// counted (leap_second_changes).
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <string>

#include "drivers/gps/gps_decoder.h"
#include "drivers/gps/gps_encode.h"
#include "tests/gps/gps_test_util.h"

namespace navd::test {
namespace {

using namespace drv;
using namespace drv::gps;

constexpr std::int64_t kMono0 = 7'000'000'000'000LL;
constexpr std::int64_t kStep_ns = 100'000'000;
constexpr int kEpochs = 60;

struct Readings : SampleSink {
  std::vector<GpsReading> v;
  void gps(const GpsReading& r) override { v.push_back(r); }
};

// One epoch's bytes with the true GPS time of its instant.
struct Sent {
  std::int64_t gps_ns = 0;
  Bytes bytes;
};

// Feeds each epoch's bytes at its instant (kMono0 + its GPS time since the
// first) plus 40..50 ms; returns the readings.
Readings decode(const std::vector<Sent>& stream, GpsProtocol p, std::uint64_t* leap_changes = nullptr) {
  GpsDecoderConfig c;
  c.protocol = p;
  c.leap_seconds = 18;
  GpsDecoder dec(c);
  Readings out;
  for (std::size_t k = 0; k < stream.size(); ++k) {
    RawRecord r;
    r.stream = 1;
    r.kind = RecordKind::SerialBytes;
    r.t_ns = kMono0 + (stream[k].gps_ns - stream[0].gps_ns) + 40'000'000 + static_cast<std::int64_t>(k % 3) * 5'000'000;
    r.data = stream[k].bytes.data();
    r.size = stream[k].bytes.size();
    dec.feed(r, out);
  }
  std::map<std::string, std::uint64_t> counters;
  dec.visit_counters([&](const char* name, std::uint64_t v) { counters[name] = v; });
  EXPECT_EQ(counters["epochs_no_time"], 0u);
  EXPECT_EQ(counters["late_messages"], 0u);
  if (leap_changes) *leap_changes = counters.count("leap_second_changes") ? counters["leap_second_changes"] : 99;
  return out;
}

// Every epoch a reading, at the true GPS time, with times of validity
// strictly increasing and continuous.
void expect_continuous(const std::vector<Sent>& stream, const Readings& out) {
  ASSERT_EQ(out.v.size(), stream.size()) << "no fix lost";
  const std::int64_t offset = out.v[0].meta.t_valid_ns - kMono0;
  for (std::size_t k = 0; k < out.v.size(); ++k) {
    const GpsSample& s = out.v[k].payload;
    EXPECT_TRUE(s.has_gps_time) << k;
    EXPECT_EQ(s.gps_time_ns, stream[k].gps_ns) << "epoch " << k;
    EXPECT_EQ(out.v[k].meta.t_valid_ns - (kMono0 + stream[k].gps_ns - stream[0].gps_ns), offset) << "epoch " << k;
    if (k > 0) {
      EXPECT_EQ(s.t_ns - out.v[k - 1].payload.t_ns, kStep_ns) << "epoch " << k;
    }
  }
}

GpsEpoch epoch_at(std::int64_t gps_ns, int leap_s) {
  GpsEpoch e = reference_epoch();
  e.gps_ns = gps_ns;
  e.leap_s = leap_s;
  return e;
}

// GPS ns of week `week`, time of week tow_s.
std::int64_t week_tow(int week, double tow_s) {
  return gps_from_week_tow(week, static_cast<std::int64_t>(tow_s * 1e9 + 0.5));
}

std::vector<Sent> week_rollover(GpsProtocol p) {
  std::vector<Sent> s;
  for (int k = 0; k < kEpochs; ++k) {
    Sent x;
    x.gps_ns = week_tow(2450, 604797.0) + k * kStep_ns;  // rolls over at k = 30
    encode_epoch(p, epoch_at(x.gps_ns, 18), x.bytes);
    s.push_back(x);
  }
  return s;
}

TEST(GpsTimeCrossing, UbxWeekRolloverKeepsTimesContinuous) {
  const std::vector<Sent> s = week_rollover(GpsProtocol::Ubx);
  ASSERT_EQ(gps_week(s[29].gps_ns) + 1, gps_week(s[30].gps_ns));
  ASSERT_EQ(gps_tow_ns(s[30].gps_ns), 0);
  std::uint64_t changes = 0;
  expect_continuous(s, decode(s, GpsProtocol::Ubx, &changes));
  EXPECT_EQ(changes, 0u);
}

TEST(GpsTimeCrossing, NovatelWeekRolloverKeepsTimesContinuous) {
  const std::vector<Sent> s = week_rollover(GpsProtocol::Novatel);
  expect_continuous(s, decode(s, GpsProtocol::Novatel));
}

// 2026-12-31 23:59:57.0 UTC to 2027-01-01 00:00:02.9: the time of day wraps,
// the date (RMC, ZDA) changes, and so does the year.
TEST(GpsTimeCrossing, NmeaDayAndYearRolloverKeepsTimesContinuous) {
  std::vector<Sent> s;
  const std::int64_t start = utc_to_gps_ns(days_from_civil(2026, 12, 31), (23 * 3600 + 59 * 60 + 57) * 1000LL, 18);
  for (int k = 0; k < kEpochs; ++k) {
    Sent x;
    x.gps_ns = start + k * kStep_ns;
    encode_nmea(epoch_at(x.gps_ns, 18), x.bytes);
    s.push_back(x);
  }
  std::uint64_t changes = 0;
  expect_continuous(s, decode(s, GpsProtocol::Nmea, &changes));
  EXPECT_EQ(changes, 0u);
}

// Each "$body*hh" sentence of `b` with `from` replaced by `to` in its body,
// its checksum made again.
Bytes relabel(const Bytes& b, const std::string& from, const std::string& to) {
  const std::string text(b.begin(), b.end());
  Bytes out;
  for (std::size_t p = 0; (p = text.find('$', p)) != std::string::npos;) {
    const std::size_t star = text.find('*', p);
    std::string body = text.substr(p + 1, star - p - 1);
    if (const std::size_t at = body.find(from); at != std::string::npos) body.replace(at, from.size(), to);
    append_nmea(body.c_str(), out);
    p = star;
  }
  return out;
}

// The leap second at the end of 2026-12-31 (a made-up one: GPS - UTC 18 s
// before, 19 s after): 23:59:58.0 to 23:59:59.9, the ten epochs of
// 23:59:60.x, then 00:00:00.0 on. The true GPS time runs on evenly.
constexpr int kLeapFirst = 20, kLeapEnd = 30;  // the epochs of second 60

// The stream: `encode` writes an epoch; `to_second_60` turns one of second
// 60, encoded at the count after the leap (so reading 23:59:59), into what
// the receiver sends.
std::vector<Sent> leap_stream(void (*encode)(const GpsEpoch&, Bytes&), Bytes (*to_second_60)(const Bytes&)) {
  const std::int64_t start = utc_to_gps_ns(days_from_civil(2026, 12, 31), (23 * 3600 + 59 * 60 + 58) * 1000LL, 18);
  std::vector<Sent> s;
  for (int k = 0; k < kEpochs; ++k) {
    Sent x;
    x.gps_ns = start + k * kStep_ns;
    encode(epoch_at(x.gps_ns, k < kLeapFirst ? 18 : 19), x.bytes);
    if (k >= kLeapFirst && k < kLeapEnd) x.bytes = to_second_60(x.bytes);
    s.push_back(x);
  }
  return s;
}

// Decoded: continuous, the change counted once, each fix with its count.
void expect_leap_second(const std::vector<Sent>& s, GpsProtocol p) {
  std::uint64_t changes = 0;
  const Readings out = decode(s, p, &changes);
  expect_continuous(s, out);
  EXPECT_EQ(changes, 1u);
  ASSERT_EQ(out.v.size(), static_cast<std::size_t>(kEpochs));
  EXPECT_EQ(out.v[kLeapEnd - 1].payload.leap_s, 18);
  EXPECT_EQ(out.v[kLeapEnd].payload.leap_s, 19);
}

void encode_nmea_all(const GpsEpoch& e, Bytes& out) { encode_nmea(e, out); }

TEST(GpsTimeCrossing, NmeaLeapSecondAt235960KeepsTimesContinuousAndIsCounted) {
  const std::vector<Sent> s = leap_stream(encode_nmea_all, [](const Bytes& b) { return relabel(b, "235959.", "235960."); });
  ASSERT_NE(std::string(s[kLeapFirst].bytes.begin(), s[kLeapFirst].bytes.end()).find("235960.00,"),
            std::string::npos);
  expect_leap_second(s, GpsProtocol::Nmea);
}

// NAV-PVT's UTC fields read 23:59:60 during the leap second; iTOW runs on.
TEST(GpsTimeCrossing, UbxLeapSecondAt235960KeepsTimesContinuousAndIsCounted) {
  const std::vector<Sent> s = leap_stream(encode_ubx_nav_pvt, [](const Bytes& b) {
    Bytes payload(b.begin() + 6, b.end() - 2), out;
    payload[10] = 60;  // sec (59 as encoded)
    append_ubx(0x01, 0x07, payload.data(), payload.size(), out);
    return out;
  });
  ASSERT_EQ(s[kLeapFirst].bytes[6 + 10], 60);
  ASSERT_EQ(s[kLeapFirst - 1].bytes[6 + 10], 59);
  expect_leap_second(s, GpsProtocol::Ubx);
}

}  // namespace
}  // namespace navd::test
