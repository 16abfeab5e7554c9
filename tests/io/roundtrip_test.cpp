// Write -> read round trips of every navio format, with and without the
// optional columns.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/support/temp_file.h"
#include "io/gps_csv.h"
#include "io/imu_csv.h"
#include "io/mag_csv.h"
#include "io/nav_csv.h"

namespace navd::io {
namespace {

std::vector<ImuSample> make_imu(bool increments, bool temperature) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n;
  std::vector<ImuSample> v(500);
  for (std::size_t i = 0; i < v.size(); ++i) {
    v[i].t_ns = 1'000'000'007 + static_cast<std::int64_t>(i) * 5'000'001;
    v[i].w_ib_b_radps = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.1;
    v[i].f_b_mps2 = Eigen::Vector3d(n(rng), n(rng), -9.8 + n(rng));
    v[i].increments = increments;
    v[i].has_temperature = temperature;
    if (temperature) v[i].temp_a_C = Eigen::Vector3d(20 + n(rng), 21 + n(rng), 22 + n(rng));
  }
  return v;
}

class ImuRoundTrip : public ::testing::TestWithParam<std::tuple<bool, bool>> {};

TEST_P(ImuRoundTrip, SamplesComeBackToWritePrecision) {
  const auto [increments, temperature] = GetParam();
  const auto in = make_imu(increments, temperature);
  const std::string path = test::temp_path("imu.csv");
  write_imu_csv(path, in, "navd test\nsecond comment line");
  const auto [out, report] = read_imu_csv(path);
  EXPECT_TRUE(report.clean()) << report.summary();
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out[i].t_ns, in[i].t_ns);  // nanoseconds survive exactly
    EXPECT_EQ(out[i].increments, increments);
    EXPECT_EQ(out[i].has_temperature, temperature);
    EXPECT_LT((out[i].w_ib_b_radps - in[i].w_ib_b_radps).norm(), 1e-12);
    EXPECT_LT((out[i].f_b_mps2 - in[i].f_b_mps2).norm(), 1e-10);
    if (temperature) {
      EXPECT_LT((out[i].temp_a_C - in[i].temp_a_C).norm(), 1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, ImuRoundTrip,
                         ::testing::Combine(::testing::Bool(), ::testing::Bool()));

TEST(GpsRoundTrip, AllFieldsIncludingEpochsWithoutVelocity) {
  std::vector<GpsSample> in(20);
  for (std::size_t i = 0; i < in.size(); ++i) {
    GpsSample& s = in[i];
    s.t_ns = static_cast<std::int64_t>(i) * 1'000'000'000 + 123;
    s.t_rx_ns = s.t_ns + 80'000'000;
    s.lat_rad = 0.7853981634 + 1e-7 * i;
    s.lon_rad = -2.1 + 1e-7 * i;
    s.h_m = 100.0 + 0.01 * i;
    s.v_n_mps = {1.0 + i, -2.0, 0.1};
    s.sigma_r_n_m = {1.5, 1.6, 3.0};
    s.sigma_v_mps = 0.05;
    s.has_velocity = i % 3 != 0;
    s.fix = i % 2 ? GpsFix::RtkFixed : GpsFix::Differential;
  }
  const std::string path = test::temp_path("gps.csv");
  write_gps_csv(path, in);
  const auto [out, report] = read_gps_csv(path);
  EXPECT_TRUE(report.clean()) << report.summary();
  ASSERT_EQ(out.size(), in.size());
  const double kDegTol_rad = 1e-9 * M_PI / 180.0;  // 9 decimals of a degree
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out[i].t_ns, in[i].t_ns);
    EXPECT_EQ(out[i].t_rx_ns, in[i].t_rx_ns);
    EXPECT_NEAR(out[i].lat_rad, in[i].lat_rad, kDegTol_rad);
    EXPECT_NEAR(out[i].lon_rad, in[i].lon_rad, kDegTol_rad);
    EXPECT_NEAR(out[i].h_m, in[i].h_m, 1e-5);
    EXPECT_EQ(out[i].has_velocity, in[i].has_velocity);
    if (in[i].has_velocity) {
      EXPECT_LT((out[i].v_n_mps - in[i].v_n_mps).norm(), 1e-6);
    }
    EXPECT_LT((out[i].sigma_r_n_m - in[i].sigma_r_n_m).norm(), 1e-5);
    EXPECT_NEAR(out[i].sigma_v_mps, in[i].sigma_v_mps, 1e-6);
    EXPECT_EQ(out[i].fix, in[i].fix);
  }
}

TEST(GpsRead, OptionalColumnsAbsentGiveDefaults) {
  const std::string path = test::write_text(
      "gps.csv",
      "# order of columns is free\n"
      "lat_deg,t_s,lon_deg,h_m,vn_mps,ve_mps,vd_mps,sigma_n_m,sigma_e_m,sigma_d_m,sigma_v_mps\n"
      "45.5,10.0,7.25,300.0,1.0,2.0,3.0,1.0,1.0,2.0,0.1\n"
      "45.5,11.0,7.25,300.0,,,,1.0,1.0,2.0,\n");
  const auto [out, report] = read_gps_csv(path);
  EXPECT_TRUE(report.clean()) << report.summary();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].t_ns, 10'000'000'000);
  EXPECT_EQ(out[0].t_rx_ns, out[0].t_ns);
  EXPECT_EQ(out[0].fix, GpsFix::Single);
  EXPECT_NEAR(out[0].lat_rad, 45.5 * M_PI / 180.0, 1e-15);
  EXPECT_TRUE(out[0].has_velocity);
  EXPECT_EQ(out[0].v_n_mps, Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_FALSE(out[1].has_velocity);
}

TEST(MagRoundTrip, Readings) {
  std::vector<MagSample> in(50);
  for (std::size_t i = 0; i < in.size(); ++i) {
    in[i].t_ns = static_cast<std::int64_t>(i) * 10'000'000;
    in[i].B_m_nT = {20000.0 + i * 0.37, -1500.25, 43000.125};
  }
  const std::string path = test::temp_path("mag.csv");
  write_mag_csv(path, in);
  const auto [out, report] = read_mag_csv(path);
  EXPECT_TRUE(report.clean());
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out[i].t_ns, in[i].t_ns);
    EXPECT_LT((out[i].B_m_nT - in[i].B_m_nT).norm(), 1e-7);
  }
}

TEST(NavTableRoundTrip, SolutionWithExtraAndCovarianceColumns) {
  std::vector<std::string> cols = nav_columns();
  for (const auto& c : nav_sigma_columns()) cols.push_back(c);
  cols.push_back("status");
  cols.push_back("bias_ax_mps2");
  for (const auto& c : covariance_columns()) cols.push_back(c);
  NavTable in(cols);
  for (int r = 0; r < 30; ++r) {
    std::vector<double> row(cols.size());
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = 0.001 * (r + 1) * (c + 1);
    row[0] = 100.0 + 0.005 * r;
    row[1] = 48.123456789;
    row[9] = 179.999999;  // yaw
    row[in.index("status")] = 1;
    row[in.index("bias_ax_mps2")] = 1.234567890123e-5;
    row[in.index("P_8_8")] = 3.1e-11;
    in.add_row(row);
  }
  const std::string path = test::temp_path("solution.csv");
  write_table_csv(path, in, "navd solution");
  const auto [out, report] = read_nav_csv(path);
  EXPECT_TRUE(report.clean()) << report.summary();
  ASSERT_EQ(out.columns(), cols);
  ASSERT_EQ(out.rows(), in.rows());
  ASSERT_TRUE(out.has_nav_columns());
  for (std::size_t r = 0; r < in.rows(); ++r) {
    EXPECT_DOUBLE_EQ(out.t_s(r), in.t_s(r));
    EXPECT_NEAR(out.value(r, "lat_deg"), 48.123456789, 1e-12);
    EXPECT_NEAR(out.value(r, "yaw_deg"), 179.999999, 1e-9);
    EXPECT_EQ(out.value(r, "status"), 1.0);
    EXPECT_NEAR(out.value(r, "bias_ax_mps2"), 1.234567890123e-5, 1e-16);
    EXPECT_NEAR(out.value(r, "P_8_8"), 3.1e-11, 1e-22);
    EXPECT_NEAR(out.value(r, "sigma_n_m"), in.value(r, "sigma_n_m"), 5e-6);
  }
  EXPECT_NEAR(out.rpy_rad(0).z(), 179.999999 * M_PI / 180.0, 1e-12);
}

TEST(NavTableRead, TruthSensorsKeepsNamedColumns) {
  const std::string path = test::write_text(
      "truth_sensors.csv", "t_s,bias_gx_radps,scale_ax\n0.0,1e-5,100e-6\n0.005,1.1e-5,101e-6\n");
  const auto [t, report] = read_truth_sensors_csv(path);
  EXPECT_TRUE(report.clean());
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_FALSE(t.has_nav_columns());
  EXPECT_DOUBLE_EQ(t.value(1, "scale_ax"), 101e-6);
  EXPECT_THROW(t.position(0), std::logic_error);
}

}  // namespace
}  // namespace navd::io
