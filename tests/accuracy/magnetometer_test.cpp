// Heading from the magnetometer alone, GPS off, on the van drive (the paper's
// sec. 3.2 and 4.3): the distorted magnetometer without its calibration is
// about 10 degrees off, as in the paper; with the true calibration, at most
// 0.3 degrees. Shown twice: as the levelled compass (navd's calibration and
// reference field, true roll and pitch), and as the filter's heading with the
// GPS off, aligned at a configured position.
#include <gtest/gtest.h>

#include <iostream>

#include "filter/fuse_mag.h"
#include "runtime/magnetic_setup.h"
#include "filter/rotation.h"
#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

struct HeadingError {
  double rms_deg = 0.0;
  double max_deg = 0.0;
};

// The compass against the truth, at every magnetometer sample from 120 s on.
HeadingError compass_error(const sim::Simulation& sim, const MagConfig& mag) {
  const MagneticReference ref = runtime::magnetic_reference(sim.config.filter);
  const Eigen::Matrix3d A = mag_calibration_matrix(mag);
  const std::int64_t dt_ns = sim.truth[1].t_ns - sim.truth[0].t_ns;
  HeadingError e;
  double sum = 0.0;
  int n = 0;
  for (const MagSample& m : sim.mag) {
    if (m.t_ns < s_to_ns(120.0)) continue;
    const NavState& t = sim.truth[static_cast<std::size_t>((m.t_ns - sim.truth[0].t_ns) / dt_ns)];
    EXPECT_EQ(t.t_ns, m.t_ns) << "magnetometer epochs fall on IMU epochs";
    const Geodetic g = earth::ecef_to_geodetic(t.r_e_m);
    const Eigen::Vector3d rpy =
        C_b_n_to_euler(earth::C_n_e(g.lat_rad, g.lon_rad).transpose() * t.q_b_e.toRotationMatrix());
    const double h = magnetic_heading_rad(A * (m.B_m_nT - mag.hard_iron_nT), rpy.x(), rpy.y(),
                                          ref.field_n_nT(g, sim.config.filter.decimal_year));
    const double err = wrap_pi(h - rpy.z()) * 180.0 / M_PI;
    sum += err * err;
    e.max_deg = std::max(e.max_deg, std::fabs(err));
    ++n;
  }
  e.rms_deg = std::sqrt(sum / n);
  return e;
}

HeadingError filter_error_without_gps(const sim::Simulation& sim, NavdConfig cfg) {
  const Geodetic g = earth::ecef_to_geodetic(sim.truth.front().r_e_m);
  cfg.filter.align.has_initial_position = true;
  cfg.filter.align.initial_position_deg_deg_m = {g.lat_rad * 180.0 / M_PI, g.lon_rad * 180.0 / M_PI, g.h_m};
  cfg.filter.align.mode = AlignMode::Static;
  const Drive d = run_drive(sim, cfg, 120.0, {false, true});
  EXPECT_EQ(d.run.counters.gps_received, 0);
  return {d.eval.stats[8].rms, d.eval.stats[8].max_abs};
}

TEST(Magnetometer, HeadingFromTheMagnetometerAloneNeedsItsCalibration) {
  const sim::Simulation sim = sim::simulate(sim::load_scenario("van"), 1);
  const MagConfig calibrated = sim.config.filter.mag;
  MagConfig uncalibrated = calibrated;
  uncalibrated.hard_iron_nT.setZero();
  uncalibrated.soft_iron.setIdentity();

  const HeadingError compass_cal = compass_error(sim, calibrated);
  const HeadingError compass_uncal = compass_error(sim, uncalibrated);
  NavdConfig cfg = sim.config;
  const HeadingError filter_cal = filter_error_without_gps(sim, cfg);
  cfg.filter.mag = uncalibrated;
  const HeadingError filter_uncal = filter_error_without_gps(sim, cfg);
  std::cout << "heading error from 120 s, GPS off (RMS / max, deg):\n"
            << "  compass, uncalibrated " << compass_uncal.rms_deg << " / " << compass_uncal.max_deg << "\n"
            << "  compass, calibrated   " << compass_cal.rms_deg << " / " << compass_cal.max_deg << "\n"
            << "  filter, uncalibrated  " << filter_uncal.rms_deg << " / " << filter_uncal.max_deg << "\n"
            << "  filter, calibrated    " << filter_cal.rms_deg << " / " << filter_cal.max_deg << "\n";
  EXPECT_GT(compass_uncal.max_deg, 8.0);
  EXPECT_LT(compass_uncal.max_deg, 14.0);
  EXPECT_LE(compass_cal.rms_deg, 0.3);
  EXPECT_LE(filter_cal.rms_deg, 0.3);
  EXPECT_LE(filter_cal.max_deg, 0.3);
  EXPECT_GT(filter_uncal.rms_deg, 1.0) << "the uncalibrated magnetometer must visibly mislead the filter";
}

}  // namespace
}  // namespace navd::test
