// KF-GINS / OB_GINS dataset text files: whitespace-separated, no header.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/temp_file.h"
#include "io/input_format.h"
#include "io/kf_gins.h"

namespace navd::io {
namespace {
using ::testing::HasSubstr;

TEST(KfGins, ImuIncrements) {
  const std::string path = test::write_text(
      "imu.txt",
      "456300.000   1.0e-5  -2.0e-5  3.0e-5   0.001  -0.002  -0.049\n"
      "456300.005\t1.1e-5 -2.1e-5 3.1e-5 0.0011 -0.0021 -0.0491\n"
      "456300.010 bad -2.1e-5 3.1e-5 0.0011 -0.0021 -0.0491\n"
      "456300.015 1 2 3 4 5\n");
  const auto [imu, report] = read_imu(path, parse_input_format("kf-gins"));
  ASSERT_EQ(imu.size(), 2u);
  EXPECT_TRUE(imu[0].increments);
  EXPECT_FALSE(imu[0].has_temperature);
  EXPECT_EQ(imu[1].t_ns, 456'300'005'000'000);
  EXPECT_EQ(imu[1].w_ib_b_radps, Eigen::Vector3d(1.1e-5, -2.1e-5, 3.1e-5));
  EXPECT_EQ(imu[1].f_b_mps2, Eigen::Vector3d(0.0011, -0.0021, -0.0491));
  ASSERT_EQ(report.messages.size(), 2u);
  EXPECT_THAT(report.messages[0], HasSubstr("imu.txt:3: field dtheta_x: 'bad' is not a number"));
  EXPECT_THAT(report.messages[1], HasSubstr("imu.txt:4: 6 fields, expected 7"));
}

TEST(KfGins, GnssPositionWithoutVelocity) {
  const std::string path = test::write_text(
      "gnss.txt", "456300.0 30.4447873 114.4718660 20.910 0.005 0.004 0.008\n"
                  "456301.0 30.4447874 114.4718661 20.911 0.005 0.004 0.008\n");
  const auto [gps, report] = read_gps(path, InputFormat::KfGins);
  EXPECT_TRUE(report.clean());
  ASSERT_EQ(gps.size(), 2u);
  EXPECT_FALSE(gps[0].has_velocity);
  EXPECT_NEAR(gps[0].lat_rad, 30.4447873 * M_PI / 180.0, 1e-15);
  EXPECT_NEAR(gps[0].lon_rad, 114.4718660 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(gps[0].sigma_r_n_m, Eigen::Vector3d(0.005, 0.004, 0.008));
  EXPECT_EQ(gps[1].t_rx_ns, gps[1].t_ns);
}

TEST(KfGins, TruthNavIntoNavTable) {
  const std::string path = test::write_text(
      "truth.nav", "2017 456300.000 30.44 114.47 20.9 0.1 0.2 0.3 1.5 -2.5 270.0\n"
                   "2017 456300.005 30.44 114.47 20.9 0.1 0.2 0.3 1.5 -2.5 -90.0\n");
  const auto [t, report] = read_truth(path, InputFormat::KfGins);
  EXPECT_TRUE(report.clean());
  ASSERT_EQ(t.rows(), 2u);
  ASSERT_TRUE(t.has_nav_columns());
  EXPECT_EQ(t.t_s(1), 456300.005);
  EXPECT_EQ(t.value(0, "week"), 2017.0);
  EXPECT_EQ(t.v_n_mps(0), Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_NEAR(t.rpy_rad(0).x(), 1.5 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(t.value(0, "yaw_deg"), 270.0);
}

TEST(KfGins, EmptyFileThrows) {
  EXPECT_THROW(read_kf_gins_imu(test::write_text("imu.txt", "\n\n")), FormatError);
}

TEST(InputFormat, UnknownNameThrows) {
  EXPECT_THROW(parse_input_format("rinex"), std::invalid_argument);
}

}  // namespace
}  // namespace navd::io
