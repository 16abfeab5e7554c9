// navd's NMEA sentences, read back by the project's own receiver-side lexer
// (checksums) and parser (fields): what goes out is what a GPS decoder reads.
#include "runtime/nmea_output.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/gps/gps_lexer.h"
#include "drivers/gps/nmea_parse.h"
#include "publish_fixture.h"

namespace navd::runtime {
namespace {

using drv::gps::NmeaSentence;
using drv::gps::NmeaType;
using drv::gps::PacketLexer;

struct Burst {
  std::vector<std::string> sentences;  // as sent, "$...*hh\r\n"
  std::uint64_t checksum_errors = 0, garbage = 0;
};

Burst encode(const Solution& s, const GpsTime& t, const NmeaOutputConfig& c = {}) {
  char buf[1024];
  const std::size_t n = encode_nmea_sentences(s, t, c, buf, sizeof buf);
  EXPECT_GT(n, 0u);
  PacketLexer lexer;
  lexer.push(reinterpret_cast<const std::uint8_t*>(buf), n);
  lexer.end_of_input();
  Burst b;
  drv::gps::Packet p;
  while (lexer.next(p)) b.sentences.emplace_back(reinterpret_cast<const char*>(p.data), p.size);
  b.checksum_errors = lexer.counters().checksum_errors;
  b.garbage = lexer.counters().garbage_bytes;
  return b;
}

NmeaSentence parse(const std::string& s) {
  NmeaSentence out;
  EXPECT_TRUE(drv::gps::parse_nmea(reinterpret_cast<const std::uint8_t*>(s.data()), s.size(), out)) << s;
  return out;
}

// Comma-separated fields between '$' and '*'.
std::vector<std::string> fields(const std::string& s) {
  std::vector<std::string> f;
  std::istringstream in(s.substr(1, s.find('*') - 1));
  for (std::string x; std::getline(in, x, ',');) f.push_back(x);
  if (!s.empty() && s[s.find('*') - 1] == ',') f.emplace_back();
  return f;
}

TEST(NmeaOutput, AidedBurstHasTheFiveSentencesWithValidChecksums) {
  const Burst b = encode(test::known_solution(), test::known_time());
  EXPECT_EQ(b.checksum_errors, 0u);
  EXPECT_EQ(b.garbage, 0u);
  ASSERT_EQ(b.sentences.size(), 5u);
  const char* heads[] = {"$GNGGA,", "$GNRMC,", "$GNVTG,", "$GNHDT,", "$GNGST,"};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(b.sentences[i].rfind(heads[i], 0), 0u) << b.sentences[i];
    EXPECT_EQ(b.sentences[i].substr(b.sentences[i].size() - 2), "\r\n");
    EXPECT_LE(b.sentences[i].size(), 82u) << "NMEA 0183's longest sentence";
  }
}

TEST(NmeaOutput, FieldsReadBackThroughTheGpsParser) {
  const Solution s = test::known_solution();
  const Burst b = encode(s, test::known_time());
  ASSERT_EQ(b.sentences.size(), 5u);
  const NmeaSentence gga = parse(b.sentences[0]);
  EXPECT_EQ(gga.type, NmeaType::Gga);
  EXPECT_EQ(std::string(gga.talker), "GN");
  EXPECT_EQ(gga.tod_ms, (6 * 3600 + 30 * 60 + 15) * 1000 + 250);
  const double arcmin_1e7 = 1e-7 / 60.0 * kDegToRad;
  EXPECT_NEAR(gga.lat_rad, s.position.lat_rad, arcmin_1e7);
  EXPECT_NEAR(gga.lon_rad, s.position.lon_rad, arcmin_1e7);
  EXPECT_EQ(gga.fix, GpsFix::Single);
  EXPECT_NEAR(gga.alt_msl_m, 519.25, 1e-3);
  EXPECT_EQ(gga.geoid_sep_m, 0.0);

  const NmeaSentence rmc = parse(b.sentences[1]);
  EXPECT_EQ(rmc.type, NmeaType::Rmc);
  ASSERT_TRUE(rmc.has_date);
  EXPECT_EQ(rmc.date.year, 2026);
  EXPECT_EQ(rmc.date.month, 12);
  EXPECT_EQ(rmc.date.day, 17);
  EXPECT_NEAR(rmc.speed_mps, 5.0, 0.001 * 1852.0 / 3600.0);
  EXPECT_NEAR(rmc.course_rad * kRadToDeg, track_deg(s), 0.001);

  const NmeaSentence vtg = parse(b.sentences[2]);
  EXPECT_EQ(vtg.type, NmeaType::Vtg);
  EXPECT_NEAR(vtg.speed_mps, 5.0, 0.001 * 1852.0 / 3600.0);
  EXPECT_NEAR(vtg.course_rad * kRadToDeg, track_deg(s), 0.001);

  const std::vector<std::string> hdt = fields(b.sentences[3]);
  ASSERT_EQ(hdt.size(), 3u);
  EXPECT_EQ(hdt[1], "270.000");
  EXPECT_EQ(hdt[2], "T");

  const NmeaSentence gst = parse(b.sentences[4]);
  EXPECT_EQ(gst.type, NmeaType::Gst);
  ASSERT_TRUE(gst.has_sigma);
  EXPECT_NEAR(gst.sigma_lat_m, 0.8, 1e-3);
  EXPECT_NEAR(gst.sigma_lon_m, 0.6, 1e-3);
  EXPECT_NEAR(gst.sigma_alt_m, 1.5, 1e-3);
  const std::vector<std::string> g = fields(b.sentences[4]);
  EXPECT_EQ(g[3], "0.800");  // semi-major: the north sigma, no correlation given
  EXPECT_EQ(g[4], "0.600");
  EXPECT_EQ(g[5], "0.0");
}

TEST(NmeaOutput, CoastingIsDeadReckoningAndAligningIsNoFix) {
  const Burst coast = encode(test::known_solution(NavStatus::Coasting), test::known_time());
  ASSERT_EQ(coast.sentences.size(), 5u);
  EXPECT_EQ(fields(coast.sentences[0])[6], "6");                 // GGA quality: estimated
  EXPECT_EQ(fields(coast.sentences[1])[2], "A");                 // RMC: valid
  EXPECT_EQ(fields(coast.sentences[1]).back(), "E");             // RMC mode: estimated
  EXPECT_EQ(fields(coast.sentences[2]).back(), "E");             // VTG mode
  const Burst degraded = encode(test::known_solution(NavStatus::Degraded), test::known_time());
  EXPECT_EQ(fields(degraded.sentences[0])[6], "6");

  const Burst align = encode(test::known_solution(NavStatus::Aligning), test::known_time());
  ASSERT_EQ(align.sentences.size(), 4u) << "no HDT while aligning";
  EXPECT_EQ(fields(align.sentences[0])[6], "0");
  EXPECT_EQ(fields(align.sentences[1])[2], "V");
  EXPECT_EQ(fields(align.sentences[1]).back(), "N");
  EXPECT_EQ(parse(align.sentences[0]).fix, GpsFix::None);
  for (const std::string& x : align.sentences) EXPECT_EQ(x.find("HDT"), std::string::npos);
}

TEST(NmeaOutput, WithoutGpsTimeTheTimeAndDateFieldsAreEmpty) {
  const Burst b = encode(test::known_solution(), GpsTime{});
  ASSERT_EQ(b.sentences.size(), 5u);
  EXPECT_EQ(b.checksum_errors, 0u);
  EXPECT_EQ(fields(b.sentences[0])[1], "");
  EXPECT_EQ(fields(b.sentences[1])[1], "");
  EXPECT_EQ(fields(b.sentences[1])[9], "");
  EXPECT_EQ(fields(b.sentences[4])[1], "");
  EXPECT_EQ(fields(b.sentences[0])[2], "4808.2292400");  // the position is still there
}

TEST(NmeaOutput, TalkerAndSentenceSetAreConfigurable) {
  NmeaOutputConfig c;
  set_talker(c, "IN");
  c.vtg = c.gst = false;
  const Burst b = encode(test::known_solution(), test::known_time(), c);
  ASSERT_EQ(b.sentences.size(), 3u);
  EXPECT_EQ(b.sentences[0].rfind("$INGGA,", 0), 0u);
  EXPECT_EQ(b.sentences[1].rfind("$INRMC,", 0), 0u);
  EXPECT_EQ(b.sentences[2].rfind("$INHDT,", 0), 0u);
  EXPECT_THROW(set_talker(c, "in"), std::invalid_argument);
  EXPECT_THROW(set_talker(c, "GPS"), std::invalid_argument);
}

TEST(NmeaOutput, GstEllipseFollowsTheHorizontalCovariance) {
  Solution s = test::known_solution();
  s.P_nav_n.setIdentity();
  s.P_nav_n.topLeftCorner<2, 2>() << 4.0, 1.5, 1.5, 1.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(s.P_nav_n.topLeftCorner<2, 2>());
  const Eigen::Vector2d major = eig.eigenvectors().col(1);  // largest eigenvalue last
  double angle = std::atan2(major.y(), major.x()) * kRadToDeg;  // from north towards east
  angle = std::fmod(angle + 360.0, 180.0);
  const ErrorEllipse e = horizontal_error_ellipse(s);
  EXPECT_NEAR(e.major_m, std::sqrt(eig.eigenvalues()(1)), 1e-12);
  EXPECT_NEAR(e.minor_m, std::sqrt(eig.eigenvalues()(0)), 1e-12);
  EXPECT_NEAR(e.orientation_deg, angle, 1e-9);
  // East-dominated: the semi-major axis points east.
  s.P_nav_n.topLeftCorner<2, 2>() << 1.0, 0.0, 0.0, 9.0;
  EXPECT_NEAR(horizontal_error_ellipse(s).orientation_deg, 90.0, 1e-9);
  EXPECT_NEAR(horizontal_error_ellipse(s).major_m, 3.0, 1e-12);
}

TEST(NmeaOutput, TooSmallABufferGivesZero) {
  char buf[100];
  EXPECT_EQ(encode_nmea_sentences(test::known_solution(), test::known_time(), {}, buf, sizeof buf), 0u);
}

}  // namespace
}  // namespace navd::runtime
