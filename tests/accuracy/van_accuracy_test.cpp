// The accuracy requirement on the paper's van drive: tactical-grade
// IMU, 10 Hz GPS (2 cm / 4 cm, 2 cm/s), calibrated magnetometer, seed 1,
// judged from 120 s on.
#include <gtest/gtest.h>

#include <iostream>

#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

TEST(VanAccuracy, Seed1MeetsThePositionVelocityAttitudeTargets) {
  const sim::Simulation sim = sim::simulate(sim::load_scenario("van"), 1);
  const Drive d = run_drive(sim, sim.config, 120.0);
  std::cout << post::format_table(d.eval) << runtime::run_summary(d.run) << "\n";
  for (int i = 0; i < 9; ++i)
    EXPECT_LE(d.eval.stats[i].rms, kVanTargets[i]) << post::error_component_names()[i] << " RMS";
  EXPECT_EQ(d.run.counters.numerical_faults, 0);
  EXPECT_GT(d.eval.epochs.size(), 90000u) << "the 200 Hz solution from 120 s to 600 s";
}

}  // namespace
}  // namespace navd::test
