// The protocol parsers on sentences and packets built field by field from
// the protocol descriptions (not by this project's encoders): talkers,
// empty and malformed fields, and the UBX/NovAtel field offsets.
#include <gtest/gtest.h>

#include <cstring>

#include "drivers/byte_order.h"
#include "drivers/gps/gps_encode.h"
#include "drivers/gps/nmea_parse.h"
#include "drivers/gps/novatel_parse.h"
#include "drivers/gps/ubx_parse.h"
#include "tests/gps/gps_test_util.h"

namespace navd::test {
namespace {

using namespace drv::gps;
using drv::put_le;

bool parse(const char* body, NmeaSentence& s) {
  Bytes b;
  append_nmea(body, b);
  return parse_nmea(b.data(), b.size(), s);
}

TEST(NmeaParser, AnyTalker) {
  for (const char* talker : {"GN", "GL", "GA"}) {
    std::string body =
        std::string(talker) + "GGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3";
    body += ",M,,";
    NmeaSentence s;
    ASSERT_TRUE(parse(body.c_str(), s)) << body;
    EXPECT_EQ(s.type, NmeaType::Gga);
    EXPECT_EQ(std::string(s.talker), talker);
    EXPECT_NEAR(s.lon_rad, -deg(121 + 18.85961 / 60), 1e-13);
  }
}

TEST(NmeaParser, NoFixGgaHasNoPosition) {
  NmeaSentence s;
  ASSERT_TRUE(parse("GPGGA,123519.00,,,,,0,00,99.99,,,,,,", s));
  EXPECT_FALSE(s.has_position);
  EXPECT_EQ(s.fix, GpsFix::None);
  EXPECT_FALSE(s.has_alt);
}

TEST(NmeaParser, MalformedFieldsAreRejected) {
  NmeaSentence s;
  EXPECT_FALSE(parse("GPGGA,123519,48x7.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", s));
  EXPECT_FALSE(parse("GPGGA,123519,4867.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", s));
  EXPECT_FALSE(parse("GPGGA,123519,4807.038,X,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", s));
  EXPECT_FALSE(parse("GPGGA,126519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", s));
  EXPECT_FALSE(parse("GPGGA,123519,4807.038,N,01131.000,E,,08,0.9,545.4,M,46.9,M,,", s));
  EXPECT_FALSE(parse("GPZDA,201530.00,04,13,2002,00,00", s));
  // Years GPS time cannot hold as int64 ns (found by fuzzing: signed overflow).
  EXPECT_FALSE(parse("GPZDA,201530.00,04,12,2000007,00,00", s));
  EXPECT_FALSE(parse("GPZDA,201530.00,04,12,1979,00,00", s));
  EXPECT_FALSE(parse("PUBX,00,123519.00", s));  // proprietary
  EXPECT_FALSE(parse("GPGSV,3,1,11,03,03,111,00", s));  // not one of the six
}

TEST(NmeaParser, RmcVoidHasNoFixAndNoVelocity) {
  NmeaSentence s;
  ASSERT_TRUE(parse("GPRMC,123519,V,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W", s));
  EXPECT_EQ(s.fix, GpsFix::None);
  EXPECT_FALSE(s.has_velocity);
  ASSERT_TRUE(parse("GPRMC,123519,A,4807.038,S,01131.000,W,022.4,084.4,230394,003.1,W,D", s));
  EXPECT_EQ(s.fix, GpsFix::Differential);
  EXPECT_LT(s.lat_rad, 0.0);
  EXPECT_LT(s.lon_rad, 0.0);
}

TEST(NmeaParser, VtgOldFormatAndInvalidMode) {
  NmeaSentence s;
  ASSERT_TRUE(parse("GPVTG,054.7,034.4,005.5,010.2", s));  // NMEA 2.0, no unit letters
  EXPECT_TRUE(s.has_velocity);
  EXPECT_NEAR(s.speed_mps, 5.5 * 1852.0 / 3600.0, 1e-12);
  ASSERT_TRUE(parse("GPVTG,054.7,T,034.4,M,005.5,N,010.2,K,N", s));
  EXPECT_FALSE(s.has_velocity);
}

TEST(NmeaParser, TimeOfDayFractions) {
  NmeaSentence s;
  ASSERT_TRUE(parse("GPGST,235959.95,,1.0,1.0,0.0,1.1,1.2,1.3", s));
  EXPECT_EQ(s.tod_ms, 86399950);
  ASSERT_TRUE(parse("GPGST,000000.1234,,1.0,1.0,0.0,1.1,1.2,1.3", s));
  EXPECT_EQ(s.tod_ms, 123);
}

// UBX payloads written at the offsets of the u-blox M8 description's tables.
template <class T>
void at(Bytes& p, std::size_t off, T v) {
  std::memcpy(p.data() + off, &v, sizeof v);
}
Bytes ubx(std::uint8_t id, const Bytes& payload) {
  Bytes b;
  append_ubx(kUbxClassNav, id, payload.data(), payload.size(), b);
  return b;
}

TEST(UbxParser, NavPvtFields) {
  Bytes p(92, 0);
  at<std::uint32_t>(p, 0, 302418000);
  at<std::uint16_t>(p, 4, 2026);
  p[6] = 12, p[7] = 13, p[8] = 10, p[9] = 0, p[10] = 0, p[11] = 0x07;
  at<std::int32_t>(p, 16, -250000);
  p[20] = 3, p[21] = 0x01 | 0x02 | (2 << 6), p[23] = 17;
  at<std::int32_t>(p, 24, -1140383000);
  at<std::int32_t>(p, 28, 511163600);
  at<std::int32_t>(p, 32, 1063817);
  at<std::int32_t>(p, 36, 1080817);
  at<std::uint32_t>(p, 40, 14);
  at<std::uint32_t>(p, 44, 22);
  at<std::int32_t>(p, 48, 1234);
  at<std::int32_t>(p, 52, -2345);
  at<std::int32_t>(p, 56, 345);
  at<std::uint32_t>(p, 68, 40);
  at<std::uint16_t>(p, 76, 123);
  const Bytes b = ubx(kUbxNavPvt, p);
  UbxNavPvt m;
  ASSERT_TRUE(parse_nav_pvt(b.data(), b.size(), m));
  EXPECT_EQ(m.itow_ms, 302418000u);
  EXPECT_EQ(m.utc.year, 2026);
  EXPECT_EQ(m.utc.hour, 10);
  EXPECT_EQ(m.utc.nano, -250000);
  EXPECT_TRUE(m.utc.valid_date && m.utc.valid_time && m.utc.fully_resolved);
  EXPECT_EQ(m.fix, GpsFix::RtkFixed);
  EXPECT_EQ(m.num_sv, 17);
  EXPECT_NEAR(m.lon_rad, deg(-114.0383), 1e-12);
  EXPECT_NEAR(m.lat_rad, deg(51.11636), 1e-12);
  EXPECT_DOUBLE_EQ(m.h_m, 1063.817);
  EXPECT_DOUBLE_EQ(m.h_msl_m, 1080.817);
  EXPECT_DOUBLE_EQ(m.h_acc_m, 0.014);
  EXPECT_DOUBLE_EQ(m.v_acc_m, 0.022);
  EXPECT_DOUBLE_EQ(m.v_n_mps.x(), 1.234);
  EXPECT_DOUBLE_EQ(m.v_n_mps.y(), -2.345);
  EXPECT_DOUBLE_EQ(m.v_n_mps.z(), 0.345);
  EXPECT_DOUBLE_EQ(m.s_acc_mps, 0.040);
  EXPECT_DOUBLE_EQ(m.pdop, 1.23);
  EXPECT_FALSE(parse_nav_pvt(b.data(), b.size() - 1, m));
  UbxNavSol not_sol;
  EXPECT_FALSE(parse_nav_sol(b.data(), b.size(), not_sol));
}

TEST(UbxParser, NavSolAndPosllhFields) {
  Bytes s(52, 0);
  at<std::uint32_t>(s, 0, 100);
  at<std::int32_t>(s, 4, -5000);
  at<std::int16_t>(s, 8, 2400);
  s[10] = 3, s[11] = 0x01 | 0x04 | 0x08;
  at<std::int32_t>(s, 12, -163453157);
  at<std::int32_t>(s, 16, -366461803);
  at<std::int32_t>(s, 20, 494249633);
  at<std::uint32_t>(s, 24, 150);
  at<std::int32_t>(s, 28, 11);
  at<std::int32_t>(s, 32, -49);
  at<std::int32_t>(s, 36, -1);
  at<std::uint32_t>(s, 40, 7);
  at<std::uint16_t>(s, 44, 250);
  s[47] = 9;
  const Bytes sb = ubx(kUbxNavSol, s);
  UbxNavSol m;
  ASSERT_TRUE(parse_nav_sol(sb.data(), sb.size(), m));
  EXPECT_EQ(m.week, 2400);
  EXPECT_EQ(m.ftow_ns, -5000);
  EXPECT_TRUE(m.week_valid && m.tow_valid);
  EXPECT_EQ(m.fix, GpsFix::Single);
  EXPECT_DOUBLE_EQ(m.r_e_m.x(), -1634531.57);
  EXPECT_DOUBLE_EQ(m.v_e_mps.y(), -0.49);
  EXPECT_DOUBLE_EQ(m.p_acc_m, 1.5);
  EXPECT_DOUBLE_EQ(m.s_acc_mps, 0.07);
  EXPECT_EQ(m.num_sv, 9);

  Bytes l(28, 0);
  at<std::uint32_t>(l, 0, 100);
  at<std::int32_t>(l, 4, 1115000000);
  at<std::int32_t>(l, 8, -450000000);
  at<std::int32_t>(l, 12, 12345);
  at<std::int32_t>(l, 16, 45678);
  at<std::uint32_t>(l, 20, 2100);
  at<std::uint32_t>(l, 24, 3300);
  const Bytes lb = ubx(kUbxNavPosllh, l);
  UbxNavPosllh q;
  ASSERT_TRUE(parse_nav_posllh(lb.data(), lb.size(), q));
  EXPECT_NEAR(q.lon_rad, deg(111.5), 1e-12);
  EXPECT_NEAR(q.lat_rad, deg(-45.0), 1e-12);
  EXPECT_DOUBLE_EQ(q.h_m, 12.345);
  EXPECT_DOUBLE_EQ(q.h_msl_m, 45.678);
  EXPECT_DOUBLE_EQ(q.h_acc_m, 2.1);
  EXPECT_DOUBLE_EQ(q.v_acc_m, 3.3);
}

TEST(UbxParser, FixMapping) {
  // A position the receiver computed but does not vouch for is not "none".
  EXPECT_EQ(ubx_fix(3, 0x00, true), GpsFix::Unverified);  // gnssFixOK clear
  EXPECT_EQ(ubx_fix(2, 0x02, true), GpsFix::Unverified);
  EXPECT_EQ(ubx_fix(1, 0x01, true), GpsFix::DeadReckoning);
  EXPECT_EQ(ubx_fix(5, 0x01, true), GpsFix::TimeOnly);
  EXPECT_EQ(ubx_fix(0, 0x00, true), GpsFix::None);
  EXPECT_EQ(ubx_fix(2, 0x01, true), GpsFix::Single);
  EXPECT_EQ(ubx_fix(3, 0x03, true), GpsFix::Differential);
  EXPECT_EQ(ubx_fix(3, 0x03 | 1 << 6, true), GpsFix::RtkFloat);
  EXPECT_EQ(ubx_fix(3, 0x03 | 2 << 6, true), GpsFix::RtkFixed);
  EXPECT_EQ(ubx_fix(3, 0x03 | 2 << 6, false), GpsFix::Differential);  // NAV-SOL: no carrSoln
}

TEST(NovatelParser, FixMapping) {
  EXPECT_EQ(novatel_fix(1, 16), GpsFix::None);  // INSUFFICIENT_OBS
  EXPECT_EQ(novatel_fix(0, 0), GpsFix::None);
  EXPECT_EQ(novatel_fix(0, 16), GpsFix::Single);
  EXPECT_EQ(novatel_fix(0, 19), GpsFix::DeadReckoning);  // PROPAGATED
  EXPECT_EQ(novatel_fix(0, 17), GpsFix::Differential);
  EXPECT_EQ(novatel_fix(0, 34), GpsFix::RtkFloat);
  EXPECT_EQ(novatel_fix(0, 50), GpsFix::RtkFixed);
}

TEST(NovatelParser, BestxyzbFieldOffsets) {
  Bytes b(28 + 112, 0);
  b[0] = 0xAA, b[1] = 0x44, b[2] = 0x12, b[3] = 28;
  at<std::uint16_t>(b, 4, 241);
  at<std::uint16_t>(b, 8, 112);
  b[13] = 180;
  at<std::uint16_t>(b, 14, 1419);
  at<std::uint32_t>(b, 16, 340033000);
  at<std::uint32_t>(b, 28 + 4, 50);
  at<double>(b, 28 + 8, -1634531.5683);
  at<double>(b, 28 + 16, -3664618.0326);
  at<double>(b, 28 + 24, 4942496.3270);
  at<float>(b, 28 + 32, 0.0099f);
  at<float>(b, 28 + 40, 0.0115f);
  at<std::uint32_t>(b, 28 + 48, 50);
  at<double>(b, 28 + 60, -0.0049);
  at<float>(b, 28 + 80, 0.0439f);
  at<float>(b, 28 + 92, 0.25f);
  b[28 + 104] = 12, b[28 + 105] = 11;
  put_le<std::uint32_t>(b, novatel_crc32(b.data(), b.size()));
  NovatelBestxyz m;
  ASSERT_TRUE(parse_bestxyzb(b.data(), b.size(), m));
  EXPECT_EQ(m.header.week, 1419);
  EXPECT_EQ(m.header.ms, 340033000u);
  EXPECT_EQ(m.fix, GpsFix::RtkFixed);
  EXPECT_TRUE(m.velocity_valid);
  EXPECT_DOUBLE_EQ(m.r_e_m.y(), -3664618.0326);
  EXPECT_FLOAT_EQ(static_cast<float>(m.sigma_r_e_m.x()), 0.0099f);
  EXPECT_FLOAT_EQ(static_cast<float>(m.sigma_r_e_m.z()), 0.0115f);
  EXPECT_DOUBLE_EQ(m.v_e_mps.y(), -0.0049);
  EXPECT_FLOAT_EQ(static_cast<float>(m.sigma_v_e_mps.y()), 0.0439f);
  EXPECT_FLOAT_EQ(static_cast<float>(m.v_latency_s), 0.25f);
  EXPECT_EQ(m.num_sv_tracked, 12);
  EXPECT_EQ(m.num_sv_used, 11);
}

}  // namespace
}  // namespace navd::test
