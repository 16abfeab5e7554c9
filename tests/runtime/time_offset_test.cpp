// The IMU-to-receiver time offset from the gyro and the GNSS course
// (runtime/time_offset.h), on a synthetic drive of known offset.
#include "runtime/time_offset.h"

#include <gtest/gtest.h>

#include <cmath>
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
    EXPECT_NEAR(e.offset_s, offset, 0.005) << "correlation " << e.correlation;
    EXPECT_LT(e.sigma_s, 0.01);
    EXPECT_GT(e.sigma_s, 0.0);
  }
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
