// The two-step magnetometer calibration: in 3-D the simulated distortion
// comes back within 3 standard errors and held-back samples point within
// 0.3 deg RMS of the true field; from a drive in circles the vertical scale
// is found unobservable and held, and the tilt-compensated heading of another
// drive falls from about 10 deg to below 0.5 deg.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/units.h"
#include "runtime/magnetic_setup.h"
#include "tests/cal/cal_fixtures.h"
#include "tools/cal/mag_fit.h"
#include "tools/sim/cal_sim.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

const std::string kSite = " --lat-deg 52 --lon-deg 4.37 --h-m 45 --date 2026.95";

Eigen::Vector3d reference_field() {
  return runtime::load_magnetic_model("wmm2025").field_n_nT(sim::calibration_site(),
                                                            sim::calibration_decimal_year());
}

double angle_rms_deg(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double ang = std::atan2(a[k].cross(b[k]).norm(), a[k].dot(b[k]));
    s += ang * ang;
  }
  return std::sqrt(s / static_cast<double>(a.size())) * kRadToDeg;
}

TEST(MagCal, ThreeDRotationsRecoverTheDistortionWithinThreeStandardErrors) {
  const cal::CalCsv in(scenario_dir("cal-mag") + "/mag.csv", {});
  const cal::MagFit f =
      cal::fit_magnetometer(columns3(in, "mag_x_nT", "mag_y_nT", "mag_z_nT"), reference_field().norm());
  std::cout << cal::describe(f);
  EXPECT_FALSE(f.flat);
  const sim::MagLevels truth;
  const Eigen::Matrix3d D = truth.soft_iron.inverse();
  const double tD[9] = {truth.hard_iron_nT(0),
                        truth.hard_iron_nT(1),
                        truth.hard_iron_nT(2),
                        D(0, 0),
                        D(0, 1),
                        D(0, 2),
                        D(1, 1),
                        D(1, 2),
                        D(2, 2)};
  const double got[9] = {f.b_nT(0), f.b_nT(1), f.b_nT(2), f.D(0, 0), f.D(0, 1),
                         f.D(0, 2), f.D(1, 1), f.D(1, 2), f.D(2, 2)};
  for (int k = 0; k < 9; ++k) {
    EXPECT_FALSE(f.held[k]) << cal::kMagParams[k];
    EXPECT_LE(std::abs(got[k] - tD[k]), 3.0 * std::sqrt(f.covariance(k, k)))
        << cal::kMagParams[k] << ": " << got[k] << " true " << tD[k];
  }
  EXPECT_LT(f.norm_rms_after_nT, 40.0);
  EXPECT_GT(f.norm_rms_before_nT, 1000.0);
}

TEST(MagCal, ThreeDHeldBackSamplesPointAtTheTrueFieldThroughCalApply) {
  const std::string d = out_dir("mag3d"), s = scenario_dir("cal-mag");
  const CommandResult fit = navtool("cal mag --in " + s + "/mag.csv" + kSite + " --out " + d + "/mag.toml");
  ASSERT_EQ(fit.status, 0) << fit.output;
  std::cout << fit.output;
  const CommandResult ap =
      navtool("cal apply --cal " + d + "/mag.toml --in " + s + "/mag_check.csv --out " + d + "/c.csv");
  ASSERT_EQ(ap.status, 0) << ap.output;
  const cal::CalCsv raw(s + "/mag_check.csv", {}), out(d + "/c.csv", {"t_s", "true_B_x_nT"});
  const auto truth = columns3(out, "true_B_x_nT", "true_B_y_nT", "true_B_z_nT");
  const double before = angle_rms_deg(columns3(raw, "mag_x_nT", "mag_y_nT", "mag_z_nT"), truth);
  const double after = angle_rms_deg(columns3(out, "mag_x_nT", "mag_y_nT", "mag_z_nT"), truth);
  std::cout << "angle to the true field, RMS: " << before << " deg raw, " << after << " deg calibrated\n";
  EXPECT_LT(after, 0.3);
  EXPECT_GT(before, 3.0);
}

TEST(MagCal, CarInCirclesIsDetectedAndTheVerticalScaleHeld) {
  const cal::CalCsv in(scenario_dir("cal-mag-car") + "/mag.csv", {});
  const cal::MagFit f =
      cal::fit_magnetometer(columns3(in, "mag_x_nT", "mag_y_nT", "mag_z_nT"), reference_field().norm());
  EXPECT_TRUE(f.flat);
  EXPECT_EQ(f.vertical, 2);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(f.held[k], k == 8) << cal::kMagParams[k];
  EXPECT_EQ(f.covariance.row(8).norm(), 0.0) << "a held term has no variance";
  char held[64];
  std::snprintf(held, sizeof held, "D_zz held at %.6f", f.D(2, 2));
  bool said = false;
  for (const std::string& m : f.messages) said = said || m.find(held) != std::string::npos;
  EXPECT_TRUE(said) << "the report says which term is held and at what: " << held;
}

TEST(MagCal, CarInCirclesHoldsTheVerticalScaleAndFixesTheHeading) {
  const std::string d = out_dir("magcar"), s = scenario_dir("cal-mag-car");
  const CommandResult fit = navtool("cal mag --in " + s + "/mag.csv" + kSite + " --out " + d + "/mag.toml");
  ASSERT_EQ(fit.status, 0) << fit.output;
  std::cout << fit.output;
  EXPECT_NE(fit.output.find("D_zz held at"), std::string::npos) << "says which term is held and at what";
  const CommandResult ap =
      navtool("cal apply --cal " + d + "/mag.toml --in " + s + "/mag_check.csv --out " + d + "/c.csv");
  ASSERT_EQ(ap.status, 0) << ap.output;
  const cal::CalCsv raw(s + "/mag_check.csv", {}), out(d + "/c.csv", {});
  const HeadingError before = compass_error(raw, columns3(raw, "mag_x_nT", "mag_y_nT", "mag_z_nT"));
  const HeadingError after = compass_error(out, columns3(out, "mag_x_nT", "mag_y_nT", "mag_z_nT"));
  std::cout << "tilt-compensated heading error on another drive (RMS / max): " << before.rms_deg << " / "
            << before.max_deg << " deg raw, " << after.rms_deg << " / " << after.max_deg
            << " deg calibrated\n";
  EXPECT_GT(before.max_deg, 8.0);
  EXPECT_LT(after.rms_deg, 0.5);
}

}  // namespace
}  // namespace navd::test
