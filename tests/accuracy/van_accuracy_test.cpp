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
  std::cout << post::format_table(d.eval) << post::run_summary(d.run) << "\n";
  const auto& s = d.eval.stats;
  EXPECT_LE(s[0].rms, 0.008) << "north position RMS (m)";
  EXPECT_LE(s[1].rms, 0.008) << "east position RMS (m)";
  EXPECT_LE(s[2].rms, 0.012) << "down position RMS (m)";
  for (int i = 3; i < 6; ++i) EXPECT_LE(s[i].rms, 0.005) << post::error_component_names()[i];
  EXPECT_LE(s[6].rms, 0.01) << "roll RMS (deg)";
  EXPECT_LE(s[7].rms, 0.01) << "pitch RMS (deg)";
  EXPECT_LE(s[8].rms, 0.04) << "heading RMS (deg)";
  EXPECT_EQ(d.run.counters.numerical_faults, 0);
  EXPECT_GT(d.eval.epochs.size(), 90000u) << "the 200 Hz solution from 120 s to 600 s";
}

}  // namespace
}  // namespace navd::test
