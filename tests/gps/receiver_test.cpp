// What real receivers send (issue 11), one test per cause: sentences laid
// out as NMEA 0183 defines them and UBX frames as the u-blox M8 interface
// description defines them, each stream one that an earlier decoder got
// wrong.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "drivers/byte_order.h"
#include "drivers/gps/gps_decoder.h"
#include "drivers/gps/gps_encode.h"
#include "drivers/gps/gps_json.h"
#include "geodesy/wgs84.h"
#include "tests/gps/gps_test_util.h"

namespace navd::test {
namespace {

using namespace drv::gps;
using drv::put_le;

constexpr double kKnot = 1852.0 / 3600.0;

Bytes line(const std::string& body) {
  Bytes b;
  append_nmea(body.c_str(), b);
  return b;
}
std::string tod(int s) {  // whole seconds after 10:00:00
  char b[16];
  std::snprintf(b, sizeof b, "%02d%02d%02d.00", 10 + s / 3600, s / 60 % 60, s % 60);
  return b;
}
Bytes gga(int s, const char* sep = "47.600") {
  return line("GPGGA," + tod(s) + ",4807.0380,N,01131.0000,E,1,09,0.9,519.400,M," + sep + ",M,,");
}
Bytes rmc(int s, const char* date = "110626", const char* course = "90.00") {
  return line("GPRMC," + tod(s) + ",A,4807.0380,N,01131.0000,E,20.000," + course + "," + date +
              ",,,A");
}
Bytes gll(int s) { return line("GPGLL,4807.0380,N,01131.0000,E," + tod(s) + ",A,A"); }
Bytes vtg(double course_deg) {
  char b[80];
  std::snprintf(b, sizeof b, "GPVTG,%.2f,T,,M,20.000,N,37.040,K,A", course_deg);
  return line(b);
}
Bytes zda(int s) { return line("GPZDA," + tod(s) + ",11,06,2026,00,00"); }

std::int64_t utc_ns(int y, int mo, int d, int s) {
  return (days_from_civil(y, mo, d) * 86400 + 36000 + s) * kNsPerS;
}
std::int64_t unix_of(const GpsEpoch& e) { return gps_ns_to_unix_ns(e.gps_ns, e.leap_s); }

// --- cause 1: GLL, GNS, HNR-PVT, NAV-TIMEGPS, NAV-TIMEUTC ---------------------

TEST(Receiver, GllAndGnsAreParsed) {
  NmeaSentence s;
  Bytes b = line("GPGLL,4916.45,N,12311.12,W,225444,A");  // NMEA Revealed, GLL
  ASSERT_TRUE(parse_nmea(b.data(), b.size(), s));
  EXPECT_EQ(s.type, NmeaType::Gll);
  EXPECT_NEAR(s.lat_rad, deg(49 + 16.45 / 60), 1e-12);
  EXPECT_NEAR(s.lon_rad, deg(-(123 + 11.12 / 60)), 1e-12);
  EXPECT_EQ(s.tod_ms, (22 * 3600 + 54 * 60 + 44) * 1000);
  EXPECT_EQ(s.fix, GpsFix::Single);
  b = line("GNGNS,122310.2,3722.425671,N,12258.856215,W,DAN,14,0.9,1005.543,6.5,,");
  ASSERT_TRUE(parse_nmea(b.data(), b.size(), s));
  EXPECT_EQ(s.type, NmeaType::Gns);
  EXPECT_EQ(s.fix, GpsFix::Differential);  // the best of D, A, N
  EXPECT_EQ(s.num_sv, 14);
  EXPECT_DOUBLE_EQ(s.alt_msl_m, 1005.543);
  EXPECT_DOUBLE_EQ(s.geoid_sep_m, 6.5);
}

TEST(Receiver, GllOnlyReceiverGivesEpochs) {
  Bytes b;
  for (int s = 0; s < 3; ++s) b = cat({b, gll(s), vtg(45.0), zda(s)});
  const auto e = decode_all(b);
  ASSERT_EQ(e.size(), 3u);
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(unix_of(e[s]), utc_ns(2026, 6, 11, s));
    EXPECT_NEAR(e[s].lat_rad, deg(48 + 7.038 / 60), 1e-12);
    EXPECT_FALSE(e[s].h_m);  // GLL has no height
  }
}

// The VTG after an odd second's GLL is that second's course, not the even one's.
TEST(Receiver, VtgAfterGllAtOddSecondsBelongsToTheGllEpoch) {
  const Bytes b = cat({gga(0), rmc(0), vtg(90.0), gll(1), vtg(180.0), gga(2), rmc(2), vtg(90.0),
                       gll(3), vtg(180.0)});
  const auto e = decode_all(b);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_NEAR(e[0].v_ne_mps->y(), 20.0 * kKnot, 1e-9);  // east
  EXPECT_NEAR(e[1].v_ne_mps->x(), -20.0 * kKnot, 1e-9);  // south
  EXPECT_NEAR(e[2].v_ne_mps->y(), 20.0 * kKnot, 1e-9);
  EXPECT_EQ(unix_of(e[1]), utc_ns(2026, 6, 11, 1));
}

// UBX payloads, offsets of the u-blox M8 interface description.
struct Payload {
  Bytes b;
  explicit Payload(std::size_t n) : b(n, 0) {}
  template <class T>
  Payload& at(std::size_t off, T v) {
    Bytes tmp;
    put_le<T>(tmp, v);
    std::memcpy(b.data() + off, tmp.data(), sizeof(T));
    return *this;
  }
  Bytes frame(std::uint8_t cls, std::uint8_t id) const {
    Bytes out;
    append_ubx(cls, id, b.data(), b.size(), out);
    return out;
  }
};

// 2026-06-11 10:00:00 UTC + s: GPS week 2422, iTOW 381618 s + s with 18 leap seconds.
constexpr std::uint32_t kItow0 = 381618000;

Payload utc_fields(std::size_t n, std::size_t off, int s) {
  Payload p(n);
  p.at<std::uint16_t>(off, 2026);
  p.b[off + 2] = 6, p.b[off + 3] = 11, p.b[off + 4] = 10, p.b[off + 5] = 0;
  p.b[off + 6] = static_cast<std::uint8_t>(s);
  return p;
}

Bytes hnr_pvt(int s100) {  // at s100 hundredths of a second
  Payload p = utc_fields(72, 4, s100 / 100);
  p.at<std::uint32_t>(0, kItow0 + 10 * s100);
  p.b[11] = 0x07;
  p.at<std::int32_t>(12, s100 % 100 * 10000000);
  p.b[16] = 3, p.b[17] = 0x0D;  // 3-D, GPSfixOK, WKNSET, TOWSET
  p.at<std::int32_t>(20, 115166667).at<std::int32_t>(24, 481173000);
  p.at<std::int32_t>(28, 567000).at<std::int32_t>(32, 519400);
  p.at<std::int32_t>(36, 10000).at<std::int32_t>(44, 9000000);  // 10 m/s at 90 deg
  p.at<std::uint32_t>(52, 1414).at<std::uint32_t>(56, 2000).at<std::uint32_t>(60, 100);
  return p.frame(0x28, 0x00);
}

Bytes nav_pvt(int s) {
  GpsEpoch e;
  e.leap_s = 18;
  e.gps_ns = utc_to_gps_ns(days_from_civil(2026, 6, 11), (36000 + s) * 1000LL, 18);
  e.lat_rad = deg(48.1173);
  e.lon_rad = deg(11.5166667);
  e.h_m = 567.0;
  e.alt_msl_m = 519.4;
  e.v_ne_mps = Eigen::Vector2d(0.0, 10.0);
  e.v_d_mps = 0.0;
  e.fix = GpsFix::Single;
  Bytes b;
  encode_ubx_nav_pvt(e, b);
  return b;
}

TEST(Receiver, HnrPvtEpochsBetweenNavPvt) {
  Bytes b;
  for (int k = 0; k <= 10; ++k) {
    if (k % 5 == 0) b = cat({b, nav_pvt(k / 5)});
    b = cat({b, hnr_pvt(20 * k)});
  }
  const auto e = decode_all(b);
  ASSERT_EQ(e.size(), 11u);
  for (int k = 0; k <= 10; ++k) {
    EXPECT_EQ(e[k].gps_ns, gps_from_week_tow(2422, (kItow0 + 200LL * k) * 1000000));
    EXPECT_NEAR(e[k].v_ne_mps->y(), 10.0, 1e-6);
    EXPECT_EQ(e[k].v_d_mps.has_value(), k % 5 == 0);  // NAV-PVT's; HNR has no vertical
  }
}

Bytes nav_posllh(int s) {
  Payload p(28);
  p.at<std::uint32_t>(0, kItow0 + 1000 * s);
  p.at<std::int32_t>(4, 115166667).at<std::int32_t>(8, 481173000);
  p.at<std::int32_t>(12, 567000).at<std::int32_t>(16, 519400);
  return p.frame(0x01, 0x02);
}

// A timing receiver's leap-second count (17) is not the configured one (18):
// NAV-TIMEGPS gives the week and the leap seconds.
TEST(Receiver, NavTimegpsGivesTheWeekAndTheLeapSeconds) {
  Bytes b;
  for (int s = 0; s < 3; ++s) {
    Payload t(16);
    t.at<std::uint32_t>(0, kItow0 + 1000 * s).at<std::int16_t>(8, 2422);
    t.b[10] = 17, t.b[11] = 0x07;
    b = cat({b, nav_posllh(s), t.frame(0x01, 0x20)});
  }
  const auto e = decode_all(b);
  ASSERT_EQ(e.size(), 3u);
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(e[s].gps_ns, gps_from_week_tow(2422, (kItow0 + 1000LL * s) * 1000000));
    EXPECT_EQ(e[s].leap_s, 17);
  }
}

// NAV-TIMEUTC with validUTC: iTOW - UTC is the receiver's leap-second count.
TEST(Receiver, NavTimeutcGivesTheWeekAndTheLeapSeconds) {
  Bytes b;
  for (int s = 0; s < 3; ++s) {
    Payload t = utc_fields(20, 12, s - 1);  // UTC 1 s behind 18 leap seconds: 19
    t.at<std::uint32_t>(0, kItow0 + 1000 * s);
    t.b[19] = 0x07;
    b = cat({b, t.frame(0x01, 0x21), nav_posllh(s)});
  }
  const auto e = decode_all(b);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].gps_ns, gps_from_week_tow(2422, kItow0 * 1000000LL));
  EXPECT_EQ(e[0].leap_s, 19);
  EXPECT_EQ(unix_of(e[0]), utc_ns(2026, 6, 11, -1));
}

// --- cause 3: sentences after their epoch was handed on -----------------------

// 5 Hz GGA with a ZDA after every fifth, the capture starting at .2 s.
TEST(Receiver, ZdaAfterTheCyclesLastSentenceDatesTheEpochs) {
  Bytes b;
  for (int k = 1; k <= 10; ++k) {
    char t[16];
    std::snprintf(t, sizeof t, "1000%02d.%02d", k / 5, k % 5 * 20);
    b = cat({b, line(std::string("GPGGA,") + t + ",4807.0380,N,01131.0000,E,1,09,0.9,519.4,M,47.6,M,,")});
    if (k % 5 == 0) b = cat({b, line(std::string("GPZDA,") + t + ",11,06,2026,00,00")});
  }
  const auto e = decode_all(b);
  ASSERT_EQ(e.size(), 10u);
  for (int k = 1; k <= 10; ++k) {
    EXPECT_EQ(unix_of(e[k - 1]), utc_ns(2026, 6, 11, 0) + k * 200000000LL);
  }
}

// The RMC of each second comes after the next second's GGA.
TEST(Receiver, RmcAfterTheNextGgaStillGivesItsVelocity) {
  Bytes b = gga(0);
  for (int s = 1; s < 12; ++s) b = cat({b, gga(s), rmc(s - 1)});
  const auto e = decode_all(cat({b, rmc(11)}));
  ASSERT_EQ(e.size(), 12u);
  int with_velocity = 0;
  for (const GpsEpoch& x : e) with_velocity += x.v_ne_mps.has_value();
  // Only the first two, before the order was learned, lack it.
  EXPECT_EQ(with_velocity, 10);
  EXPECT_EQ(unix_of(e[11]), utc_ns(2026, 6, 11, 11));
}

// --- cause 4: epochs before the first date --------------------------------------

TEST(Receiver, EpochsBeforeTheFirstDateAreHeldAndDated) {
  const auto e = decode_all(cat({gga(0), gga(1), gga(2), gga(3), rmc(3), gga(4), rmc(4)}));
  ASSERT_EQ(e.size(), 5u);
  for (int s = 0; s < 5; ++s) EXPECT_EQ(unix_of(e[s]), utc_ns(2026, 6, 11, s));
}

TEST(Receiver, HeldEpochsAcrossMidnightAreDatedBackwards) {
  Bytes b = line("GPGGA,235959.00,4807.0380,N,01131.0000,E,1,09,0.9,519.4,M,47.6,M,,");
  b = cat({b, line("GPGGA,000000.00,4807.0380,N,01131.0000,E,1,09,0.9,519.4,M,47.6,M,,"),
           line("GPZDA,000000.00,01,01,2027,00,00")});
  const auto e = decode_all(b);
  ASSERT_EQ(e.size(), 2u);
  const std::int64_t jan1 = days_from_civil(2027, 1, 1) * 86400 * kNsPerS;
  EXPECT_EQ(unix_of(e[0]), jan1 - kNsPerS);
  EXPECT_EQ(unix_of(e[1]), jan1);
}

// --- cause 5: dates ---------------------------------------------------------------

// A 52-minute step back is a second stream, not midnight: its epochs wait
// for its own date.
TEST(Receiver, BackwardStepIsNoMidnightAndKeepsNoStaleDate) {
  const Bytes first = cat({gga(3120), zda(3120), gga(3121), zda(3121)});
  const auto e = decode_all(cat({first, gga(0), gga(1), rmc(1, "150626")}));
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(unix_of(e[1]), utc_ns(2026, 6, 11, 3121));
  EXPECT_EQ(unix_of(e[2]), utc_ns(2026, 6, 15, 0));
  EXPECT_EQ(unix_of(e[3]), utc_ns(2026, 6, 15, 1));
}

// --- cause 6: height ----------------------------------------------------------------

TEST(Receiver, EmptyGeoidSeparationLeavesTheEllipsoidalHeightUnknown) {
  const Bytes b = cat({gga(0, ""), rmc(0), gga(1, ""), rmc(1)});
  const auto e = decode_all(b);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_FALSE(e[0].h_m);
  EXPECT_DOUBLE_EQ(*e[0].alt_msl_m, 519.4);
  char json[kMaxTpvChars];
  const std::string j(json, format_tpv(e[0], json));
  EXPECT_NE(j.find("\"altHAE\":null,\"altMSL\":519.400"), std::string::npos) << j;
  // The decoder hands on no sample: it has no ellipsoidal height to fuse.
  GpsDecoder dec(GpsDecoderConfig{});
  struct Sink : drv::SampleSink {
    int n = 0;
    void gps(const drv::GpsReading&) override { ++n; }
  } sink;
  drv::RawRecord r;
  r.stream = 1;
  r.data = b.data();
  r.size = b.size();
  dec.feed(r, sink);
  std::map<std::string, std::uint64_t> c;
  dec.visit_counters([&](const char* n, std::uint64_t v) { c[n] = v; });
  EXPECT_EQ(sink.n, 0);
  EXPECT_EQ(c["epochs_no_height"], 2u);
}

// --- cause 7: speed without course -----------------------------------------------------

TEST(Receiver, RmcSpeedWithAnEmptyCourseIsKept) {
  const auto e = decode_all(cat({gga(0), rmc(0, "110626", ""), gga(1), rmc(1, "110626", "")}));
  ASSERT_EQ(e.size(), 2u);
  EXPECT_FALSE(e[0].v_ne_mps);
  ASSERT_TRUE(e[0].speed_mps);
  EXPECT_NEAR(*e[0].speed_mps, 20.0 * kKnot, 1e-9);
}

// --- cause 8: mixed streams ------------------------------------------------------------

TEST(Receiver, UbxToNmeaSwitchKeepsTheNmeaEpochs) {
  const Bytes b = cat({nav_pvt(0), nav_pvt(1), gga(2), rmc(2), gga(3), rmc(3), gga(4), rmc(4)});
  const auto e = decode_all(b);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[1].protocol, GpsProtocol::Ubx);
  // The NMEA epoch one step after the last NAV-PVT could be its copy; later ones are not.
  EXPECT_EQ(e[2].protocol, GpsProtocol::Nmea);
  EXPECT_EQ(unix_of(e[2]), utc_ns(2026, 6, 11, 3));
  EXPECT_EQ(unix_of(e[3]), utc_ns(2026, 6, 11, 4));
}

// The switch comes before second 1's ZDA: its epoch is still open.
TEST(Receiver, NmeaToUbxSwitchKeepsTheOpenNmeaEpoch) {
  const auto e = decode_all(cat({gga(0), rmc(0), zda(0), gga(1), rmc(1), nav_pvt(5), nav_pvt(6)}));
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[1].protocol, GpsProtocol::Nmea);
  EXPECT_EQ(unix_of(e[1]), utc_ns(2026, 6, 11, 1));
}

Bytes nav_sol(int s) {
  Payload p(52);
  p.at<std::uint32_t>(0, kItow0 + 1000 * s).at<std::int16_t>(8, 2422);
  p.b[10] = 3, p.b[11] = 0x0D;
  const Eigen::Vector3d r = earth::geodetic_to_ecef({deg(48.1173), deg(11.5166667), 567.0});
  for (int i = 0; i < 3; ++i) p.at<std::int32_t>(12 + 4 * i, static_cast<std::int32_t>(r[i] * 100));
  return p.frame(0x01, 0x06);
}

TEST(Receiver, NavSolAndNavPvtOfOneItowAreOneEpoch) {
  Bytes b;
  for (int s = 0; s < 4; ++s) b = cat({b, nav_sol(s), nav_pvt(s)});
  const auto e = decode_all(b);
  ASSERT_EQ(e.size(), 4u);
  for (int s = 0; s < 4; ++s) {
    EXPECT_EQ(e[s].gps_ns, gps_from_week_tow(2422, (kItow0 + 1000LL * s) * 1000000));
    EXPECT_DOUBLE_EQ(*e[s].alt_msl_m, 519.4);  // NAV-PVT's fields win
  }
}

// --- cause 9: fix classes ------------------------------------------------------------------

TEST(Receiver, FixClassesAreNamedNotNone) {
  NmeaSentence s;
  const std::pair<int, GpsFix> gga_classes[] = {
      {6, GpsFix::DeadReckoning}, {7, GpsFix::Manual}, {8, GpsFix::Simulator}};
  for (const auto& [q, f] : gga_classes) {
    const Bytes b = line("GPGGA,100000.00,4807.0380,N,01131.0000,E," + std::to_string(q) +
                         ",09,0.9,519.4,M,47.6,M,,");
    ASSERT_TRUE(parse_nmea(b.data(), b.size(), s));
    EXPECT_EQ(s.fix, f);
  }
  EXPECT_STREQ(fix_name(GpsFix::Simulator), "simulator");
  EXPECT_STREQ(fix_name(GpsFix::Unverified), "unverified");
  EXPECT_LT(fix_rank(GpsFix::TimeOnly), fix_rank(GpsFix::DeadReckoning));
  EXPECT_LT(fix_rank(GpsFix::Simulator), fix_rank(GpsFix::Single));
}

// min_fix decides on the named class: simulator passes min_fix = simulator,
// dead reckoning does not.
TEST(Receiver, MinFixDecidesOnTheNamedClass) {
  GpsDecoderConfig c;
  c.min_fix = GpsFix::Simulator;
  GpsDecoder dec(c);
  struct Sink : drv::SampleSink {
    std::vector<GpsFix> fixes;
    void gps(const drv::GpsReading& r) override { fixes.push_back(r.payload.fix); }
  } sink;
  Bytes b;
  for (int s = 0; s < 3; ++s) {
    const int q = s == 1 ? 6 : 8;
    b = cat({b, line("GPGGA," + tod(s) + ",4807.0380,N,01131.0000,E," + std::to_string(q) +
                     ",09,0.9,519.4,M,47.6,M,,"),
             zda(s)});
  }
  drv::RawRecord r;
  r.stream = 1;
  r.data = b.data();
  r.size = b.size();
  dec.feed(r, sink);
  EXPECT_EQ(sink.fixes, (std::vector<GpsFix>{GpsFix::Simulator, GpsFix::Simulator}));
}

// --- navtool decode's JSON numbers ---------------------------------------------------------

TEST(Receiver, TpvNumbersAreWhatPrintfWrites) {
  GpsEpoch e = reference_epoch();
  for (double v : {0.0, -0.0, -0.0004, 1.2345678901, -123.4565, 99999.9995, 1e-9, 12345678.9}) {
    e.lat_rad = deg(v);
    e.h_m = v;
    char json[kMaxTpvChars], want[64];
    const std::string j(json, format_tpv(e, json));
    std::snprintf(want, sizeof want, "\"altHAE\":%.3f,", v);
    EXPECT_NE(j.find(want), std::string::npos) << j << " / " << want;
    std::snprintf(want, sizeof want, "\"lat\":%.9f,", e.lat_rad * 180.0 / M_PI);
    EXPECT_NE(j.find(want), std::string::npos) << j << " / " << want;
  }
}

}  // namespace
}  // namespace navd::test
