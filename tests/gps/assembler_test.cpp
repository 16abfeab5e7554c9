// The epoch assembler: which sentences make an epoch and when it is handed
// on (the learned cycle ender), dates carried over midnight, leap seconds
// from the receiver, NMEA beside binary, and NAV-SOL + NAV-POSLLH merging.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "drivers/gps/gps_encode.h"
#include "geodesy/wgs84.h"
#include "tests/gps/gps_test_util.h"

namespace navd::test {
namespace {

using namespace drv::gps;

Bytes sentence(const char* fmt, const char* tod) {
  char body[200];
  std::snprintf(body, sizeof body, fmt, tod);
  Bytes b;
  append_nmea(body, b);
  return b;
}
Bytes gga(const char* tod) {
  return sentence("GPGGA,%s,4807.0380000,N,01131.0000000,E,4,12,0.8,545.400,M,46.900,M,,", tod);
}
Bytes rmc(const char* tod) {
  return sentence("GPRMC,%s,A,4807.0380000,N,01131.0000000,E,10.000,90.000,131226,,,R", tod);
}
Bytes gst(const char* tod) { return sentence("GPGST,%s,,0.02,0.01,0.0,0.020,0.010,0.030", tod); }
Bytes vtg() {
  Bytes b;
  append_nmea("GPVTG,90.000,T,,M,10.000,N,18.520,K,R", b);
  return b;
}

// Feeds packets one at a time; returns how many epochs each one completed.
std::vector<std::size_t> epochs_after_each(GpsEpochDecoder& d, const std::vector<Bytes>& packets,
                                           Epochs& out) {
  std::vector<std::size_t> v;
  for (const Bytes& p : packets) {
    const std::size_t before = out.v.size();
    d.feed(p.data(), p.size(), 0, out);
    v.push_back(out.v.size() - before);
  }
  return v;
}

TEST(Assembler, LearnsTheCycleEnderAndThenHandsOnWithoutDelay) {
  GpsEpochDecoder d(GpsProtocol::Nmea, 18);
  Epochs out;
  const auto n = epochs_after_each(
      d, {gga("120000.00"), rmc("120000.00"), vtg(), gst("120000.00"),
          gga("120000.10"), rmc("120000.10"), vtg(), gst("120000.10"),
          gga("120000.20"), rmc("120000.20"), vtg(), gst("120000.20")},
      out);
  // First cycle: closed by the next time; from then on by GST, the learned ender.
  EXPECT_EQ(n, (std::vector<std::size_t>{0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1}));
  ASSERT_EQ(out.v.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const GpsEpoch& e = out.v[i];
    EXPECT_EQ(gps_ns_to_unix_ns(e.gps_ns, 18),
              (days_from_civil(2026, 12, 13) * 86400 + 12 * 3600) * kNsPerS + i * 100000000LL);
    EXPECT_EQ(e.fix, GpsFix::RtkFixed);
    EXPECT_DOUBLE_EQ(*e.h_m, 545.4 + 46.9);
    EXPECT_NEAR(e.v_ne_mps->y(), 10.0 * 1852.0 / 3600.0, 1e-9);  // east
    EXPECT_NEAR(e.v_ne_mps->x(), 0.0, 1e-9);
    EXPECT_FALSE(e.v_d_mps);
    EXPECT_DOUBLE_EQ(e.sigma_r_n_m->z(), 0.030);
    EXPECT_EQ(*e.num_sv, 12);
  }
  EXPECT_EQ(d.assembler_counters().epochs, 3u);
}

Bytes zda(const char* tod) { return sentence("GPZDA,%s,13,12,2026,00,00", tod); }

TEST(Assembler, RelearnsWhenTheCycleChanges) {
  GpsEpochDecoder d(GpsProtocol::Nmea, 18);
  Epochs out;
  // ZDA + GGA, then GGA alone, then the receiver adds RMC after the GGA.
  const auto n = epochs_after_each(
      d, {zda("120000.00"), gga("120000.00"), gga("120001.00"), gga("120002.00"),
          rmc("120002.00"), gga("120003.00"), rmc("120003.00"), gga("120004.00"),
          rmc("120004.00")},
      out);
  // GGA t1 closes t0 and learns {ZDA, GGA}. t1 lacks a ZDA and waits as the
  // previous epoch; GGA t3 closes it, two tags on, and learns {GGA}: t2 and
  // t3 are then complete. RMC t3 comes after t3 was handed on (late, counted)
  // and joins the cycle: t4 ends at its RMC.
  EXPECT_EQ(n, (std::vector<std::size_t>{0, 0, 1, 0, 0, 3, 0, 0, 1}));
  EXPECT_EQ(d.assembler_counters().late, 1u);
  ASSERT_EQ(out.v.size(), 5u);
  EXPECT_TRUE(out.v[2].v_ne_mps);   // t2 waited for its RMC
  EXPECT_FALSE(out.v[3].v_ne_mps);  // t3's came late
  EXPECT_TRUE(out.v[4].v_ne_mps);
}

TEST(Assembler, DateCarriedAcrossMidnight) {
  Bytes b;
  append_nmea("GPZDA,235959.90,31,12,2026,00,00", b);
  for (const Bytes& p : {gga("235959.90"), gga("000000.00"), gga("000000.10")}) {
    b.insert(b.end(), p.begin(), p.end());
  }
  const auto e = decode_all(b, GpsProtocol::Nmea);
  ASSERT_EQ(e.size(), 3u);
  const std::int64_t jan1 = days_from_civil(2027, 1, 1) * 86400 * kNsPerS;
  EXPECT_EQ(gps_ns_to_unix_ns(e[0].gps_ns, 18), jan1 - 100000000);
  EXPECT_EQ(gps_ns_to_unix_ns(e[1].gps_ns, 18), jan1);
  EXPECT_EQ(gps_ns_to_unix_ns(e[2].gps_ns, 18), jan1 + 100000000);
}

TEST(Assembler, NoDateOrNoPositionIsCountedNotHandedOn) {
  GpsEpochDecoder d(GpsProtocol::Nmea, 18);
  Epochs out;
  Bytes b = cat({gga("120000.00"), gga("120001.00")});
  append_nmea("GPGGA,120002.00,,,,,0,00,99.99,,,,,,", b);
  d.feed(b.data(), b.size(), 0, out);
  d.finish(0, out);
  EXPECT_TRUE(out.v.empty());
  EXPECT_EQ(d.assembler_counters().no_time, 2u);
  EXPECT_EQ(d.assembler_counters().no_position, 1u);
}

TEST(Assembler, AutoModeDropsNmeaBesideBinary) {
  GpsEpoch e = reference_epoch();
  Bytes b;
  for (int i = 0; i < 5; ++i) {
    encode_nmea(e, b);
    encode_ubx_nav_pvt(e, b);
    e.gps_ns += 100000000;
  }
  const auto autom = decode_all(b, GpsProtocol::Auto);
  // The first NMEA cycle is still open when the first NAV-PVT comes: dropped.
  ASSERT_EQ(autom.size(), 5u);
  for (const GpsEpoch& x : autom) EXPECT_EQ(x.protocol, GpsProtocol::Ubx);
  const auto nmea = decode_all(b, GpsProtocol::Nmea);
  ASSERT_EQ(nmea.size(), 5u);
  for (const GpsEpoch& x : nmea) EXPECT_EQ(x.protocol, GpsProtocol::Nmea);
}

TEST(Assembler, LeapSecondsFromNavPvt) {
  GpsEpoch e = reference_epoch();
  e.leap_s = 17;  // what the receiver says; the config says 18
  Bytes b;
  encode_ubx_nav_pvt(e, b);
  GpsEpochDecoder d(GpsProtocol::Auto, 18);
  Epochs out;
  d.feed(b.data(), b.size(), 0, out);
  ASSERT_EQ(out.v.size(), 1u);
  EXPECT_EQ(out.v[0].gps_ns, e.gps_ns);
  EXPECT_EQ(out.v[0].leap_s, 17);
  EXPECT_EQ(d.assembler_counters().epochs, 1u);
}

Bytes nav(std::uint8_t id, Bytes payload) {
  Bytes b;
  append_ubx(0x01, id, payload.data(), payload.size(), b);
  return b;
}
Bytes sol(std::uint32_t itow_ms) {
  Bytes p(52, 0);
  std::memcpy(p.data(), &itow_ms, 4);
  const std::int16_t week = 2400;
  std::memcpy(p.data() + 8, &week, 2);
  p[10] = 3, p[11] = 0x0D;
  const Eigen::Vector3d r = earth::geodetic_to_ecef({deg(45.0), deg(7.0), 300.0});
  const Eigen::Vector3d v = earth::C_n_e(deg(45.0), deg(7.0)) * Eigen::Vector3d(1.0, 2.0, -0.5);
  for (int i = 0; i < 3; ++i) {
    const std::int32_t cm = static_cast<std::int32_t>(std::lround(r[i] * 100));
    const std::int32_t cmps = static_cast<std::int32_t>(std::lround(v[i] * 100));
    std::memcpy(p.data() + 12 + 4 * i, &cm, 4);
    std::memcpy(p.data() + 28 + 4 * i, &cmps, 4);
  }
  p[47] = 8;
  return nav(0x06, p);
}
Bytes posllh(std::uint32_t itow_ms) {
  Bytes p(28, 0);
  std::memcpy(p.data(), &itow_ms, 4);
  const std::int32_t lon = 70000000, lat = 450000000, h = 300000, msl = 250000, hacc = 1414,
                     vacc = 2000;
  std::memcpy(p.data() + 4, &lon, 4);
  std::memcpy(p.data() + 8, &lat, 4);
  std::memcpy(p.data() + 12, &h, 4);
  std::memcpy(p.data() + 16, &msl, 4);
  std::memcpy(p.data() + 20, &hacc, 4);
  std::memcpy(p.data() + 24, &vacc, 4);
  return nav(0x02, p);
}

TEST(Assembler, NavSolAndPosllhMergeByItow) {
  GpsEpochDecoder d(GpsProtocol::Ubx, 18);
  Epochs out;
  const auto n = epochs_after_each(
      d, {sol(1000), posllh(1000), sol(1200), posllh(1200), sol(1400), posllh(1400)}, out);
  EXPECT_EQ(n, (std::vector<std::size_t>{0, 0, 1, 1, 0, 1}));
  ASSERT_EQ(out.v.size(), 3u);
  const GpsEpoch& e = out.v[1];
  EXPECT_EQ(e.gps_ns, gps_from_week_tow(2400, 1200 * 1000000LL));
  EXPECT_NEAR(e.lat_rad, deg(45.0), 1e-12);
  EXPECT_DOUBLE_EQ(*e.alt_msl_m, 250.0);
  EXPECT_NEAR(e.v_ne_mps->x(), 1.0, 0.01);
  EXPECT_NEAR(*e.v_d_mps, -0.5, 0.01);
  EXPECT_NEAR(e.sigma_r_n_m->x(), 1.0, 1e-3);  // hAcc / sqrt(2)
  EXPECT_DOUBLE_EQ(e.sigma_r_n_m->z(), 2.0);
  EXPECT_EQ(e.fix, GpsFix::Single);
}

// A NAV-PVT whose valid date is beyond what GPS time holds as int64 ns
// (found by fuzzing: signed overflow) gives no time, not a wrapped one.
TEST(Assembler, NavPvtDateOutsideTheGpsEraHasNoTime) {
  Bytes pvt;
  encode_ubx_nav_pvt(reference_epoch(), pvt);
  Bytes payload(pvt.begin() + 6, pvt.end() - 2);
  payload[4] = payload[5] = 0xFF;  // year 65535
  Bytes b;
  append_ubx(kUbxClassNav, kUbxNavPvt, payload.data(), payload.size(), b);
  GpsEpochDecoder d(GpsProtocol::Ubx, 18);
  Epochs out;
  d.feed(b.data(), b.size(), 0, out);
  d.finish(0, out);
  EXPECT_TRUE(out.v.empty());
  EXPECT_EQ(d.assembler_counters().no_time, 1u);
}

TEST(Assembler, PosllhWithoutAnyWeekIsCounted) {
  GpsEpochDecoder d(GpsProtocol::Ubx, 18);
  Epochs out;
  const Bytes b = cat({posllh(1000), posllh(1200)});
  d.feed(b.data(), b.size(), 0, out);
  d.finish(0, out);
  EXPECT_TRUE(out.v.empty());
  EXPECT_EQ(d.assembler_counters().no_time, 2u);
}

}  // namespace
}  // namespace navd::test
