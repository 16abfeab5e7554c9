// The NAV datagram: gpsd's names and units where they mean the same, navd's
// one-sigma fields, the mode, the schema version.
#include "runtime/nav_report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "publish_fixture.h"

namespace navd::runtime {
namespace {

using nlohmann::json;

json nav_json(const Solution& s, const GpsTime& t) {
  char buf[1024];
  const std::size_t n = encode_nav(s, t, "navd-test", buf, sizeof buf);
  EXPECT_GT(n, 0u);
  return json::parse(buf, buf + n);  // throws on invalid JSON
}

TEST(NavReport, AidedSolutionInGpsdNamesAndUnits) {
  const Solution s = test::known_solution();
  const json j = nav_json(s, test::known_time());
  EXPECT_EQ(j["class"], "NAV");
  EXPECT_EQ(j["navd_schema"], kNavdSchema);
  EXPECT_EQ(j["device"], "navd-test");
  EXPECT_EQ(j["mode"], 3);
  EXPECT_EQ(j["status"], 6);  // gpsd: GNSS + dead reckoning
  EXPECT_EQ(j["navd_mode"], "aided");
  EXPECT_EQ(j["time"], "2026-12-17T06:30:15.250Z");
  EXPECT_EQ(j["leapseconds"], 18);
  EXPECT_NEAR(j["t_mono_s"].get<double>(), 123.456789, 1e-9);
  EXPECT_NEAR(j["lat"].get<double>(), 48.137154, 1e-9);
  EXPECT_NEAR(j["lon"].get<double>(), -11.575382, 1e-9);
  EXPECT_NEAR(j["altHAE"].get<double>(), 519.25, 1e-3);
  EXPECT_NEAR(j["ecefx"].get<double>(), s.r_e_m.x(), 1e-3);
  EXPECT_NEAR(j["ecefy"].get<double>(), s.r_e_m.y(), 1e-3);
  EXPECT_NEAR(j["ecefz"].get<double>(), s.r_e_m.z(), 1e-3);
  EXPECT_EQ(j["velN"].get<double>(), -3.0);
  EXPECT_EQ(j["velE"].get<double>(), -4.0);
  EXPECT_EQ(j["velD"].get<double>(), 0.5);
  EXPECT_NEAR(j["speed"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(j["track"].get<double>(), 180.0 + std::atan2(4.0, 3.0) * kRadToDeg, 0.005);
  EXPECT_EQ(j["climb"].get<double>(), -0.5);
  EXPECT_NEAR(j["roll"].get<double>(), 2.0, 1e-3);
  EXPECT_NEAR(j["pitch"].get<double>(), -1.5, 1e-3);
  EXPECT_NEAR(j["heading"].get<double>(), 270.0, 1e-3);
  // gpsd's ep* are 95 % bounds; epx is east (longitude), epy north.
  EXPECT_NEAR(j["epx"].get<double>(), 1.96 * 0.6, 2e-3);
  EXPECT_NEAR(j["epy"].get<double>(), 1.96 * 0.8, 2e-3);
  EXPECT_NEAR(j["epv"].get<double>(), 1.96 * 1.5, 2e-3);
  EXPECT_EQ(j["sigma_n_m"].get<double>(), 0.8);
  EXPECT_EQ(j["sigma_e_m"].get<double>(), 0.6);
  EXPECT_EQ(j["sigma_d_m"].get<double>(), 1.5);
  EXPECT_EQ(j["sigma_vd_mps"].get<double>(), 0.07);
  EXPECT_NEAR(j["sigma_heading_deg"].get<double>(), 0.9, 1e-4);
}

TEST(NavReport, GpsWeekAndTimeOfWeekMatchTheUtcTime) {
  const GpsTime t = test::known_time();
  const json j = nav_json(test::known_solution(), t);
  const double week_s = static_cast<double>(drv::gps::kSecondsPerWeek);
  // GPS = UTC + 18 s on the time line from 1980-01-06.
  const double gps_s = static_cast<double>(t.gps_ns) * 1e-9;
  EXPECT_EQ(j["gps_week"].get<int>(), static_cast<int>(gps_s / week_s));
  EXPECT_NEAR(j["gps_tow_s"].get<double>(), std::fmod(gps_s, week_s), 1e-3);
  // Thursday 06:30:15.25 UTC: 4 days + 6:30:33.25 into the GPS week.
  EXPECT_NEAR(j["gps_tow_s"].get<double>(), 4 * 86400.0 + 6 * 3600 + 30 * 60 + 33.25, 1e-3);
}

TEST(NavReport, WithoutGpsTimeTheTimeFieldsAreNull) {
  const json j = nav_json(test::known_solution(), GpsTime{});
  EXPECT_TRUE(j["time"].is_null());
  EXPECT_TRUE(j["leapseconds"].is_null());
  EXPECT_TRUE(j["gps_week"].is_null());
  EXPECT_TRUE(j["lat"].is_number());
}

TEST(NavReport, WhileAligningThereIsNoFixAndNoNavigationValues) {
  const json j = nav_json(test::known_solution(NavStatus::Aligning), test::known_time());
  EXPECT_EQ(j["mode"], 1);
  EXPECT_EQ(j["status"], 0);
  EXPECT_EQ(j["navd_mode"], "aligning");
  for (const char* k : {"lat", "lon", "altHAE", "ecefx", "velN", "speed", "track", "heading", "epx",
                        "sigma_n_m", "sigma_heading_deg"})
    EXPECT_TRUE(j[k].is_null()) << k;
  EXPECT_EQ(j["time"], "2026-12-17T06:30:15.250Z");
}

TEST(NavReport, CoastingAndDegradedAreDeadReckoning) {
  for (NavStatus m : {NavStatus::Coasting, NavStatus::Degraded}) {
    const json j = nav_json(test::known_solution(m), test::known_time());
    EXPECT_EQ(j["mode"], 3);
    EXPECT_EQ(j["status"], 5);
    EXPECT_EQ(j["navd_mode"], nav_status_name(m));
    EXPECT_TRUE(j["lat"].is_number());
  }
}

TEST(NavReport, NonFiniteValuesAreNullNotInvalidJson) {
  Solution s = test::known_solution();
  s.sigma_r_n_m.x() = std::nan("");
  const json j = nav_json(s, test::known_time());
  EXPECT_TRUE(j["sigma_n_m"].is_null());
  EXPECT_TRUE(j["epy"].is_null());
}

TEST(NavReport, TooSmallABufferGivesZeroNotATruncatedDatagram) {
  char buf[1024];
  const std::size_t full = encode_nav(test::known_solution(), test::known_time(), "navd", buf, sizeof buf);
  ASSERT_GT(full, 0u);
  EXPECT_EQ(encode_nav(test::known_solution(), test::known_time(), "navd", buf, full), 0u);
  EXPECT_EQ(encode_nav(test::known_solution(), test::known_time(), "navd", buf, full + 1), full);
}

TEST(NavReport, TrackAndHeadingWrapIntoZeroTo360) {
  Solution s = test::known_solution();
  s.rpy_rad.z() = -1e-9;
  EXPECT_GE(heading_deg(s), 0.0);
  EXPECT_LT(heading_deg(s), 360.0);
  s.v_n_mps = {1.0, -1.0, 0.0};
  EXPECT_NEAR(track_deg(s), 315.0, 1e-12);
  s.v_n_mps = {0.0, 2.0, 0.0};
  EXPECT_NEAR(track_deg(s), 90.0, 1e-12);
}

}  // namespace
}  // namespace navd::runtime
