// The whole simulation: deterministic per seed, a navd.toml that describes
// the simulated sensors, and IMU data consistent with the truth, shown by
// free-inertial navigation from error-free sensors.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/units.h"
#include "config/config_loader.h"
#include "filter/rotation.h"
#include "filter/strapdown.h"
#include "tools/sim/scenario.h"
#include "tools/sim/sim_writer.h"
#include "tools/sim/simulator.h"

namespace navd::sim {
namespace {

const char* const kFiles[] = {"imu.csv",   "gps.csv",           "mag.csv",
                              "truth.csv", "truth_sensors.csv", "navd.toml"};

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path write_run(const std::string& name, std::uint64_t seed) {
  const auto dir = std::filesystem::path(NAVD_BINARY_DIR) / "sim_test" / name;
  std::filesystem::remove_all(dir);
  write_simulation(simulate(load_scenario("van"), seed, 20.0), dir.string());
  return dir;
}

TEST(Simulation, SameSeedSameFilesOtherSeedOtherNoise) {
  const auto a = write_run("a", 1), b = write_run("b", 1), c = write_run("c", 2);
  for (const char* f : kFiles) {
    const std::string ta = read(a / f);
    EXPECT_GT(ta.size(), 100u) << f;
    EXPECT_TRUE(ta == read(b / f)) << f;
  }
  for (const char* f : {"imu.csv", "gps.csv", "mag.csv", "truth_sensors.csv"}) {
    EXPECT_FALSE(read(a / f) == read(c / f)) << f;
  }
  // The truth does not depend on the seed (only its comment line names it).
  const auto body = [](const std::string& s) { return s.substr(s.find('\n')); };
  EXPECT_TRUE(body(read(a / "truth.csv")) == body(read(c / "truth.csv")));
}

TEST(Simulation, SampleCountsAndTimes) {
  const Simulation sim = simulate(load_scenario("van"), 1, 30.0);
  ASSERT_EQ(sim.imu.size(), 6001u);
  ASSERT_EQ(sim.truth.size(), 6001u);
  EXPECT_EQ(sim.gps.size(), 301u);
  EXPECT_EQ(sim.mag.size(), 1501u);
  EXPECT_EQ(sim.sensor_truth.size(), 301u);
  EXPECT_EQ(sim.imu[1].t_ns, 5000000);
  EXPECT_EQ(sim.imu.back().t_ns, 30000000000);
  EXPECT_EQ(sim.gps[3].t_ns, 300000000);
  EXPECT_EQ(sim.mag[2].t_ns, 40000000);
  EXPECT_EQ(simulate(load_scenario("van"), 1).truth.back().t_ns, 600000000000);
}

// [gps] outages_s = [[10, 12.5], [20, 21]] in a scenario file: no fix valid
// inside either window, every other one kept.
TEST(Simulation, GpsOutagesLeaveNoFixInsideTheirWindows) {
  const Scenario sc = parse_scenario(
      "motion = \"van\"\n[gps]\noutages_s = [[10, 12.5], [20, 21]]\n", "outage.toml");
  const Simulation sim = simulate(sc, 1, 30.0);
  EXPECT_EQ(sim.gps.size(), 301u - 25u - 10u);
  for (const GpsSample& g : sim.gps) {
    const double t = ns_to_s(g.t_ns);
    EXPECT_FALSE((t >= 10.0 && t < 12.5) || (t >= 20.0 && t < 21.0)) << t;
  }
  EXPECT_EQ(simulate(load_scenario("van"), 1, 30.0).gps.size(), 301u);
}

TEST(Simulation, NavdConfigDescribesTheSimulatedSensors) {
  const Scenario sc = load_scenario("thermal");
  const Simulation sim = simulate(sc, 4, 1.0);
  // Through the file format: what the filter will actually read.
  const NavdConfig c = parse_config(to_toml(sim.config), "navd.toml");
  const FilterConfig& f = c.filter;
  EXPECT_LT((f.gps.lever_arm_b_m - sc.gps.lever_arm_b_m).norm(), 1e-12);
  EXPECT_LT((f.mag.hard_iron_nT - sc.mag.hard_iron_nT).norm(), 1e-9);
  EXPECT_LT((f.mag.soft_iron - sc.mag.soft_iron).norm(), 1e-12);
  EXPECT_LT((f.mag.C_m_b - sc.mag.C_m_b).norm(), 1e-12);
  EXPECT_NEAR(f.imu.gyro_arw_rad_per_sqrts, 0.1 * kDegToRad / 60.0, 1e-15);
  EXPECT_NEAR(f.imu.accel_vrw_mps_per_sqrts, 0.05 / 60.0, 1e-15);
  EXPECT_NEAR(f.imu.gyro_bias_sigma_radps, kDegToRad / 3600.0, 1e-15);
  EXPECT_EQ(f.imu.thermal.order, 3);
  EXPECT_LT((f.imu.thermal.c - sc.temperature.accel_coeff).norm(), 1e-15);
  EXPECT_TRUE(f.states.accel_temp);
  EXPECT_DOUBLE_EQ(f.decimal_year, 2026.95);
  EXPECT_GT(f.filter.delay_horizon_s, sc.gps.latency_s);

  Scenario perfect = sc;
  perfect.perfect = true;
  const FilterConfig& fp = simulate(perfect, 4, 1.0).config.filter;
  EXPECT_EQ(fp.mag.hard_iron_nT, Eigen::Vector3d::Zero());  // nothing to calibrate
  EXPECT_EQ(fp.mag.soft_iron, Eigen::Matrix3d::Identity());
  EXPECT_EQ(fp.imu.thermal.order, 0);
  EXPECT_GT(fp.imu.gyro_arw_rad_per_sqrts, 0.0);  // the filter still gets usable noise levels
}

struct InertialError {
  double r_m = 0.0, v_mps = 0.0, att_rad = 0.0;
};

// Free-inertial navigation over the samples [k0, k1] from the truth at k0.
InertialError free_inertial(const Simulation& sim, std::size_t k0, std::size_t k1) {
  NavState s = sim.truth[k0];
  InertialError e;
  for (std::size_t k = k0 + 1; k <= k1; ++k) {
    const ImuSample& a = sim.imu[k - 1];
    const ImuSample& b = sim.imu[k];
    strapdown_step(s, increment_from_rates(a.w_ib_b_radps, a.f_b_mps2, b.w_ib_b_radps, b.f_b_mps2,
                                           ns_to_s(b.t_ns - a.t_ns)));
    const NavState& t = sim.truth[k];
    e.r_m = std::max(e.r_m, (s.r_e_m - t.r_e_m).norm());
    e.v_mps = std::max(e.v_mps, (s.v_e_mps - t.v_e_mps).norm());
    e.att_rad = std::max(e.att_rad, quat_log(t.q_b_e.conjugate() * s.q_b_e).norm());
  }
  return e;
}

TEST(Simulation, ErrorFreeImuIsConsistentWithTheTruth) {
  Scenario sc = load_scenario("van");
  sc.perfect = true;
  const Simulation sim = simulate(sc, 1, 160.0);
  const InertialError rest = free_inertial(sim, 0, 11000);       // 0..55 s at rest
  const InertialError drive = free_inertial(sim, 11000, 31000);  // 55..155 s: drive, circle, hill
  std::printf(
      "free inertial at rest 55 s: %.3g m, %.3g m/s, %.3g rad; driving 100 s: %.3g m, "
      "%.3g m/s, %.3g rad\n",
      rest.r_m, rest.v_mps, rest.att_rad, drive.r_m, drive.v_mps, drive.att_rad);
  EXPECT_LT(rest.r_m, 1e-4);
  EXPECT_LT(rest.att_rad, 1e-9);
  EXPECT_LT(drive.r_m, 0.01);
  EXPECT_LT(drive.att_rad, 1e-6);
}

}  // namespace
}  // namespace navd::sim
