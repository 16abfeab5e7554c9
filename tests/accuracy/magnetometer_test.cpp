// Heading from the magnetometer alone (GPS off, aligned at a configured
// position): the distorted magnetometer without its calibration gives a
// heading error near the paper's 10 degrees once no gate refuses it; with the
// true calibration, at most 0.3 degrees.
#include <gtest/gtest.h>

#include <iostream>

#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

double heading_rms_without_gps(const sim::Simulation& sim, NavdConfig cfg) {
  const Geodetic g = earth::ecef_to_geodetic(sim.truth.front().r_e_m);
  cfg.filter.align.has_initial_position = true;
  cfg.filter.align.initial_position_deg_deg_m = {g.lat_rad * 180.0 / M_PI, g.lon_rad * 180.0 / M_PI, g.h_m};
  cfg.filter.align.mode = AlignMode::Static;
  const Drive d = run_drive(sim, cfg, 120.0, {false, true});
  EXPECT_EQ(d.run.counters.gps_received, 0);
  return d.eval.stats[8].rms;
}

TEST(Magnetometer, HeadingFromTheMagnetometerAloneNeedsItsCalibration) {
  const sim::Simulation sim = sim::simulate(sim::load_scenario("van"), 1);
  NavdConfig calibrated = sim.config;
  NavdConfig uncalibrated = sim.config;
  uncalibrated.filter.mag.hard_iron_nT.setZero();
  uncalibrated.filter.mag.soft_iron.setIdentity();
  // Believed calibrated: no gate stops the distorted field, as in the paper,
  // where the uncalibrated magnetometer steered the heading 10 degrees off.
  uncalibrated.filter.mag.magnitude_gate_nT = 1e9;
  uncalibrated.filter.mag.dip_gate_rad = M_PI;
  uncalibrated.filter.mag.gate_probability = 1.0 - 1e-15;
  const double with_cal = heading_rms_without_gps(sim, calibrated);
  const double without_cal = heading_rms_without_gps(sim, uncalibrated);
  std::cout << "heading RMS from 120 s, GPS off: uncalibrated " << without_cal << " deg, calibrated " << with_cal
            << " deg\n";
  EXPECT_LE(with_cal, 0.3);
  EXPECT_GT(without_cal, 5.0);
  EXPECT_LT(without_cal, 20.0);
}

}  // namespace
}  // namespace navd::test
