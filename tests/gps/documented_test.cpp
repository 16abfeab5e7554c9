// Byte-exact examples from the protocols' documentation (documented.h)
// decoded to their documented values. Each example's checksum is verified
// first: an example whose documented checksum failed would not be kept.
#include <gtest/gtest.h>

#include "drivers/gps/gps_lexer.h"
#include "drivers/gps/nmea_parse.h"
#include "drivers/gps/novatel_parse.h"
#include "tests/gps/documented.h"

namespace navd::test {
namespace {

using namespace drv::gps;

constexpr double kKnot = 1852.0 / 3600.0;

// The one packet the lexer finds in bytes, which must be all of them.
Bytes sole_packet(const Bytes& b, PacketType type) {
  PacketLexer lexer;
  lexer.push(b.data(), b.size());
  Packet p;
  EXPECT_TRUE(lexer.next(p));
  EXPECT_EQ(p.type, type);
  EXPECT_EQ(p.size, b.size());
  EXPECT_EQ(lexer.counters().checksum_errors, 0u);
  EXPECT_EQ(lexer.counters().garbage_bytes, 0u);
  return Bytes(p.data, p.data + p.size);
}

NmeaSentence nmea(const char* s) {
  const Bytes p = sole_packet(nmea_line(s), PacketType::Nmea);
  NmeaSentence out;
  EXPECT_TRUE(parse_nmea(p.data(), p.size(), out)) << s;
  return out;
}

TEST(Documented, NmeaReferenceGga) {
  const NmeaSentence s = nmea(doc::kGga);
  EXPECT_EQ(s.type, NmeaType::Gga);
  EXPECT_EQ(s.tod_ms, (12 * 3600 + 35 * 60 + 19) * 1000);
  EXPECT_NEAR(s.lat_rad, deg(48 + 7.038 / 60), 1e-12);
  EXPECT_NEAR(s.lon_rad, deg(11 + 31.000 / 60), 1e-12);
  EXPECT_EQ(s.fix, GpsFix::Single);
  EXPECT_EQ(s.num_sv, 8);
  EXPECT_DOUBLE_EQ(s.hdop, 0.9);
  EXPECT_DOUBLE_EQ(s.alt_msl_m, 545.4);
  EXPECT_DOUBLE_EQ(s.geoid_sep_m, 46.9);
}

TEST(Documented, NmeaReferenceRmc) {
  const NmeaSentence s = nmea(doc::kRmc);
  EXPECT_EQ(s.type, NmeaType::Rmc);
  EXPECT_EQ(s.tod_ms, (12 * 3600 + 35 * 60 + 19) * 1000);
  EXPECT_EQ(s.fix, GpsFix::Single);
  EXPECT_NEAR(s.speed_mps, 22.4 * kKnot, 1e-12);
  EXPECT_NEAR(s.course_rad, deg(84.4), 1e-12);
  EXPECT_TRUE(s.has_date);
  EXPECT_EQ(s.date.year, 1994);
  EXPECT_EQ(s.date.month, 3);
  EXPECT_EQ(s.date.day, 23);
}

TEST(Documented, NmeaReferenceVtgGsaZda) {
  const NmeaSentence vtg = nmea(doc::kVtg);
  EXPECT_TRUE(vtg.has_velocity);
  EXPECT_NEAR(vtg.course_rad, deg(54.7), 1e-12);
  EXPECT_NEAR(vtg.speed_mps, 5.5 * kKnot, 1e-12);
  const NmeaSentence gsa = nmea(doc::kGsa);
  EXPECT_DOUBLE_EQ(gsa.pdop, 2.5);
  EXPECT_DOUBLE_EQ(gsa.hdop, 1.3);
  EXPECT_DOUBLE_EQ(gsa.vdop, 2.1);
  const NmeaSentence zda = nmea(doc::kZda);
  EXPECT_EQ(zda.tod_ms, (20 * 3600 + 15 * 60 + 30) * 1000);
  EXPECT_EQ(zda.date.year, 2002);
  EXPECT_EQ(zda.date.month, 7);
  EXPECT_EQ(zda.date.day, 4);
}

TEST(Documented, TrimbleGstAndGga) {
  const NmeaSentence gst = nmea(doc::kTrimbleGst);
  EXPECT_EQ(gst.tod_ms, (17 * 3600 + 28 * 60 + 14) * 1000);
  EXPECT_TRUE(gst.has_sigma);
  EXPECT_DOUBLE_EQ(gst.sigma_lat_m, 0.023);
  EXPECT_DOUBLE_EQ(gst.sigma_lon_m, 0.020);
  EXPECT_DOUBLE_EQ(gst.sigma_alt_m, 0.031);
  const NmeaSentence gga = nmea(doc::kTrimbleGga);
  EXPECT_NEAR(gga.lat_rad, deg(37 + 23.46587704 / 60), 1e-13);
  EXPECT_NEAR(gga.lon_rad, -deg(122 + 2.26957864 / 60), 1e-13);
  EXPECT_EQ(gga.fix, GpsFix::Differential);
  EXPECT_EQ(gga.num_sv, 6);
  EXPECT_DOUBLE_EQ(gga.alt_msl_m, 18.893);
  EXPECT_DOUBLE_EQ(gga.geoid_sep_m, -25.669);
}

TEST(Documented, NovatelNmeaLogs) {
  const NmeaSentence rmc = nmea(doc::kNovatelRmc);
  EXPECT_NEAR(rmc.lat_rad, deg(51 + 7.0017737 / 60), 1e-13);
  EXPECT_NEAR(rmc.lon_rad, -deg(114 + 2.3291611 / 60), 1e-13);
  EXPECT_NEAR(rmc.speed_mps, 0.080 * kKnot, 1e-12);
  EXPECT_NEAR(rmc.course_rad, deg(323.3), 1e-12);
  EXPECT_EQ(rmc.date.year, 2007);
  EXPECT_EQ(rmc.date.month, 3);
  EXPECT_EQ(rmc.date.day, 21);
  const NmeaSentence gga = nmea(doc::kNovatelGga);
  EXPECT_EQ(gga.fix, GpsFix::RtkFloat);
  EXPECT_EQ(gga.num_sv, 40);
  EXPECT_DOUBLE_EQ(gga.alt_msl_m, 1097.36);
  EXPECT_DOUBLE_EQ(gga.geoid_sep_m, -17.00);
  const NmeaSentence vtg = nmea(doc::kNovatelVtg);
  EXPECT_NEAR(vtg.course_rad, deg(172.516), 1e-12);
  EXPECT_NEAR(vtg.speed_mps, 0.049 * kKnot, 1e-12);
}

// The reference's GGA and RMC describe one epoch: ellipsoidal height is
// altitude plus separation, the date is the RMC's.
TEST(Documented, NmeaReferenceEpoch) {
  const auto epochs = decode_all(cat({nmea_line(doc::kGga), nmea_line(doc::kRmc)}));
  ASSERT_EQ(epochs.size(), 1u);
  const GpsEpoch& e = epochs[0];
  EXPECT_DOUBLE_EQ(*e.h_m, 545.4 + 46.9);
  EXPECT_DOUBLE_EQ(*e.alt_msl_m, 545.4);
  EXPECT_FALSE(e.v_d_mps);
  EXPECT_NEAR(e.v_ne_mps->norm(), 22.4 * kKnot, 1e-12);
  EXPECT_EQ(gps_ns_to_unix_ns(e.gps_ns, e.leap_s),
            (days_from_civil(1994, 3, 23) * 86400 + 12 * 3600 + 35 * 60 + 19) * kNsPerS);
}

TEST(Documented, UbxMonVerPollChecksum) {
  const Bytes u = doc::ubx_mon_ver_poll();
  sole_packet(u, PacketType::Ubx);
  EXPECT_EQ(ubx_checksum(u.data() + 2, 4), 0x0E | 0x34 << 8);
}

TEST(Documented, UbxCfgRateChecksum) {
  const Bytes u = doc::ubx_cfg_rate_10hz();
  sole_packet(u, PacketType::Ubx);
  EXPECT_EQ(ubx_checksum(u.data() + 2, u.size() - 4), 0x7A | 0x12 << 8);
}

// NovAtel's CRC-32 on the manual's own example: the algorithm (zlib's table,
// register from 0, no final inversion) is checked against NovAtel's value.
TEST(Documented, NovatelCrcOfBestposbExample) {
  const Bytes b = doc::novatel_bestposb();
  EXPECT_EQ(novatel_crc32(b.data(), b.size() - 4), 0x484CDC42u);
  const Bytes p = sole_packet(b, PacketType::Novatel);
  NovatelHeader h;
  ASSERT_TRUE(parse_novatel_header(p.data(), p.size(), h));
  EXPECT_EQ(h.message_id, 42);  // BESTPOS
  EXPECT_EQ(h.week, 1427);
  EXPECT_EQ(h.ms, 314158000u);
  EXPECT_EQ(h.time_status, kNovatelFinesteering);
  NovatelBestxyz not_xyz;
  EXPECT_FALSE(parse_bestxyzb(p.data(), p.size(), not_xyz));
}

}  // namespace
}  // namespace navd::test
