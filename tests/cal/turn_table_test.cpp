// Turn table (equation 3): the product of the two axes that never turn with
// the gyro's own (C11, q r for the p gyro) cannot be told from the other
// terms on single-axis turns and is reported and fixed at zero; everything
// fitted comes back within 3 standard errors (C9 and C10 only through the
// ADC cross-coupling of the turning axis into the others); the paper's model
// beats scale-and-bias.
#include <gtest/gtest.h>

#include "tests/cal/cal_fixtures.h"
#include "tools/cal/tables.h"
#include "tools/sim/cal_sim.h"

namespace navd::test {
namespace {

TEST(TurnTable, FixesTheUnexcitableCrossProductsAndRecoversTheRest) {
  const cal::InertialResult r =
      cal::calibrate_turn_table(scenario_dir("cal-turn") + "/turn.csv", sim::calibration_site().lat_rad);
  std::cout << cal::describe(r);
  const drv::ImuCalibration truth = sim::true_imu_calibration();
  const std::vector<std::string> names = cal::term_names(cal::Sensor::Gyro);
  for (int i = 0; i < 3; ++i) {
    const cal::LinearFit& f = r.axes[i].paper;
    const Eigen::VectorXd se = f.standard_error();
    for (std::size_t j = 0; j < names.size(); ++j) {
      const auto k = static_cast<Eigen::Index>(j);
      if (names[j] == "C11") {
        EXPECT_FALSE(f.fitted[j]) << "axis " << i;
      }
      if (f.fitted[j]) {
        EXPECT_LE(std::abs(f.c(k) - truth.gyro[i].c[j]), 3.0 * se(k))
            << "axis " << i << " " << names[j] << ": " << f.c(k) << " +- " << se(k);
      } else {
        EXPECT_EQ(f.c(k), 0.0);
      }
    }
    EXPECT_LT(20.0 * f.rms(), r.axes[i].mfr.rms()) << "axis " << i;
  }
  int said = 0;
  for (const std::string& m : r.messages) said += m.find("C11 not identifiable") != std::string::npos ? 1 : 0;
  EXPECT_EQ(said, 3) << "the report names the fixed coefficient of every axis";
}

TEST(TurnTable, HeldBackRatesThroughCalApply) {
  const std::string d = out_dir("turn"), s = scenario_dir("cal-turn");
  const CommandResult fit = navtool("cal gyro --in " + s + "/turn.csv --lat-deg 52 --out " + d + "/cal.toml");
  ASSERT_EQ(fit.status, 0) << fit.output;
  const CommandResult ap =
      navtool("cal apply --cal " + d + "/cal.toml --in " + s + "/turn_check.csv --out " + d + "/check.csv");
  ASSERT_EQ(ap.status, 0) << ap.output;
  const cal::CalCsv out(d + "/check.csv", {"axis", "rate_dps"});
  const double rms = rms_error(columns3(out, "gyro_x_radps", "gyro_y_radps", "gyro_z_radps"),
                               columns3(out, "true_w_x_radps", "true_w_y_radps", "true_w_z_radps"));
  std::cout << "held-back rate error RMS: " << rms << " rad/s\n";
  EXPECT_LT(rms, 1e-3);
}

}  // namespace
}  // namespace navd::test
