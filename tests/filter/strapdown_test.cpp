#include "filter/strapdown.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "filter/earth.h"
#include "filter/output_predictor.h"
#include "filter/rotation.h"
#include "filter_fixtures.h"

namespace navd {
namespace {

using test::angle_between;

constexpr double kDt = 0.005;  // 200 Hz

NavState rest_state() {
  NavState s;
  const Geodetic delft{52.0116 * kDegToRad, 4.3571 * kDegToRad, 45.0};
  s.r_e_m = earth::geodetic_to_ecef(delft);
  const Eigen::Matrix3d C_b_n = euler_to_C_b_n(3.0 * kDegToRad, -2.0 * kDegToRad, 60.0 * kDegToRad);
  s.q_b_e = Eigen::Quaterniond(earth::C_n_e(delft.lat_rad, delft.lon_rad) * C_b_n);
  return s;
}

// A body at rest senses the Earth rate and the reaction to gravity:
// w_ib_b = C_e_b w_ie_e, f_b = -C_e_b g_e(r) (v = 0, so no Coriolis).
TEST(Strapdown, AtRestForOneHourStaysPut) {
  NavState s = rest_state();
  const NavState s0 = s;
  const Eigen::Matrix3d C_e_b = s0.q_b_e.toRotationMatrix().transpose();
  const Eigen::Vector3d w = C_e_b * earth::omega_ie_e();
  const Eigen::Vector3d f = -C_e_b * earth::gravity_e(s0.r_e_m);
  double max_dr = 0.0, max_att = 0.0;
  const int steps = 3600 * 200;
  for (int k = 0; k < steps; ++k) {
    strapdown_step(s, increment_from_rates(w, f, w, f, kDt));
    if (k % 2000 == 0) {
      max_dr = std::max(max_dr, (s.r_e_m - s0.r_e_m).norm());
      max_att =
          std::max(max_att, angle_between(s0.q_b_e.toRotationMatrix(), s.q_b_e.toRotationMatrix()));
    }
  }
  max_dr = std::max(max_dr, (s.r_e_m - s0.r_e_m).norm());
  max_att =
      std::max(max_att, angle_between(s0.q_b_e.toRotationMatrix(), s.q_b_e.toRotationMatrix()));
  std::printf("[ rest 1 h ] position drift %.2e m, velocity %.2e m/s, attitude drift %.2e rad\n",
              max_dr, s.v_e_mps.norm(), max_att);
  // What remains is rounding: ~1e-16 rad per quaternion product accumulates
  // to ~1e-10 rad of tilt, and position increments below the ECEF ulp
  // (~1e-9 m) are lost; measured 2.5 mm, 4.3e-6 m/s, < 1e-9 rad.
  EXPECT_LT(max_dr, 1e-2);
  EXPECT_LT(s.v_e_mps.norm(), 2e-5);
  EXPECT_LT(max_att, 1e-9);
  EXPECT_EQ(s.t_ns, s0.t_ns + static_cast<std::int64_t>(steps) * 5'000'000);
}

// A turntable at a fixed place: constant rate w relative to the Earth about
// a body axis, so C_b_e(t) = C_b_e(0) Exp(w t); the gyros also sense the
// Earth rate, w_ib_b(t) = w + C_e_b(t) w_ie, and f_b(t) = -C_e_b(t) g_e.
TEST(Strapdown, ConstantRateTurntableFollowsTheAnalyticAttitude) {
  NavState s = rest_state();
  const Eigen::Matrix3d C0 = s.q_b_e.toRotationMatrix();
  const Eigen::Vector3d w_eb_b = 10.0 * kDegToRad * Eigen::Vector3d(0.3, -0.5, 1.0).normalized();
  const Eigen::Vector3d g = earth::gravity_e(s.r_e_m);
  const auto C_at = [&](double t) { return Eigen::Matrix3d(C0 * rot_exp(w_eb_b * t)); };
  const auto w_at = [&](double t) {
    return Eigen::Vector3d(w_eb_b + C_at(t).transpose() * earth::omega_ie_e());
  };
  const auto f_at = [&](double t) { return Eigen::Vector3d(-C_at(t).transpose() * g); };
  const Eigen::Vector3d r0 = s.r_e_m;
  double max_att = 0.0;
  const int steps = 60 * 200;
  for (int k = 0; k < steps; ++k) {
    const double t0 = k * kDt, t1 = (k + 1) * kDt;
    strapdown_step(s, increment_from_rates(w_at(t0), f_at(t0), w_at(t1), f_at(t1), kDt));
    max_att = std::max(max_att, angle_between(C_at(t1), s.q_b_e.toRotationMatrix()));
  }
  // Rates taken as linear over an interval integrate a specific force that
  // turns with the body to within (1/12) w x (w x f) dt^3 per step: a constant
  // acceleration error in ECEF, so the position drifts by a t^2 / 2.
  const Eigen::Vector3d w_e = C0 * w_eb_b;
  const double a = w_e.cross(w_e.cross(-g)).norm() / 12.0 * kDt * kDt;
  const double predicted = 0.5 * a * 60.0 * 60.0;
  const double drift = (s.r_e_m - r0).norm();
  std::printf(
      "[ turntable 60 s ] attitude error %.2e rad, position drift %.2e m (predicted %.2e m)\n",
      max_att, drift, predicted);
  EXPECT_LT(max_att, 1e-9);
  EXPECT_LT(drift, 1.2 * predicted);
}

// Classic coning (Savage 1998): the body-to-inertial quaternion
// q(t) = [cos(b/2), sin(b/2) cos(W t), sin(b/2) sin(W t), 0] has body rate
// w(t) = W [-sin b sin(W t), sin b cos(W t), -(1 - cos b)]; its attitude
// drifts in a strapdown without coning compensation.
struct Coning {
  double beta = 1.0 * kDegToRad;
  double W = 2.0 * M_PI * 2.0;  // 2 Hz coning
  Eigen::Matrix3d C0;           // C_b_e at t = 0 before the coning

  Eigen::Matrix3d C_b_i(double t) const {
    const double c = std::cos(beta / 2), s = std::sin(beta / 2);
    return C0 *
           Eigen::Quaterniond(c, s * std::cos(W * t), s * std::sin(W * t), 0.0).toRotationMatrix();
  }
  // The ECEF frame turns at w_ie relative to inertial space.
  Eigen::Matrix3d C_b_e(double t) const { return rot_exp(-earth::omega_ie_e() * t) * C_b_i(t); }
  Eigen::Vector3d rate(double t) const {
    return W * Eigen::Vector3d(-std::sin(beta) * std::sin(W * t), std::sin(beta) * std::cos(W * t),
                               -(1.0 - std::cos(beta)));
  }
  // Integral of the body rate over (t0, t1]: the gyro's delta-angle.
  Eigen::Vector3d dtheta(double t0, double t1) const {
    return Eigen::Vector3d(std::sin(beta) * (std::cos(W * t1) - std::cos(W * t0)),
                           std::sin(beta) * (std::sin(W * t1) - std::sin(W * t0)),
                           -W * (1.0 - std::cos(beta)) * (t1 - t0));
  }
};

TEST(Strapdown, ConingFixtureRateIsTheDerivativeOfItsAttitude) {
  Coning c;
  c.C0 = Eigen::Matrix3d::Identity();
  for (double t : {0.0, 0.1, 0.37}) {
    const double h = 1e-6;
    const Eigen::Vector3d w = rot_log(c.C_b_i(t - h).transpose() * c.C_b_i(t + h)) / (2.0 * h);
    EXPECT_LT((w - c.rate(t)).norm(), 1e-8);
  }
}

TEST(Strapdown, ConingCompensationReducesAttitudeErrorOfClassicConing) {
  Coning c;
  c.C0 = rest_state().q_b_e.toRotationMatrix();
  NavState comp, plain;
  comp.q_b_e = plain.q_b_e = Eigen::Quaterniond(c.C_b_e(0.0));
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev = c.dtheta(-kDt, 0.0);
  const int steps = 60 * 200;
  for (int k = 0; k < steps; ++k) {
    const Eigen::Vector3d dth = c.dtheta(k * kDt, (k + 1) * kDt);
    strapdown_step(comp, increment_from_deltas(prev, zero, dth, zero, kDt));
    ImuIncrement raw;
    raw.dt_s = kDt;
    raw.dphi_b_rad = dth;
    strapdown_step(plain, raw);
    prev = dth;
  }
  const Eigen::Matrix3d truth = c.C_b_e(steps * kDt);
  const double err_comp = angle_between(truth, comp.q_b_e.toRotationMatrix());
  const double err_plain = angle_between(truth, plain.q_b_e.toRotationMatrix());
  std::printf("[ coning 60 s ] attitude error %.2e rad compensated, %.2e rad uncompensated\n",
              err_comp, err_plain);
  EXPECT_LT(err_comp, err_plain / 100.0);
  EXPECT_LT(err_comp, 1e-7);
}

TEST(Strapdown, RateIncrementsCarryTheConingTermOfLinearRates) {
  // For rates that vary linearly the coning term (1/12) w0 x w1 dt^2 is exact
  // to second order; compare with a fine integration of q' = q w / 2.
  const Eigen::Vector3d w0(0.8, -0.3, 0.5), w1(-0.4, 0.9, 0.6);
  const double dt = 0.02;
  Eigen::Matrix3d C = Eigen::Matrix3d::Identity();
  const int sub = 20000;
  for (int i = 0; i < sub; ++i) {
    const double t = (i + 0.5) / sub;
    C = C * rot_exp((w0 + t * (w1 - w0)) * dt / sub);
  }
  const ImuIncrement inc =
      increment_from_rates(w0, Eigen::Vector3d::Zero(), w1, Eigen::Vector3d::Zero(), dt);
  const double err = rot_log(rot_exp(inc.dphi_b_rad).transpose() * C).norm();
  const double err_no_coning = rot_log(rot_exp(0.5 * (w0 + w1) * dt).transpose() * C).norm();
  EXPECT_LT(err, err_no_coning / 50.0);
}

// 1e6 steps of a body tumbling at a few rad/s: the attitude quaternion stays
// a unit quaternion to rounding.
TEST(Strapdown, QuaternionStaysNormalisedOverAMillionTumblingSteps) {
  NavState s = rest_state();
  double worst = 0.0;
  Eigen::Vector3d w_prev(1.5, 0.5, 0.2), f_prev = Eigen::Vector3d::Zero();
  for (int k = 1; k <= 1'000'000; ++k) {
    const double t = k * kDt;
    const Eigen::Vector3d w(1.5 * std::cos(0.7 * t), -2.0 * std::cos(0.3 * t) + 2.5,
                            3.0 * std::sin(1.1 * t + 0.2));
    // Hold the body roughly at rest so that it stays near the surface.
    const Eigen::Vector3d f = -(s.q_b_e.conjugate() * earth::gravity_e(s.r_e_m));
    strapdown_step(s, increment_from_rates(w_prev, f_prev, w, f, kDt));
    worst = std::max(worst, std::fabs(s.q_b_e.norm() - 1.0));
    w_prev = w;
    f_prev = f;
  }
  std::printf("[ tumbling 1e6 steps ] max | |q| - 1 | = %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace navd

namespace navd {
namespace {

// Samples of a yaw rate ramping up, w(t) = a t, as a MEMS part with an output
// filter (or a simulator averaging its truth) delivers them: the mean over
// the interval before each stamp, or after it. The rotation of an interval
// is exactly the sample's mean times dt when integrated under the matching
// imu.sample_timing, and off by a dt^2 / 2 when taken as instantaneous.
TEST(SampleTiming, MeanRatesIntegrateExactlyUnderTheirConvention) {
  const double a = 2.0, dt = 0.01, t1 = 1.0, t0 = t1 - dt;
  const double angle = 0.5 * a * (t1 * t1 - t0 * t0);  // exact rotation over (t0, t1]
  const auto sample = [](double t, double w) {
    ImuSample s;
    s.t_ns = s_to_ns(t);
    s.w_ib_b_radps = Eigen::Vector3d(0.0, 0.0, w);
    return s;
  };
  const auto rotation = [&](SampleTiming timing, const ImuSample& prev, const ImuSample& cur) {
    ImuConfig cfg;
    cfg.sample_timing = timing;
    const StateLayout L(StateSelection{});
    const ImuCorrector imu(cfg, L);
    return imu_increment(imu, FilterState{}, prev, cur).dphi_b_rad.z();
  };
  const double mean_before_t0 = a * (t0 - dt / 2), mean_before_t1 = a * (t1 - dt / 2);
  const ImuSample b0 = sample(t0, mean_before_t0), b1 = sample(t1, mean_before_t1);
  EXPECT_NEAR(rotation(SampleTiming::MeanBefore, b0, b1), angle, 1e-15);
  EXPECT_NEAR(rotation(SampleTiming::Instant, b0, b1), angle - a * dt * dt / 2, 1e-15);
  const ImuSample f0 = sample(t0, a * (t0 + dt / 2)), f1 = sample(t1, a * (t1 + dt / 2));
  EXPECT_NEAR(rotation(SampleTiming::MeanAfter, f0, f1), angle, 1e-15);
  // Instantaneous samples of the ramp stay exact under instant.
  EXPECT_NEAR(rotation(SampleTiming::Instant, sample(t0, a * t0), sample(t1, a * t1)), angle, 1e-15);
}

}  // namespace
}  // namespace navd
