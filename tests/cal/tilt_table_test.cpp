// Tilt table (equation 2): the coefficients the simulator used come back
// within 3 of their reported standard errors, the paper's model beats the
// manufacturer's on data with cross-coupling, and held-back positions come out
// of `navtool cal apply` within the 6e-4 m/s^2.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/cal/cal_fixtures.h"
#include "tools/cal/tables.h"
#include "tools/sim/cal_sim.h"

namespace navd::test {
namespace {

// Every fitted coefficient within 3 standard errors of the truth; returns how many were fitted.
int expect_recovered(const cal::InertialResult& r, const std::array<drv::AxisFit, 3>& truth) {
  const std::vector<std::string> names = cal::term_names(r.sensor);
  int fitted = 0;
  for (int i = 0; i < 3; ++i) {
    const cal::LinearFit& f = r.axes[i].paper;
    const Eigen::VectorXd se = f.standard_error();
    for (std::size_t j = 0; j < names.size(); ++j) {
      const auto k = static_cast<Eigen::Index>(j);
      if (!f.fitted[j]) continue;
      ++fitted;
      EXPECT_LE(std::abs(f.c(k) - truth[i].c[j]), 3.0 * se(k))
          << "axis " << i << " " << names[j] << ": " << f.c(k) << " +- " << se(k) << ", true "
          << truth[i].c[j];
    }
  }
  return fitted;
}

TEST(TiltTable, RecoversEveryIdentifiableCoefficientWithinThreeStandardErrors) {
  const cal::InertialResult r =
      cal::calibrate_tilt_table(scenario_dir("cal-tilt") + "/tilt.csv", sim::calibration_site());
  std::cout << cal::describe(r);
  EXPECT_EQ(r.positions.size(), 50u);
  EXPECT_GE(expect_recovered(r, sim::true_imu_calibration().accel), 33);
}

TEST(TiltTable, Equation2ResidualsAreFarBelowTheManufacturerModels) {
  const cal::InertialResult r =
      cal::calibrate_tilt_table(scenario_dir("cal-tilt") + "/tilt.csv", sim::calibration_site());
  for (int i = 0; i < 3; ++i) {
    std::cout << "axis " << i << ": paper " << r.axes[i].paper.rms() << ", manufacturer "
              << r.axes[i].mfr.rms() << " m/s^2\n";
    EXPECT_LT(20.0 * r.axes[i].paper.rms(), r.axes[i].mfr.rms()) << "axis " << i;
  }
}

TEST(TiltTable, HeldBackPositionsThroughCalApplyAreWithin6e4) {
  const std::string d = out_dir("tilt"), s = scenario_dir("cal-tilt");
  const CommandResult fit =
      navtool("cal accel --in " + s + "/tilt.csv --lat-deg 52 --lon-deg 4.37 --h-m 45 --plot " + d +
              "/plots --out " + d + "/cal.toml");
  ASSERT_EQ(fit.status, 0) << fit.output;
  EXPECT_NE(fit.output.find("condition number"), std::string::npos) << fit.output;
  std::ifstream png(d + "/plots/accel_residuals.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG") << "--plot writes the residuals as a PNG";
  const CommandResult ap =
      navtool("cal apply --cal " + d + "/cal.toml --in " + s + "/tilt_check.csv --out " + d + "/check.csv");
  ASSERT_EQ(ap.status, 0) << ap.output;
  const cal::CalCsv out(d + "/check.csv", {"roll_deg", "pitch_deg", "true_f_x_mps2"});
  const double rms = rms_error(columns3(out, "accel_x_mps2", "accel_y_mps2", "accel_z_mps2"),
                               columns3(out, "true_f_x_mps2", "true_f_y_mps2", "true_f_z_mps2"));
  std::cout << "held-back specific-force error RMS: " << rms << " m/s^2 over " << out.rows() << " samples\n";
  EXPECT_LT(rms, 6e-4);
  EXPECT_FALSE(out.has("v_ax_V")) << "the raw columns are replaced by the physical ones";
}

}  // namespace
}  // namespace navd::test
