// RTKLIB solution (.pos) and time-tag (.tag) files, and the generic IMU
// reader that maps a logger's tick to GPS time through a tag file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "core/units.h"
#include "io/generic_imu.h"
#include "io/rtklib_pos.h"
#include "io/rtklib_tag.h"
#include "tests/support/temp_file.h"

namespace navd::io {
namespace {
using ::testing::HasSubstr;

const char* kPosHeader =
    "% program   : RTKPOST ver.demo5\n"
    "% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)\n"
    "%  GPST            latitude(deg) longitude(deg) height(m) Q  ns  sdn(m) sde(m) sdu(m) sdne(m) "
    "sdeu(m) sdun(m) age(s) ratio vn(m/s) ve(m/s) vu(m/s) sdvn sdve sdvu sdvne sdveu sdvun\n";

TEST(RtklibPos, PositionVelocitySigmasAndFixClass) {
  const std::string path = test::write_text(
      "sol.pos",
      std::string(kPosHeader) +
          "2025/08/28 17:30:39.749 40.0966916 -105.1471665 1601.4350 1 25 0.0100 0.0200 0.0300 0.0000 "
          "0.0000 0.0000 0.0 0.0 0.0010 -0.0020 0.0270 0.0500 0.0500 0.0400 0.0 0.0 0.0\n"
          "2025/08/28 17:30:39.999 40.0966916 -105.1471665 1601.4350 2 25 0.0300 0.0400 0.0500 -0.0200 "
          "0.0000 0.0100 0.0 0.0 nan nan nan 0.0500 0.0500 0.0500 0.0 0.0 0.0\n"
          "2025/08/28 17:30:40.249 40.0966916 -105.1471665 1601.4350 7 25 0.0100 0.0200 0.0300 0.0 "
          "0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.05 0.05 0.05 0.0 0.0 0.0\n"
          "2025/08/28 17:30:40.499 40.0966916 -105.1471665 1601.4350 5 25 1.5 1.5 3.0 0.0 "
          "0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.05 0.05 0.05 0.0 0.0 0.0\n");
  const auto [gps, report] = read_rtklib_pos(path);
  ASSERT_EQ(gps.size(), 3u) << report.summary();
  EXPECT_EQ(report.skipped_for(SkipReason::BadValue), 1u);
  EXPECT_THAT(report.messages[0], HasSubstr("sol.pos:6: field Q: Q must be 1 to 6"));
  // 2025-08-28 17:30:39.749 GPST: GPS week 2381, Thursday.
  EXPECT_EQ(gps[0].t_ns, (2381LL * 7 * 86400 + 4 * 86400 + 17 * 3600 + 30 * 60 + 39) * 1'000'000'000 + 749'000'000);
  EXPECT_EQ(gps[1].t_ns - gps[0].t_ns, 250'000'000);
  EXPECT_NEAR(gps[0].lat_rad, 40.0966916 * kDegToRad, 1e-15);
  EXPECT_NEAR(gps[0].lon_rad, -105.1471665 * kDegToRad, 1e-15);
  EXPECT_EQ(gps[0].h_m, 1601.435);
  EXPECT_EQ(gps[0].fix, GpsFix::RtkFixed);
  EXPECT_EQ(gps[1].fix, GpsFix::RtkFloat);
  EXPECT_EQ(gps[2].fix, GpsFix::Single);
  EXPECT_NEAR((gps[0].sigma_r_n_m - Eigen::Vector3d(0.01, 0.02, 0.03)).norm(), 0.0, 1e-15);
  // Row 2: c_ne = -0.02^2, c_un = +0.01^2: row sums of |c|.
  EXPECT_NEAR(gps[1].sigma_r_n_m.x(), std::sqrt(0.03 * 0.03 + 0.02 * 0.02 + 0.01 * 0.01), 1e-15);
  EXPECT_NEAR(gps[1].sigma_r_n_m.y(), std::sqrt(0.04 * 0.04 + 0.02 * 0.02), 1e-15);
  EXPECT_NEAR(gps[1].sigma_r_n_m.z(), std::sqrt(0.05 * 0.05 + 0.01 * 0.01), 1e-15);
  EXPECT_TRUE(gps[0].has_velocity);
  EXPECT_TRUE(gps[0].has_vertical_velocity);
  EXPECT_EQ(gps[0].v_n_mps, Eigen::Vector3d(0.001, -0.002, -0.027));  // up to down
  EXPECT_EQ(gps[0].sigma_v_mps, 0.05);
  EXPECT_FALSE(gps[1].has_velocity);  // nan velocity: position only
}

TEST(RtklibPos, WeekAndSecondsWithoutVelocityColumns) {
  const std::string path = test::write_text(
      "sol.pos",
      "%  GPST                  latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  "
      "sdne(m)  sdeu(m)  sdun(m) age(s)  ratio\n"
      "2381 408639.749   40.096691600 -105.147166500  1601.4350   1  25   0.0099   0.0099   0.0100   "
      "0.0000   0.0000   0.0000   0.00    0.0\n");
  const auto [gps, report] = read_rtklib_pos(path);
  ASSERT_EQ(gps.size(), 1u) << report.summary();
  EXPECT_EQ(gps[0].t_ns, 2381LL * 7 * 86400'000'000'000 + 408639'749'000'000);
  EXPECT_FALSE(gps[0].has_velocity);
}

// Times out of range are damage, skipped as such; GPS ns of them would
// overflow int64 (found by fuzzing).
TEST(RtklibPos, TimesOutOfRangeAreSkipped) {
  const std::string rest = "   40.0966916 -105.1471665  1601.4350   1  25   0.0099   0.0099   0.0100   "
                           "0.0000   0.0000   0.0000   0.00    0.0\n";
  const std::string header = "%  GPST                  latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   "
                             "sde(m)   sdu(m)  sdne(m)  sdeu(m)  sdun(m) age(s)  ratio\n";
  const auto [cal, cal_report] = read_rtklib_pos(test::write_text(
      "cal.pos", header + "2025/08/28 17:30539:39.999" + rest + "99999/08/28 17:30:39.999" + rest +
                     "2025/08/28 17:30:40.000" + rest));
  EXPECT_EQ(cal.size(), 1u) << cal_report.summary();
  EXPECT_EQ(cal_report.skipped_for(SkipReason::BadValue), 2u);
  const auto [week, week_report] = read_rtklib_pos(test::write_text(
      "week.pos", header + "1e12 408639.749" + rest + "2381 1e300" + rest + "2381 408639.749" + rest));
  EXPECT_EQ(week.size(), 1u) << week_report.summary();
  EXPECT_EQ(week_report.skipped_for(SkipReason::BadValue), 2u);
}

TEST(RtklibPos, EcefSolutionsAreAnError) {
  const std::string path = test::write_text(
      "sol.pos", "%  GPST   x-ecef(m)      y-ecef(m)      z-ecef(m)   Q  ns   sdx(m)   sdy(m)   sdz(m)\n");
  try {
    read_rtklib_pos(path);
    FAIL() << "no error";
  } catch (const FormatError& e) {
    EXPECT_THAT(e.what(), HasSubstr("out-solformat=llh"));
  }
}

// A .tag file as RTKLIB writes it.
std::string write_tag(const std::string& name, std::uint32_t unix_s, double frac,
                      const std::vector<std::pair<std::uint32_t, std::uint32_t>>& records) {
  const std::string path = test::temp_path(name);
  std::ofstream out(path, std::ios::binary);
  char header[64] = "TIMETAG RTKLIB EX 2.4.3";
  const std::uint32_t tick = 705026197;
  std::memcpy(header + 60, &tick, 4);
  out.write(header, 64);
  out.write(reinterpret_cast<const char*>(&unix_s), 4);
  out.write(reinterpret_cast<const char*>(&frac), 8);
  for (const auto& [ms, off] : records) {
    out.write(reinterpret_cast<const char*>(&ms), 4);
    out.write(reinterpret_cast<const char*>(&off), 4);
  }
  return path;
}

TEST(RtklibTag, HeaderAndRecords) {
  const std::string path = write_tag("imu.csv.tag", 1756402240, 0.961, {{113, 835}, {128, 943}, {144, 1067}});
  const TimeTagFile t = read_time_tag(path);
  // 2025-08-28 17:30:40.961 GPST.
  EXPECT_EQ(t.start_gps_ns, gpst_calendar_to_gps_ns(2025, 8, 28, 17, 30, 40.961));
  ASSERT_EQ(t.records.size(), 3u);
  EXPECT_EQ(t.arrival_gps_ns(900), t.start_gps_ns + 128'000'000);
  EXPECT_EQ(t.arrival_gps_ns(943), t.start_gps_ns + 128'000'000);
  EXPECT_EQ(t.arrival_gps_ns(944), t.start_gps_ns + 144'000'000);
  std::ofstream(test::temp_path("bad.tag")) << "not a tag file at all, but long enough to have a header.......";
  EXPECT_THROW(read_time_tag(test::temp_path("bad.tag")), FormatError);
}

// Samples every 10 ticks of a clock 2 % fast, written in chunks with a
// delay; the fit recovers the rate and the sample times from the tags.
TEST(GenericImu, TickMappedThroughTheTimeTags) {
  std::string text = "0.007,1.011,0.038,-0.160,0.160\n";  // a line cut by the logger
  std::vector<std::pair<std::uint32_t, std::uint32_t>> records;
  const double scale = 1.0 / 1.02;  // ms per tick
  for (int i = 0; i < 4000; ++i) {
    const long tick = 5000 + 10L * i;
    text += "-0.017,-0.007,1.011,0.038,-0.160,0.160," + std::to_string(tick) + "\n";
    // A chunk every 5 samples, written 20 to 60 ms after its last sample.
    if (i % 5 == 4) {
      const double t_ms = 50.0 + scale * (tick - 5000) + 20 + 10 * ((i / 5) % 5);
      records.emplace_back(static_cast<std::uint32_t>(t_ms), static_cast<std::uint32_t>(text.size()));
    }
  }
  const std::string path = test::write_text("imu.csv", text);
  write_tag("imu.csv.tag", 1756402240, 0.5, records);
  const GenericImuMap map =
      parse_generic_imu_map("columns=ax,ay,az,gx,gy,gz,tick; accel=g; gyro=deg/s; axes=x,-y,-z; tag=imu.csv.tag");
  const GenericImuResult r = read_generic_imu(path, map);
  ASSERT_EQ(r.samples.data.size(), 4000u);
  EXPECT_EQ(r.samples.report.skipped_for(SkipReason::FieldCount), 1u);
  ASSERT_TRUE(r.clock);
  EXPECT_NEAR(r.clock->scale_s_per_tick, 1e-3 * scale, 1e-7);  // 0.01 %
  // The least-delayed chunk came 20 ms (less the ms rounding) after its sample.
  const std::int64_t start = gpst_calendar_to_gps_ns(2025, 8, 28, 17, 30, 40.5);
  const double t0_s = 1e-9 * static_cast<double>(r.samples.data[0].t_ns - start);
  EXPECT_NEAR(t0_s, 0.050 + 0.020, 0.003);
  // The first sample of the latest chunks waited 4 sample periods more.
  EXPECT_NEAR(r.clock->latency_max_s, 0.040 + 4 * 0.010 * scale, 0.003);
  const ImuSample& s = r.samples.data[1];
  EXPECT_NEAR(1e-9 * static_cast<double>(s.t_ns - r.samples.data[0].t_ns), 0.010 * scale, 1e-6);
  EXPECT_NEAR((s.f_b_mps2 - kG0_mps2 * Eigen::Vector3d(-0.017, 0.007, -1.011)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.w_ib_b_radps - kDegToRad * Eigen::Vector3d(0.038, 0.160, -0.160)).norm(), 0.0, 1e-15);
}

TEST(GenericImu, SecondsColumnAndMapErrors) {
  const std::string path = test::write_text("imu.txt", "t gx gy gz ax ay az\n"
                                                       "0.00 0.1 0.2 0.3 0.0 0.0 -9.8\n"
                                                       "0.01 0.1 0.2 0.3 0.0 0.0 -9.8\n");
  const GenericImuResult r =
      read_generic_imu(path, parse_generic_imu_map("columns=t,gx,gy,gz,ax,ay,az;delimiter=space;header=1"));
  ASSERT_EQ(r.samples.data.size(), 2u);
  EXPECT_TRUE(r.samples.report.clean());
  EXPECT_FALSE(r.clock);
  EXPECT_EQ(r.samples.data[1].t_ns, 10'000'000);
  EXPECT_EQ(r.samples.data[1].w_ib_b_radps, Eigen::Vector3d(0.1, 0.2, 0.3));
  const auto error = [](const std::string& spec) {
    try {
      parse_generic_imu_map(spec);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("accel=g"), HasSubstr("columns: required"));
  EXPECT_THAT(error("columns=ax,ay,az,gx,gy,gz"), HasSubstr("exactly one of t"));
  EXPECT_THAT(error("columns=t,ax,ay,az,gx,gy"), HasSubstr("all six"));
  EXPECT_THAT(error("columns=t,ax,ay,az,gx,gy,gz;axes=x,y,y"), HasSubstr("not a rotation"));
  EXPECT_THAT(error("columns=t,ax,ay,az,gx,gy,gz;axes=x,y,-z"), HasSubstr("not a rotation"));
  EXPECT_THAT(error("columns=t,ax,ay,az,gx,gy,gz;accel=ft/s^2"), HasSubstr("accel: g or m/s^2"));
  EXPECT_THAT(error("columns=t,ax,ay,az,gx,gy,gz;tag=x.tag"), HasSubstr("tag: a time-tag file maps a tick"));
  EXPECT_THAT(error("columns=t,ax,ay,az,gx,gy,gz;colour=red"), HasSubstr("colour: unknown key"));
}

}  // namespace
}  // namespace navd::io
