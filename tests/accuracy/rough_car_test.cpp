// The rough simulated car (issue 10): car-mems on the urban blocks, seed 1,
// with the navd.toml a user writes (the scenario's [config]). Its receiver
// reports 1 cm and 1 cm/s where its errors are 2 to 3 cm and 3 cm/s: the
// velocity sigmas scaled by the innovations and the Huber update keep the
// honest fixes in (docs/filter.md, "GPS consistency"; docs/accuracy.md,
// "Rough car"). Before them 1140 of 2562 velocity and 67 position fixes were
// rejected on this seed. scripts/rough_seeds gives the figures over seeds.
#include <gtest/gtest.h>

#include <iostream>

#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

double share(std::int64_t part, std::int64_t fused) {
  return static_cast<double>(part) / static_cast<double>(fused + part);
}

TEST(RoughCar, UrbanDriveKeepsTheReceiversHonestFixesWithoutAReset) {
  sim::Scenario sc = sim::load_scenario("car-mems");
  sim::use_trajectory(sc, "urban");
  const sim::Simulation sim = sim::simulate(sc, 1);
  DriveInputs in;
  in.mag = false;
  const Drive d = run_drive(sim, sim.config, 70.0, in);
  std::cout << post::format_table(d.eval) << runtime::run_summary(d.run) << "\n";
  const NavCounters& c = d.run.counters;
  const int pos = static_cast<int>(MeasType::GpsPos), vel = static_cast<int>(MeasType::GpsVel);
  // The six multipath jumps of this seed (up to 2.3 m for up to 7 s) are
  // counted in (37 of 2562 now, 67 before); the honest fixes alone:
  // scripts/rough_seeds.
  EXPECT_LT(share(c.rejected[pos], c.fused[pos]), 0.02) << c.rejected[pos] << " position fixes rejected";
  EXPECT_LT(share(c.rejected[vel], c.fused[vel]), 0.01) << c.rejected[vel] << " velocity fixes rejected";
  EXPECT_EQ(c.gps_resets, 0);
  EXPECT_GT(c.gps_velocity_sigma_scale, 2.0) << "1 cm/s reported, 3 cm/s true";
  EXPECT_EQ(c.numerical_faults, 0);
}

}  // namespace
}  // namespace navd::test
