// Tilt table (equation 2): the coefficients the simulator used come back
// within 3 of their reported standard errors, the paper's model beats the
// manufacturer's on data with cross-coupling, and held-back positions come out
// of `navtool cal apply` within the 6e-4 m/s^2. Off 1 g (a vehicle's
// turns and brakes, which no tilt-table position has) the calibration holds
// within its own covariance, and on the van's card within 1e-3 m/s^2.
#include <gtest/gtest.h>

#include <fstream>

#include "core/units.h"
#include "filter/rotation.h"
#include "tests/cal/cal_fixtures.h"
#include "tools/cal/tables.h"
#include "tools/sim/cal_sim.h"
#include "tools/sim/scenario.h"
#include "tools/sim/sim_devices.h"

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

struct OffOneG {
  double rms_mps2 = 0.0;
  int beyond_3_sigma = 0;  // components off by more than 3 of the fit's prediction standard errors
  int inputs = 0;
};

// The fitted polynomial against the card's at specific forces of 0.7 to 1.3 g:
// the card's volts at 1 g tilted by up to 30 deg plus +-3 m/s^2 lateral or
// longitudinal, a 0.5 g brake, +-0.3 g vertical; the prediction's standard
// error from the fit's covariance (the volts taken as exact).
OffOneG off_one_g(const cal::InertialResult& r, const drv::ImuCalibration& card) {
  drv::ImuCalibration fit = card;
  cal::store(r, fit);
  const drv::TriadPolynomial truth(card.accel, drv::kAccelTerms), fitted(fit.accel, drv::kAccelTerms);
  const double g = 9.81;
  const std::vector<Eigen::Vector3d> a_n{{3, 0, 0}, {-3, 0, 0}, {0, 3, 0}, {0, -3, 0}, {-0.5 * g, 0, 0},
                                         {0, 0, 0.3 * g}, {0, 0, -0.3 * g}};
  OffOneG o;
  double sum = 0.0;
  for (const double roll_deg : {-30.0, 0.0, 30.0})
    for (const double pitch_deg : {-30.0, 0.0, 30.0})
      for (const Eigen::Vector3d& a : a_n) {
        const Eigen::Vector3d f =
            euler_to_C_b_n(roll_deg * kDegToRad, pitch_deg * kDegToRad, 0.0).transpose() * (Eigen::Vector3d(0, 0, -g) + a);
        Eigen::Vector3d v;
        EXPECT_TRUE(truth.inverse(f, v)) << f.transpose();
        const Eigen::Vector3d e = fitted(v) - f;
        sum += e.squaredNorm();
        o.inputs += 3;
        for (int i = 0; i < 3; ++i) {
          const drv::Monomials m = drv::equation2_monomials(v(i), v(drv::kOtherAxes[i][0]), v(drv::kOtherAxes[i][1]));
          const Eigen::Map<const Eigen::VectorXd> x(m.data(), drv::kPolyTerms);
          const double se = std::sqrt(x.dot(fit.accel[i].covariance * x));
          if (std::abs(e(i)) > 3.0 * se) ++o.beyond_3_sigma;
        }
      }
  o.rms_mps2 = std::sqrt(sum / o.inputs);
  return o;
}

// The weak direction 1 ~ u^2 + v^2 + w^2 held at C8 on every axis.
void expect_c8_held(const cal::InertialResult& r) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(r.axes[i].paper.fitted[8]) << "axis " << i;
    EXPECT_TRUE(r.axes[i].paper.fitted[0] && r.axes[i].paper.fitted[2] && r.axes[i].paper.fitted[6]) << "axis " << i;
  }
}

// cal-tilt's card has even cross-axis terms (C6, C8 = 2e-3, 1.5e-3 m/s^2/V^2)
// that no position at |f| = g can tell from C0 and C2: whatever is held, the
// output off 1 g carries C8 (g^2 - |f|^2) / C1^2, up to 6e-3 m/s^2 at 1.3 g.
// The fit must say so in its covariance and not add the noise of the weak
// direction on top (the fit of all 12 terms: 7.9e-3 m/s^2 RMS).
TEST(TiltTable, OffOneGTheErrorStaysWithinTheFitsCovariance) {
  const cal::InertialResult r =
      cal::calibrate_tilt_table(scenario_dir("cal-tilt") + "/tilt.csv", sim::calibration_site());
  expect_c8_held(r);
  const OffOneG o = off_one_g(r, sim::true_imu_calibration());
  std::cout << "off 1 g: error RMS " << o.rms_mps2 << " m/s^2, " << o.beyond_3_sigma << " of " << o.inputs
            << " components beyond 3 standard errors\n";
  EXPECT_EQ(o.beyond_3_sigma, 0);
  EXPECT_LT(o.rms_mps2, 4e-3);
}

// The van's card (the study's, docs/study.md): nearly linear, its even terms
// 1e-5 m/s^2/V^2. All 12 terms fitted gave C0 = 3.7 +- 1.3 m/s^2 (true 0.02)
// and 0.9 m/s^2 RMS off 1 g.
TEST(TiltTable, TheVanCardsTableHoldsOffOneGWithin1e3) {
  const drv::ImuCalibration card = sim::sim_calibration(sim::load_scenario("van"), ThermalModel{});
  const std::string d = out_dir("tilt-van");
  sim::simulate_calibration("cal-tilt", 1, d, &card);
  const cal::InertialResult r = cal::calibrate_tilt_table(d + "/tilt.csv", sim::calibration_site());
  for (const std::string& m : r.messages) std::cout << m << "\n";
  expect_c8_held(r);
  EXPECT_GE(expect_recovered(r, card.accel), 33);
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(r.axes[i].paper.standard_error()(0), 1e-3) << "axis " << i << ": C0's standard error";
  const OffOneG o = off_one_g(r, card);
  std::cout << "off 1 g: error RMS " << o.rms_mps2 << " m/s^2, " << o.beyond_3_sigma << " of " << o.inputs
            << " components beyond 3 standard errors\n";
  EXPECT_LT(o.rms_mps2, 1e-3);
  EXPECT_EQ(o.beyond_3_sigma, 0);
}

}  // namespace
}  // namespace navd::test
