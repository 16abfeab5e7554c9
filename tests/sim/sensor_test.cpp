// The sensor models: noise and bias statistics match the configured levels
// (within sampling error), the error-free mode is exact, the thermal bias
// follows the thermal model, and the magnetometer distortion is large enough
// to matter.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/units.h"
#include "filter/earth.h"
#include "runtime/magnetic_setup.h"
#include "filter/rotation.h"
#include "tools/sim/gps_model.h"
#include "tools/sim/imu_model.h"
#include "tools/sim/mag_model.h"
#include "tools/sim/scenario.h"
#include "tools/sim/trajectory.h"

namespace navd::sim {
namespace {


// Per-axis mean and standard deviation of a set of vectors.
struct Stats {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  int n = 0;
  void add(const Eigen::Vector3d& v) {
    sum += v;
    sum2 += v.cwiseProduct(v);
    ++n;
  }
  Eigen::Vector3d mean() const { return sum / n; }
  Eigen::Vector3d std() const {
    return (sum2 / n - mean().cwiseProduct(mean())).cwiseMax(0.0).cwiseSqrt() *
           std::sqrt(n / (n - 1.0));
  }
};

// Zero mean and std == expected, each within k standard errors of n_eff
// independent draws (1/sqrt(n) for the mean, 1/sqrt(2n) for the std).
void expect_std(const Stats& s, double expected, double k = 4.0, double n_eff = 0.0) {
  const double n = n_eff > 0.0 ? n_eff : s.n;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.std()(i) / expected, 1.0, k / std::sqrt(2.0 * n)) << "axis " << i;
    EXPECT_NEAR(s.mean()(i) / expected, 0.0, k / std::sqrt(n)) << "axis " << i;
  }
}

MagneticReference wmm() {
  FilterConfig c;
  return runtime::magnetic_reference(c);
}

TEST(ImuModel, WhiteNoiseMatchesArwAndVrw) {
  const Scenario sc = load_scenario("van");
  const Trajectory traj(sc.motion);
  ImuModel imu(sc.imu, sc.temperature, false, 7);
  Stats gyro, accel, temp;
  for (int k = 0; k <= 40000; ++k) {  // 200 s with the drive's dynamics
    const TruthState s = traj.at(50.0 + k / sc.imu.rate_hz);
    const ImuSample m = imu.sample(s);
    gyro.add(m.w_ib_b_radps - apply_gyro_errors(imu.errors(), s.w_ib_b_radps()));
    accel.add(m.f_b_mps2 - apply_accel_errors(imu.errors(), s.f_b_mps2()));
    temp.add(m.temp_a_C - imu.temperature_C());
  }
  const double sqrt_rate = std::sqrt(sc.imu.rate_hz);
  expect_std(gyro, 0.1 * kDegToRad / 60.0 * sqrt_rate);  // 0.1 deg/sqrt(h) at 200 Hz
  expect_std(accel, 0.05 / 60.0 * sqrt_rate);       // 0.05 m/s/sqrt(h)
  expect_std(temp, 0.05);
}

TEST(ImuModel, TurnOnBiasesAndEquationOneTermsHaveTheirSigmas) {
  ImuLevels l = load_scenario("van").imu;
  l.gyro_bias_instability_radps = l.accel_bias_instability_mps2 = 0.0;
  l.accel_scale_sigma = 300e-6;
  l.gyro_misalign_sigma = 200e-6;
  Stats bg, ba, sa, ag;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    ImuModel imu(l, TemperatureLevels{}, false, seed);
    imu.sample(TruthState{});
    bg.add(imu.errors().b_g_radps);
    ba.add(imu.errors().b_a_mps2);
    sa.add(imu.errors().s_a);
    ag.add(imu.errors().a_g.head<3>());
  }
  expect_std(bg, 1.0 * kDegToRad / 3600.0);
  expect_std(ba, 1e-3 * kG0_mps2);
  expect_std(sa, 300e-6);
  expect_std(ag, 200e-6);
}

TEST(ImuModel, BiasInstabilityIsGaussMarkovWithItsSteadyStateSigma) {
  ImuLevels l = load_scenario("van").imu;
  l.gyro_bias_radps = l.accel_bias_mps2 = 0.0;
  l.gyro_arw_rad_per_sqrts = l.accel_vrw_mps_per_sqrts = 0.0;
  l.bias_tau_s = 1.0;  // decorrelates quickly, so a long run samples the steady state
  l.rate_hz = 10.0;
  ImuModel imu(l, TemperatureLevels{}, false, 3);
  Stats bg;
  TruthState s;
  for (int k = 0; k < 20000; ++k) {
    s.t_s = k / l.rate_hz;
    imu.sample(s);
    bg.add(imu.errors().b_g_radps);
  }
  // Consecutive values are correlated (phi = exp(-0.1)): n_eff = n (1-phi)/(1+phi).
  const double phi = std::exp(-0.1);
  expect_std(bg, l.gyro_bias_instability_radps, 4.0, bg.n * (1 - phi) / (1 + phi));
}

TEST(ImuModel, ThermalBiasFollowsTheThermalModel) {
  const Scenario th = load_scenario("thermal");
  TemperatureLevels cold = th.temperature;
  cold.accel_coeff.setZero();
  ImuModel warm_imu(th.imu, th.temperature, false, 5), plain_imu(th.imu, cold, false, 5);
  const Trajectory traj(th.motion);
  for (double t = 0.0; t <= 600.0; t += 1.0 / th.imu.rate_hz) {
    const TruthState s = traj.at(t);
    warm_imu.sample(s);
    plain_imu.sample(s);
  }
  const double T_end = 20.0 + 30.0 * (1.0 - std::exp(-600.0 / 200.0));
  EXPECT_NEAR(warm_imu.temperature_C().x(), T_end, 1e-9);
  const Eigen::Vector3d b_T = warm_imu.errors().b_a_mps2 - plain_imu.errors().b_a_mps2;
  EXPECT_LT((b_T - warm_imu.thermal().bias(warm_imu.temperature_C())).norm(), 1e-15);
  EXPECT_GT(b_T.norm(), 5e-3);  // about 1 mg: visible against the 1 mg turn-on bias
  EXPECT_EQ(warm_imu.thermal().order, 3);
}

TEST(ImuModel, ErrorFreeModeOutputsTheTruth) {
  const Scenario th = load_scenario("thermal");
  const Trajectory traj(th.motion);
  ImuModel imu(th.imu, th.temperature, true, 1);
  for (double t : {0.0, 100.0, 314.0}) {
    const TruthState s = traj.at(t);
    const ImuSample m = imu.sample(s);
    EXPECT_EQ(m.w_ib_b_radps, s.w_ib_b_radps());
    EXPECT_EQ(m.f_b_mps2, s.f_b_mps2());
    EXPECT_EQ(m.temp_a_C, imu.temperature_C());
  }
}

TEST(GpsModel, NoiseMatchesSigmasAndTheAntennaMovesWithTheLeverArm) {
  const Scenario sc = load_scenario("van");
  const Trajectory traj(sc.motion);
  GpsModel gps(sc.gps, false, 11), exact(sc.gps, true, 11);
  Stats dr, dv;
  for (int k = 0; k <= 6000; ++k) {
    const TruthState s = traj.at(k / sc.gps.rate_hz);
    const GpsSample m = gps.sample(s), e = exact.sample(s);
    const Eigen::Matrix3d C_n_e = earth::C_n_e(e.lat_rad, e.lon_rad);
    const Eigen::Vector3d r = earth::geodetic_to_ecef({m.lat_rad, m.lon_rad, m.h_m});
    const Eigen::Vector3d r_true = earth::geodetic_to_ecef({e.lat_rad, e.lon_rad, e.h_m});
    const Eigen::Vector3d d = C_n_e.transpose() * (r - r_true);
    dr.add({d.x() / 0.02, d.y() / 0.02, d.z() / 0.04});
    dv.add(m.v_n_mps - e.v_n_mps);
    ASSERT_EQ(m.t_rx_ns - m.t_ns, 50000000);
    ASSERT_EQ(m.fix, GpsFix::RtkFixed);
    ASSERT_EQ(m.sigma_r_n_m, Eigen::Vector3d(0.02, 0.02, 0.04));
    // Exact antenna: IMU centre plus the rotated lever arm, velocity with w x l.
    ASSERT_LT((r_true - s.r_e_m - s.C_b_e * sc.gps.lever_arm_b_m).norm(), 1e-6);
    const Eigen::Vector3d v_a = s.v_e_mps + s.C_b_e * s.w_eb_b_radps.cross(sc.gps.lever_arm_b_m);
    ASSERT_LT((C_n_e * e.v_n_mps - v_a).norm(), 1e-9);
  }
  expect_std(dr, 1.0);
  expect_std(dv, 0.02);
}

TEST(MagModel, NoiseMatchesAndTheErrorFreeReadingIsTheTrueField) {
  const Scenario sc = load_scenario("van");
  const Trajectory traj(sc.motion);
  MagModel mag(sc.mag, false, wmm(), sc.decimal_year, 13),
      exact(sc.mag, true, wmm(), sc.decimal_year, 13);
  EXPECT_EQ(exact.model_error_n_nT(), Eigen::Vector3d::Zero());
  EXPECT_GT(mag.model_error_n_nT().norm(), 1.0);
  Stats noise;
  for (int k = 0; k <= 10000; ++k) {
    const TruthState s = traj.at(40.0 + k / sc.mag.rate_hz);
    const Geodetic g = earth::ecef_to_geodetic(s.r_e_m);
    const Eigen::Matrix3d C_b_n = earth::C_n_e(g.lat_rad, g.lon_rad).transpose() * s.C_b_e;
    const Eigen::Vector3d B_ref_b = C_b_n.transpose() * wmm().field_n_nT(g, sc.decimal_year);
    ASSERT_LT((exact.sample(s).B_m_nT - B_ref_b).norm(), 1e-6);
    const Eigen::Vector3d B_true_b = C_b_n.transpose() * mag.true_field_n_nT(g);
    noise.add(mag.sample(s).B_m_nT - sc.mag.soft_iron * B_true_b - sc.mag.hard_iron_nT);
  }
  expect_std(noise, 20.0);
}

TEST(MagModel, UncalibratedHeadingErrorIsAboutTenDegrees) {
  const Scenario sc = load_scenario("van");
  MagModel mag(sc.mag, false, wmm(), sc.decimal_year, 1);
  const Geodetic site = sc.motion.origin;
  const Eigen::Matrix3d C_n_e = earth::C_n_e(site.lat_rad, site.lon_rad);
  const Eigen::Vector3d B_n = mag.true_field_n_nT(site);
  const double true_dec = std::atan2(B_n.y(), B_n.x());
  double max_err = 0.0;
  for (double yaw = 0.0; yaw < 2 * M_PI; yaw += 5.0 * kDegToRad) {
    TruthState s;
    s.r_e_m = earth::geodetic_to_ecef(site);
    s.C_b_e = C_n_e * euler_to_C_b_n(0.0, 0.0, yaw);
    const Eigen::Vector3d B = mag.sample(s).B_m_nT;  // level: body = horizontal frame
    const double yaw_mag = wrap_pi(true_dec - std::atan2(B.y(), B.x()));
    max_err = std::max(max_err, std::abs(wrap_pi(yaw_mag - yaw)));
  }
  EXPECT_GT(max_err, 7.0 * kDegToRad);
  EXPECT_LT(max_err, 20.0 * kDegToRad);
}

}  // namespace
}  // namespace navd::sim
