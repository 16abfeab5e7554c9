// Bad input to navtool cal: every case exits non-zero with a message that
// says what is missing, unidentifiable or wrong, and writes no file (so no
// NaN coefficient ever reaches one); outliers are named and left out, and the
// fit stays right.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/units.h"
#include "tests/cal/cal_fixtures.h"
#include "tools/cal/mag_fit.h"
#include "tools/cal/tables.h"
#include "tools/sim/cal_sim.h"

namespace navd::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

void write(const std::string& path, const std::vector<std::string>& v) {
  std::ofstream out(path);
  for (const auto& l : v) out << l << "\n";
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream in(line);
  for (std::string x; std::getline(in, x, ',');) f.push_back(x);
  return f;
}

std::string join(const std::vector<std::string>& f) {
  std::string s;
  for (const auto& x : f) s += (s.empty() ? "" : ",") + x;
  return s;
}

const std::string kTiltSite = " --lat-deg 52 --lon-deg 4.37 --h-m 45";

// Runs `navtool cal ARGS --out DIR/out.toml`: must fail, say `expected`, write nothing.
void expect_refused(const std::string& dir, const std::string& args, const std::string& expected) {
  const std::string out = dir + "/out.toml";
  const CommandResult r = navtool("cal " + args + " --out " + out);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << "expected '" << expected << "' in:\n" << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing may be written on bad input";
}

TEST(CalBadInput, TooFewPositions) {
  const std::string d = out_dir("few");
  std::vector<std::string> l = lines(scenario_dir("cal-tilt") + "/tilt.csv");
  l.resize(1 + 8 * 1000);  // header and 8 positions
  write(d + "/tilt.csv", l);
  expect_refused(d, "accel --in " + d + "/tilt.csv" + kTiltSite, "8 positions: equation 2 needs at least 13");
}

TEST(CalBadInput, AllRotationsAboutOneAxisAreADegenerateSet) {
  // The table only rolls: the x accelerometer never sees gravity.
  const std::string d = out_dir("degenerate");
  const drv::ImuCalibration cal = sim::true_imu_calibration();
  const drv::TriadPolynomial p(cal.accel, drv::kAccelTerms);
  std::ofstream out(d + "/tilt.csv");
  out << "roll_deg,pitch_deg,v_ax_V,v_ay_V,v_az_V\n";
  for (int k = 0; k < 24; ++k) {
    const double roll = -180.0 + 15.0 * k;
    Eigen::Vector3d v;
    ASSERT_TRUE(p.inverse(cal::specific_force_at_rest(sim::calibration_site(), roll * kDegToRad, 0.0), v));
    for (int s = 0; s < 50; ++s)  // a little deterministic noise, 100 uV
      out << roll << ",0," << v.x() + 1e-4 * std::sin(7.0 * s + k) << "," << v.y() + 1e-4 * std::cos(5.0 * s)
          << "," << v.z() + 1e-4 * std::sin(3.0 * s + 1) << "\n";
  }
  out.close();
  expect_refused(d, "accel --in " + d + "/tilt.csv" + kTiltSite,
                 "accelerometer x: the data cannot separate C1");
}

TEST(CalBadInput, ANaNAndAMissingColumnNameTheLineAndColumn) {
  const std::string d = out_dir("nan");
  std::vector<std::string> l = lines(scenario_dir("cal-tilt") + "/tilt.csv");
  l[1234] = "30,10,nan,0.1,0.2";
  write(d + "/tilt.csv", l);
  expect_refused(d, "accel --in " + d + "/tilt.csv" + kTiltSite,
                 "tilt.csv:1235: column v_ax_V: 'nan' is not a finite number");
  write(d + "/no_z.csv", {"roll_deg,pitch_deg,v_ax_V,v_ay_V", "0,0,0.1,0.2"});
  expect_refused(d, "accel --in " + d + "/no_z.csv" + kTiltSite, "v_az_V");
  write(d + "/mag.csv", {"t_s,mag_x_nT,mag_y_nT", "0,1,2"});
  expect_refused(d, "mag --in " + d + "/mag.csv --field-nT 49000", "mag_z_nT");
}

TEST(CalBadInput, OutlierSamplesAndPositionsAreNamedAndLeftOut) {
  const std::string d = out_dir("outliers");
  std::vector<std::string> l = lines(scenario_dir("cal-tilt") + "/tilt.csv");
  // A spike in one sample of position 3, and position 7 recorded with the
  // volts of position 8 (the table not where the file says).
  std::vector<std::string> f = split(l[1 + 3 * 1000 + 17]);
  f[2] = "2.9";
  l[1 + 3 * 1000 + 17] = join(f);
  for (int s = 0; s < 1000; ++s) {
    std::vector<std::string> p7 = split(l[1 + 7 * 1000 + s]);
    const std::vector<std::string> p8 = split(l[1 + 8 * 1000 + s]);
    for (int c = 2; c < 5; ++c) p7[c] = p8[c];
    l[1 + 7 * 1000 + s] = join(p7);
  }
  write(d + "/tilt.csv", l);
  const cal::InertialResult r = cal::calibrate_tilt_table(d + "/tilt.csv", sim::calibration_site());
  std::string notes;
  for (const std::string& m : r.messages) notes += m + "\n";
  EXPECT_NE(notes.find("1 of 1000 samples rejected as outliers"), std::string::npos) << notes;
  EXPECT_NE(notes.find("left out as an outlier"), std::string::npos) << notes;
  EXPECT_EQ(r.left_out.size(), 1u);
  EXPECT_EQ(r.positions.size(), 49u);
  const drv::ImuCalibration truth = sim::true_imu_calibration();
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(r.axes[i].paper.c(1), truth.accel[i].c[1], 3.0 * r.axes[i].paper.standard_error()(1));
}

TEST(CalBadInput, MagnetometerNotTurnedOrTooFewSamples) {
  const std::string d = out_dir("mag_bad");
  std::vector<std::string> few{"t_s,mag_x_nT,mag_y_nT,mag_z_nT"};
  for (int k = 0; k < 20; ++k)
    few.push_back(std::to_string(k) + "," + std::to_string(18000 + k) + ",100,45000");
  write(d + "/few.csv", few);
  expect_refused(d, "mag --in " + d + "/few.csv --field-nT 49000", "20 samples: need at least 50");
  std::vector<std::string> still{"t_s,mag_x_nT,mag_y_nT,mag_z_nT"};
  for (int k = 0; k < 500; ++k)
    still.push_back(std::to_string(k) + "," + std::to_string(18000 + 20 * std::sin(k)) + "," +
                    std::to_string(100 + 20 * std::cos(k)) + ",45000");
  write(d + "/still.csv", still);
  expect_refused(d, "mag --in " + d + "/still.csv --field-nT 49000", "hardly turned");
  std::vector<std::string> l = lines(scenario_dir("cal-mag") + "/mag.csv");
  l[40] = "3.9,inf,1,2,0,0,0";
  write(d + "/inf.csv", l);
  expect_refused(d, "mag --in " + d + "/inf.csv --field-nT 49000", "inf.csv:41: column mag_x_nT");
}

TEST(CalBadInput, ASiteCoordinateTheProcedureUsesIsRequired) {
  const std::string d = out_dir("site");
  const std::string tilt = scenario_dir("cal-tilt") + "/tilt.csv";
  expect_refused(d, "accel --in " + tilt + " --lat-deg 52", "--h-m: the site's height above the ellipsoid is required");
  expect_refused(d, "accel --in " + tilt + " --h-m 45", "--lat-deg: the site's latitude is required");
  expect_refused(d, "mag --in " + scenario_dir("cal-mag") + "/mag.csv --lat-deg 52 --h-m 45 --date 2026.95",
                 "--lon-deg: the site's longitude is required");
}

}  // namespace
}  // namespace navd::test
