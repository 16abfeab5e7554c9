// The rough simulated car (issue 10): car-mems on the urban blocks, seed 1,
// with the navd.toml a user writes (the scenario's [config]). Its receiver
// reports 1 cm and 1 cm/s where its errors are 2 to 3 cm and 3 cm/s: the
// velocity sigmas scaled by the innovations and the Huber update keep the
// honest fixes in (docs/filter.md, "GPS consistency"; docs/accuracy.md,
// "Rough car"). Before them 1140 of 2562 velocity and 67 position fixes were
// rejected on this seed. scripts/rough_seeds gives the figures over seeds.
#include <gtest/gtest.h>

#include <iostream>

#include "filter/rotation.h"
#include "runtime/time_offset.h"
#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"
#include "tools/sim/simulator.h"

namespace navd::test {
namespace {

double share(std::int64_t part, std::int64_t fused) {
  return static_cast<double>(part) / static_cast<double>(fused + part);
}

// The rough car through the urban blocks with the navd.toml of its [config].
sim::Simulation urban_car(std::uint64_t seed) {
  sim::Scenario sc = sim::load_scenario("car-mems");
  sim::use_trajectory(sc, "urban");
  return sim::simulate(sc, seed);
}

Drive drive_urban(const sim::Simulation& sim, const NavdConfig& cfg) {
  DriveInputs in;
  in.mag = false;
  Drive d = run_drive(sim, cfg, 70.0, in);
  std::cout << post::format_table(d.eval) << runtime::run_summary(d.run) << "\n";
  return d;
}

Drive drive_urban(const sim::Simulation& sim) { return drive_urban(sim, sim.config); }

TEST(RoughCar, UrbanDriveKeepsTheReceiversHonestFixesWithoutAReset) {
  const sim::Simulation sim = urban_car(1);
  const Drive d = drive_urban(sim);
  const NavCounters& c = d.run.counters;
  const int pos = static_cast<int>(MeasType::GpsPos), vel = static_cast<int>(MeasType::GpsVel);
  // The six multipath jumps of this seed (up to 2.3 m for up to 7 s) are
  // counted in (37 of 2562 now, 67 before); the honest fixes alone:
  // scripts/rough_seeds.
  EXPECT_LT(share(c.rejected[pos], c.fused[pos]), 0.02) << c.rejected[pos] << " position fixes rejected";
  EXPECT_LT(share(c.rejected[vel], c.fused[vel]), 0.01) << c.rejected[vel] << " velocity fixes rejected";
  EXPECT_EQ(c.gps_resets, 0);
  // 1 cm/s reported, 3 cm/s true: the velocity scale took all of it (3.1)
  // until the position innovations' excess beyond the RTK bound went to the
  // IMU's white noise (4.2 here), whose wider velocity covariance takes part.
  EXPECT_GT(c.gps_velocity_sigma_scale, 1.5);
  EXPECT_EQ(c.numerical_faults, 0);
}

// The same drive with the IMU noise of the datasheet (ARW 0.3 deg/sqrt(h),
// VRW 0.06 m/s/sqrt(h)), what a user first writes, where the engine's
// vibration makes the white noise about 30 times that: the position
// innovations' excess beyond the RTK receiver's bound goes to the IMU's
// white noise (docs/filter.md, "IMU noise scale"). With that factor off
// (gps.noise_scale_max = 1) the same drive rejects far more.
TEST(RoughCar, UrbanDriveWithDatasheetNoiseTakesTheVibrationFromTheInnovations) {
  const sim::Simulation sim = urban_car(1);
  NavdConfig cfg = sim.config;
  cfg.filter.imu.gyro_arw_rad_per_sqrts = 0.3 * kDegToRad / 60.0;
  cfg.filter.imu.accel_vrw_mps_per_sqrts = 0.06 / 60.0;
  const int pos = static_cast<int>(MeasType::GpsPos);
  const auto rejected_share = [&](const Drive& d) {
    return share(d.run.counters.rejected[pos], d.run.counters.fused[pos]);
  };
  const Drive d = drive_urban(sim, cfg);
  cfg.filter.gps.noise_scale_max = 1.0;
  std::cout << "noise scale off:\n";
  const Drive off = drive_urban(sim, cfg);
  // Measured (seed 1): IMU white noise by 5.0, 34 of 2566 position fixes
  // rejected against 62 with the factor off, and north, east and pitch
  // error/sigma RMS 6.1, 7.7 and 49 against 8.5, 11.0 and 73: better, not
  // yet consistent (the factor is still rising at the end of the drive).
  EXPECT_GT(d.run.counters.imu_noise_scale, 3.0);
  EXPECT_EQ(d.run.counters.gps_resets, 0);
  EXPECT_LT(rejected_share(d), 0.75 * rejected_share(off));
  for (int i : {0, 1, 7}) {  // north, east, pitch
    EXPECT_LT(d.eval.stats[i].normalised_rms, 0.85 * off.eval.stats[i].normalised_rms)
        << post::error_component_names()[i];
  }
}

// The first solution row `seconds` into the drive (from the truth's speed
// first above 1 m/s), or the last row.
std::size_t row_into_the_drive(const sim::Simulation& sim, const io::NavTable& s, double seconds) {
  double drive_s = 0.0;
  for (const NavState& t : sim.truth)
    if (t.v_e_mps.norm() > 1.0) {
      drive_s = ns_to_s(t.t_ns);
      break;
    }
  std::size_t i = 0;
  while (i + 1 < s.rows() && s.t_s(i) < drive_s + seconds) ++i;
  return i;
}

// Pitch and yaw (rad) of the vehicle's forward axis in IMU axes: the first
// row of C_b_v, the direction the NHC holds the velocity to.
Eigen::Vector2d forward_axis_py(const Eigen::Matrix3d& C_b_v) {
  const Eigen::Vector3d f = C_b_v.row(0).transpose();
  return {std::asin(-f.z()), std::atan2(f.y(), f.x())};
}

// The [config] turns on the mounting (3 deg), lever-arm (0.3 m) and time
// offset (0.1 s) states. Seed 14: a 0.035 s offset and the mounting's yaw
// 3.8 deg (what the NHC sees as lateral velocity). Without the mount states
// the yaw error is the mounting's; without the time-offset state the offset
// stays 35 ms off; scripts/rough_seeds for the 20 seeds.
TEST(RoughCar, UrbanDriveLearnsTheMountingTimeOffsetAndLeverArm) {
  const sim::Simulation sim = urban_car(14);
  const Drive d = drive_urban(sim);
  const io::NavTable& s = d.solution;
  ASSERT_GT(s.rows(), 0u);
  const std::size_t last = s.rows() - 1;

  const Eigen::Vector2d est = forward_axis_py(
      sim.config.filter.imu.C_b_v *
      rot_exp(Eigen::Vector3d(0.0, s.value(last, "mount_pitch_rad"), s.value(last, "mount_yaw_rad"))));
  const Eigen::Vector2d truth = forward_axis_py(sim.drawn.C_imu_vehicle);
  EXPECT_LT(std::abs(est.y() - truth.y()), 0.5 * kDegToRad) << "mount yaw " << est.y() * kRadToDeg << " deg, true "
                                                            << truth.y() * kRadToDeg;
  EXPECT_LT(std::abs(est.x() - truth.x()), 2.0 * kDegToRad) << "mount pitch " << est.x() * kRadToDeg
                                                            << " deg, true " << truth.x() * kRadToDeg;

  const std::size_t i = row_into_the_drive(sim, s, 60.0);
  EXPECT_LT(std::abs(s.value(i, "gps_dt_s") - sim.drawn.imu_time_offset_s), 0.01)
      << "time offset " << s.value(i, "gps_dt_s") << " s at " << s.t_s(i) << " s, true " << sim.drawn.imu_time_offset_s;

  const Eigen::Vector3d lever(s.value(last, "lever_x_m"), s.value(last, "lever_y_m"), s.value(last, "lever_z_m"));
  const Eigen::Vector3d lever_err = lever - sim.drawn.lever_arm_imu_m;
  const Eigen::Vector3d config_err = sim.config.filter.gps.lever_arm_b_m - sim.drawn.lever_arm_imu_m;
  EXPECT_LT(lever_err.head<2>().norm(), 0.05)
      << "lever arm " << lever.transpose() << ", true " << sim.drawn.lever_arm_imu_m.transpose() << ", config off by "
      << config_err.transpose();
  EXPECT_LT(std::abs(lever_err.z()), 0.25) << "lever arm z " << lever.z() << ", true " << sim.drawn.lever_arm_imu_m.z();
  EXPECT_EQ(d.run.counters.gps_resets, 0);
}

// Seed 19 draws a -0.186 s offset (the IMU's clock ahead), with the
// time-offset state's sigma at 0.1 s in the [config]. Reprocessing finds
// it from the speed before the filter runs (runtime/time_offset.h; the
// course, led by the lever arm and the sideslip, puts it 0.1 s off) and the
// state starts there; each fix is fused at the epoch of its time of
// validity. Before, with the state started at 0 and each fix carried over
// the whole offset, the state was 92 ms off 60 s into the drive and 39 ms
// at the end, with a 1 ms sigma.
TEST(RoughCar, UrbanDriveFindsALargeTimeOffsetInTheRecordingAndHoldsIt) {
  const sim::Simulation sim = urban_car(19);
  const double truth_s = sim.drawn.imu_time_offset_s;
  ASSERT_LT(truth_s, -0.15);
  NavdConfig cfg = sim.config;
  const runtime::RunInputs in = sim::run_inputs_of(sim);
  const runtime::TimeOffsetEstimate e = runtime::estimate_time_offset(in.imu, in.gps);
  ASSERT_TRUE(e.found);
  EXPECT_TRUE(e.from_speed);
  EXPECT_LT(std::abs(e.offset_s - truth_s), 0.015) << e.offset_s << " s, true " << truth_s;
  EXPECT_GT(std::abs(e.course.offset_s - truth_s), 0.05) << "the course's " << e.course.offset_s;
  std::cout << runtime::start_time_offset_from_recording(cfg, in);
  EXPECT_EQ(cfg.filter.gps.time_offset_s, e.offset_s);

  const Drive d = drive_urban(sim, cfg);
  const io::NavTable& s = d.solution;
  ASSERT_GT(s.rows(), 0u);
  const std::size_t i = row_into_the_drive(sim, s, 60.0), last = s.rows() - 1;
  // Measured: 2.7 ms off at 60 s of driving, 4.2 ms at the end.
  EXPECT_LT(std::abs(s.value(i, "gps_dt_s") - truth_s), 0.015) << s.value(i, "gps_dt_s") << " s at " << s.t_s(i);
  EXPECT_LT(std::abs(s.value(last, "gps_dt_s") - truth_s), 0.01) << s.value(last, "gps_dt_s") << " s at the end";
  const int pos = static_cast<int>(MeasType::GpsPos);
  EXPECT_LT(share(d.run.counters.rejected[pos], d.run.counters.fused[pos]), 0.02);
  EXPECT_EQ(d.run.counters.gps_resets, 0);
}

}  // namespace
}  // namespace navd::test
