// The IMU-to-receiver time offset from the gyro and the GNSS course
// (runtime/time_offset.h), on a synthetic drive of known offset.
#include "runtime/time_offset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

namespace navd::runtime {
namespace {

// Weaving at 8 m/s, yaw rate 0.3 sin(0.4 t) + 0.2 sin(1.1 t) rad/s, IMU at
// 100 Hz tilted by a few degrees, a 10 Hz receiver whose fix stamped t is
// valid at IMU time t + offset, with 2 cm/s velocity noise.
void drive(double offset_s, std::vector<ImuSample>& imu, std::vector<GpsSample>& gps) {
  const auto w = [](double t) { return 0.3 * std::sin(0.4 * t) + 0.2 * std::sin(1.1 * t); };
  const auto course = [](double t) { return -0.75 * std::cos(0.4 * t) - (0.2 / 1.1) * std::cos(1.1 * t); };
  const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitY())).toRotationMatrix();
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int i = 0; i <= 12000; ++i) {
    const double t = 0.01 * i;
    ImuSample s;
    s.t_ns = s_to_ns(t);
    // Body axes tilted from the level frame: f and the vertical rate rotate with them.
    s.f_b_mps2 = tilt.transpose() * Eigen::Vector3d(0.3 * noise(rng), 0.3 * noise(rng), -9.81);
    s.w_ib_b_radps = tilt.transpose() * Eigen::Vector3d(0.01 * noise(rng), 0.01 * noise(rng), w(t) + 0.01 * noise(rng));
    imu.push_back(s);
  }
  for (int i = 0; i <= 1200; ++i) {
    const double t = 0.1 * i;
    GpsSample g;
    g.t_ns = s_to_ns(t);
    const double chi = course(t + offset_s);
    g.v_n_mps = Eigen::Vector3d(8.0 * std::cos(chi) + 0.02 * noise(rng), 8.0 * std::sin(chi) + 0.02 * noise(rng), 0.0);
    gps.push_back(g);
  }
}

TEST(TimeOffset, FoundFromTheGyroAndTheCourse) {
  for (double offset : {-0.2, 0.0, 0.13}) {
    std::vector<ImuSample> imu;
    std::vector<GpsSample> gps;
    drive(offset, imu, gps);
    const TimeOffsetEstimate e = estimate_time_offset(imu, gps);
    ASSERT_TRUE(e.found) << offset;
    EXPECT_NEAR(e.offset_s, offset, 0.005) << "correlation " << e.course.correlation;
    EXPECT_LT(e.sigma_s, 0.02);
    EXPECT_GT(e.sigma_s, 0.0);
  }
}

// A car in traffic: speed 2 to 8 m/s changing within seconds, yaw rate in bursts, the
// antenna 1 m ahead of the IMU and a sideslip of k v w, so that the GNSS
// course leads the heading by about l / v + k v. The specific force along
// the forward axis is the acceleration plus gravity on a 2 % grade and a
// 0.2 m/s^2 bias. A fix stamped t is valid at IMU time t + offset.
void car(double offset_s, std::vector<ImuSample>& imu, std::vector<GpsSample>& gps) {
  const auto v = [](double t) { return 5.0 + 3.0 * std::sin(0.7 * t) * std::sin(0.13 * t); };
  const auto a = [](double t) {
    return 3.0 * (0.7 * std::cos(0.7 * t) * std::sin(0.13 * t) + 0.13 * std::sin(0.7 * t) * std::cos(0.13 * t));
  };
  const auto w = [](double t) { return 0.4 * std::sin(0.3 * t) * std::sin(0.3 * t) * std::sin(0.13 * t); };
  constexpr double kLever_m = 1.0, kSlip_s2_per_m = 0.005;
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> heading{0.0};
  for (int i = 0; i <= 60000; ++i) {
    const double t = 0.01 * i;
    if (i) heading.push_back(heading.back() + 0.01 * w(t - 0.005));
    ImuSample s;
    s.t_ns = s_to_ns(t);
    s.f_b_mps2 = Eigen::Vector3d(a(t) + 0.2 + 0.02 * 9.81 + 0.3 * noise(rng), 0.3 * noise(rng), -9.81);
    s.w_ib_b_radps = Eigen::Vector3d(0.01 * noise(rng), 0.01 * noise(rng), w(t) + 0.01 * noise(rng));
    imu.push_back(s);
  }
  for (int i = 10; i <= 5900; ++i) {
    const double t = 0.1 * i, tv = t + offset_s;
    const double h = heading[static_cast<std::size_t>(std::lround(tv * 100.0))];
    const double chi = h + std::atan2(w(tv) * kLever_m, v(tv)) + kSlip_s2_per_m * v(tv) * w(tv);
    const double speed = std::hypot(v(tv), w(tv) * kLever_m);
    GpsSample g;
    g.t_ns = s_to_ns(t);
    g.v_n_mps = Eigen::Vector3d(speed * std::cos(chi) + 0.02 * noise(rng), speed * std::sin(chi) + 0.02 * noise(rng),
                                0.0);
    gps.push_back(g);
  }
}

TEST(TimeOffset, TheSpeedFindsItWhereTheLeverArmAndTheSideslipLeadTheCourse) {
  for (double offset : {-0.18, 0.1}) {
    std::vector<ImuSample> imu;
    std::vector<GpsSample> gps;
    car(offset, imu, gps);
    const TimeOffsetEstimate e = estimate_time_offset(imu, gps);
    ASSERT_TRUE(e.found) << offset;
    EXPECT_TRUE(e.from_speed);
    EXPECT_NEAR(e.offset_s, offset, 0.01) << "speed correlation " << e.speed.correlation;
    EXPECT_LT(std::abs(e.offset_s - offset), 3.0 * e.sigma_s) << e.sigma_s;
    std::cout << "offset " << offset << " s: found " << e.offset_s << " s, sigma " << e.sigma_s << " s, course "
              << e.course.offset_s << " s\n";
    // The course's peak is where the lead puts it, not at the offset.
    ASSERT_TRUE(e.course.found);
    EXPECT_GT(e.course.offset_s - offset, 0.1) << e.course.offset_s;
  }
}

// Reprocessing takes the offset from the search only with
// gps.time_offset_search set: the time-offset state's start (its sigma the
// search's only when smaller), or without the state a fixed correction
// when the configured one is more than 3 sigma off.
TEST(TimeOffset, ReprocessingStartsTheStateFromTheSearchWhenAsked) {
  RunInputs in;
  car(0.1, in.imu, in.gps);
  NavdConfig cfg;
  cfg.filter.gps.time_offset_s = 0.03;
  cfg.filter.gps.time_offset_sigma_s = 0.1;
  NavdConfig off = cfg;
  off.reprocess.time_offset_search = false;
  EXPECT_EQ(start_time_offset_from_recording(off, in), "");
  EXPECT_EQ(off.filter.gps.time_offset_s, 0.03);
  // The state off: 0.03 s is far off, 0.1 s is not.
  NavdConfig fixed = cfg;
  std::string said = start_time_offset_from_recording(fixed, in);
  EXPECT_NEAR(fixed.filter.gps.time_offset_s, 0.1, 0.01) << said;
  EXPECT_NE(said.find("a fixed correction"), std::string::npos) << said;
  EXPECT_EQ(fixed.filter.gps.time_offset_sigma_s, 0.1);
  fixed.filter.gps.time_offset_s = 0.1;
  said = start_time_offset_from_recording(fixed, in);
  EXPECT_EQ(fixed.filter.gps.time_offset_s, 0.1) << said;
  cfg.filter.states.gps_time_offset = true;
  said = start_time_offset_from_recording(cfg, in);
  EXPECT_NE(said.find("the time-offset state's start"), std::string::npos) << said;
  EXPECT_NEAR(cfg.filter.gps.time_offset_s, 0.1, 0.01) << said;
  EXPECT_LT(cfg.filter.gps.time_offset_sigma_s, 0.01) << said;
  NavdConfig tight = cfg;
  tight.filter.gps.time_offset_sigma_s = 1e-4;
  start_time_offset_from_recording(tight, in);
  EXPECT_EQ(tight.filter.gps.time_offset_sigma_s, 1e-4) << "the configured sigma, smaller, stays";
}

TEST(TimeOffset, NotFoundWithoutMotion) {
  std::vector<ImuSample> imu;
  std::vector<GpsSample> gps;
  drive(0.1, imu, gps);
  for (GpsSample& g : gps) g.v_n_mps.setZero();
  EXPECT_FALSE(estimate_time_offset(imu, gps).found);
}

}  // namespace
}  // namespace navd::runtime
