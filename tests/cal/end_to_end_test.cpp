// End to end, as in the paper (sec. 3.2, Fig. 8): the magnetometer calibrated
// from a simulated drive in circles (`navtool cal mag`), loaded with
// `navtool run --mag-cal` on the van drive with the GPS off after the 60 s
// alignment at rest. The levelled compass on the van's magnetometer, about
// 10 deg off without a calibration, and the filter's heading (which absorbs
// part of the distortion in its magnetometer bias states, so it is off by a
// few degrees, not 10) both fall to at most 0.3 deg RMS; the filter's stays
// within 0.3 deg throughout, the compass within the vehicle case's 0.5 deg.
#include <gtest/gtest.h>

#include <fstream>

#include "config/config_loader.h"
#include "core/time.h"
#include "core/units.h"
#include "filter/rotation.h"
#include "geodesy/wgs84.h"
#include "io/nav_csv.h"
#include "tests/cal/cal_fixtures.h"
#include "tools/post/eval.h"
#include "tools/sim/scenario.h"
#include "tools/sim/sim_writer.h"
#include "tools/sim/simulator.h"

namespace navd::test {
namespace {

// gps.csv without the fixes after t_end_s.
void keep_gps_until(const std::string& in, const std::string& out, double t_end_s) {
  std::ifstream src(in);
  std::ofstream dst(out);
  std::string line;
  while (std::getline(src, line)) {
    if (!line.empty() && line[0] != '#' && std::isdigit(static_cast<unsigned char>(line[0])) &&
        std::stod(line) >= t_end_s)
      continue;
    dst << line << "\n";
  }
}

post::ComponentStats heading_error(const std::string& dir, const std::string& solution) {
  const io::NavTable truth = io::read_nav_csv(dir + "/truth.csv").data;
  const io::NavTable sol = io::read_nav_csv(solution).data;
  return post::evaluate(truth, sol, 120.0).stats[8];
}

// The van's mag.csv with the true attitude of every sample, from 120 s.
void write_mag_with_attitude(const sim::Simulation& sim, const std::string& path) {
  std::ofstream out(path);
  out.precision(12);
  out << "t_s,mag_x_nT,mag_y_nT,mag_z_nT,roll_deg,pitch_deg,heading_deg\n";
  const std::int64_t dt_ns = sim.truth[1].t_ns - sim.truth[0].t_ns;
  for (const MagSample& m : sim.mag) {
    if (m.t_ns < s_to_ns(120.0)) continue;
    const NavState& t = sim.truth[static_cast<std::size_t>((m.t_ns - sim.truth[0].t_ns) / dt_ns)];
    const Geodetic g = earth::ecef_to_geodetic(t.r_e_m);
    const Eigen::Vector3d rpy =
        C_b_n_to_euler(earth::C_n_e(g.lat_rad, g.lon_rad).transpose() * t.q_b_e.toRotationMatrix()) *
        kRadToDeg;
    out << ns_to_s(m.t_ns) << ',' << m.B_m_nT.x() << ',' << m.B_m_nT.y() << ',' << m.B_m_nT.z() << ','
        << rpy.x() << ',' << rpy.y() << ',' << rpy.z() << '\n';
  }
}

TEST(CalEndToEnd, CarCircleCalibrationFixesTheVanHeadingWithoutGps) {
  const std::string d = out_dir("e2e"), car = scenario_dir("cal-mag-car");
  const sim::Simulation van = sim::simulate(sim::load_scenario("van"), 1);
  sim::write_simulation(van, d);
  keep_gps_until(d + "/gps.csv", d + "/gps_align.csv", 60.0);
  NavdConfig cfg = load_config(d + "/navd.toml");
  cfg.filter.mag.hard_iron_nT.setZero();
  cfg.filter.mag.soft_iron.setIdentity();
  std::ofstream(d + "/uncalibrated.toml") << to_toml(cfg);

  const CommandResult fit = navtool("cal mag --in " + car +
                                    "/mag.csv --lat-deg 52 --lon-deg 4.37 --h-m 45 "
                                    "--date 2026.95 --out " +
                                    d + "/car_mag.toml");
  ASSERT_EQ(fit.status, 0) << fit.output;
  const std::string run = "run --config " + d + "/uncalibrated.toml --imu " + d + "/imu.csv --gps " + d +
                          "/gps_align.csv --mag " + d + "/mag.csv";
  const CommandResult r0 = navtool(run + " --out " + d + "/uncal.csv");
  ASSERT_EQ(r0.status, 0) << r0.output;
  const CommandResult r1 = navtool(run + " --mag-cal " + d + "/car_mag.toml --out " + d + "/cal.csv");
  ASSERT_EQ(r1.status, 0) << r1.output;
  const post::ComponentStats before = heading_error(d, d + "/uncal.csv");
  const post::ComponentStats after = heading_error(d, d + "/cal.csv");
  write_mag_with_attitude(van, d + "/van_mag.csv");
  const CommandResult ap = navtool("cal apply --cal " + d + "/car_mag.toml --in " + d +
                                   "/van_mag.csv --out " + d + "/van_mag_cal.csv");
  ASSERT_EQ(ap.status, 0) << ap.output;
  const cal::CalCsv raw(d + "/van_mag.csv", {}), calibrated(d + "/van_mag_cal.csv", {});
  const HeadingError compass_before = compass_error(raw, columns3(raw, "mag_x_nT", "mag_y_nT", "mag_z_nT"));
  const HeadingError compass_after =
      compass_error(calibrated, columns3(calibrated, "mag_x_nT", "mag_y_nT", "mag_z_nT"));
  std::cout << "van heading error from 120 s (RMS / max, deg):\n"
            << "  compass, uncalibrated              " << compass_before.rms_deg << " / "
            << compass_before.max_deg << "\n  compass, calibrated from circles   " << compass_after.rms_deg
            << " / " << compass_after.max_deg << "\n  navtool run, GPS off after 60 s, uncalibrated "
            << before.rms << " / " << before.max_abs << "\n  navtool run, GPS off after 60 s, --mag-cal    "
            << after.rms << " / " << after.max_abs << "\n";
  EXPECT_GT(compass_before.max_deg, 8.0);
  EXPECT_LE(compass_after.rms_deg, 0.3);
  EXPECT_LT(compass_after.max_deg, 0.5) << "the issue's vehicle-case bound for the tilt-compensated heading";
  EXPECT_GT(before.rms, 1.0) << "the uncalibrated magnetometer must visibly mislead the filter";
  EXPECT_LE(after.rms, 0.3);
  EXPECT_LE(after.max_abs, 0.3);
}

}  // namespace
}  // namespace navd::test
