// The true trajectory: its analytic velocity, acceleration and body rate are
// the derivatives of its position and attitude, and the built-in scenarios
// have the shape they promise.
#include "core/units.h"
#include "tools/sim/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "filter/earth.h"
#include "filter/rotation.h"
#include "tools/sim/scenario.h"

namespace navd::sim {
namespace {

Eigen::Vector3d local_rpy(const TruthState& s) {
  const Geodetic g = earth::ecef_to_geodetic(s.r_e_m);
  return C_b_n_to_euler(earth::C_n_e(g.lat_rad, g.lon_rad).transpose() * s.C_b_e);
}

// Fourth-order central difference of f at t with step h.
template <class F>
Eigen::Vector3d derivative(F f, double t, double h) {
  return (-f(t + 2 * h) + 8.0 * f(t + h) - 8.0 * f(t - h) + f(t - 2 * h)) / (12.0 * h);
}

TEST(Trajectory, AnalyticDerivativesMatchNumericalDifferentiation) {
  const Trajectory traj(load_scenario("van").motion);
  const auto p_n0 = [&](double t) { return traj.at(t).p_n0_m; };
  const auto v_n0 = [&](double t) { return traj.at(t).v_n0_mps; };
  const auto r_e = [&](double t) { return traj.at(t).r_e_m; };
  const auto v_e = [&](double t) { return traj.at(t).v_e_mps; };
  double max_dv = 0, max_da = 0, max_dw = 0, max_dve = 0, max_dae = 0, max_a = 0;
  for (double t = 0.05; t < 600.0; t += 0.173) {
    const TruthState s = traj.at(t);
    max_dv = std::max(max_dv, (derivative(p_n0, t, 1e-3) - s.v_n0_mps).norm());
    max_da = std::max(max_da, (derivative(v_n0, t, 1e-3) - s.a_n0_mps2).norm());
    // ECEF coordinates of 6e6 m lose digits in the difference: a longer step.
    max_dve = std::max(max_dve, (derivative(r_e, t, 1e-2) - s.v_e_mps).norm());
    max_dae = std::max(max_dae, (derivative(v_e, t, 1e-3) - s.a_e_mps2).norm());
    // C_b(t+h) = C_b(t-h) Exp(2h w) to second order, w in body axes at t.
    const double h = 5e-4;
    const Eigen::Vector3d w =
        rot_log(traj.at(t - h).C_b_n0.transpose() * traj.at(t + h).C_b_n0) / (2 * h);
    max_dw = std::max(max_dw, (w - s.w_eb_b_radps).norm());
    max_a = std::max(max_a, s.a_n0_mps2.norm());
  }
  EXPECT_LT(max_dv, 5e-9);  // rounding of positions of ~1 km in the difference
  EXPECT_LT(max_da, 1e-8);
  EXPECT_LT(max_dve, 1e-6);
  EXPECT_LT(max_dae, 1e-8);
  EXPECT_LT(max_dw, 5e-8);
  EXPECT_GT(max_a, 3.0);  // the samples do cover the dynamics
}

TEST(Trajectory, PositionIsTheIntegralOfVelocity) {
  const Trajectory traj(load_scenario("van").motion);
  // Composite Simpson over 600 s at 5 ms, independent of the quadrature inside.
  const double h = 0.005;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double max_err = 0.0;
  Eigen::Vector3d v0 = traj.at(0.0).v_n0_mps;
  for (int k = 0; k < 120000; ++k) {
    const double t = k * h;
    const Eigen::Vector3d vm = traj.at(t + 0.5 * h).v_n0_mps;
    const TruthState s1 = traj.at(t + h);
    p += h / 6.0 * (v0 + 4.0 * vm + s1.v_n0_mps);
    v0 = s1.v_n0_mps;
    max_err = std::max(max_err, (p - s1.p_n0_m).norm());
  }
  EXPECT_LT(max_err, 1e-7);
  EXPECT_GT(p.norm(), 100.0);
}

TEST(Trajectory, AfterTheMotionTheVehicleHoldsItsFinalVelocity) {
  Motion m = load_scenario("van").motion;
  m.segments.resize(3);  // ends driving straight at 10 m/s
  const Trajectory traj(m);
  const double end = traj.motion_duration_s();
  const TruthState a = traj.at(end), b = traj.at(end + 10.0);
  EXPECT_NEAR(a.v_n0_mps.norm(), 10.0, 1e-12);
  EXPECT_LT((b.p_n0_m - a.p_n0_m - 10.0 * a.v_n0_mps).norm(), 1e-9);
  EXPECT_LT(b.a_n0_mps2.norm(), 1e-12);
}

TEST(Trajectory, VanScenarioHasItsShape) {
  const Scenario sc = load_scenario("van");
  const Trajectory traj(sc.motion);
  EXPECT_DOUBLE_EQ(traj.motion_duration_s(), 600.0);
  const double h0 = sc.motion.origin.h_m;
  double t_move = -1, t_turn = -1, max_rate = 0, min_rate = 0, max_dh = 0, min_long_acc = 0;
  double max_speed = 0, max_lateral_b = 0, max_vertical_b = 0, max_dive_b = 0, yaw_left = 0,
         yaw_right = 0;
  const double dt = 0.01;
  for (double t = 0.0; t <= 600.0; t += dt) {
    const TruthState s = traj.at(t);
    const double speed = s.v_n0_mps.norm();
    if (t < 60.0) {
      ASSERT_LT(speed, 1e-12) << "t = " << t;
    }
    if (t_move < 0 && speed > 1e-6) t_move = t;
    const double rate = s.w_eb_b_radps.z();
    if (t_turn < 0 && std::abs(rate) > 2.0 * kDegToRad) t_turn = t;
    max_rate = std::max(max_rate, rate);
    min_rate = std::min(min_rate, rate);
    (rate > 0 ? yaw_right : yaw_left) += rate * dt;
    max_dh = std::max(max_dh, std::abs(earth::ecef_to_geodetic(s.r_e_m).h_m - h0));
    max_speed = std::max(max_speed, speed);
    if (speed > 0.5) min_long_acc = std::min(min_long_acc, s.a_n0_mps2.dot(s.v_n0_mps) / speed);
    const Eigen::Vector3d v_b = s.C_b_n0.transpose() * s.v_n0_mps;
    // Exactly along body x, but for the brake's dive with roll (313-320 s).
    const bool diving = t > 313.0 && t < 320.0;
    max_lateral_b = std::max(max_lateral_b, std::abs(v_b.y()) * (diving ? 0.0 : 1.0));
    max_vertical_b = std::max(max_vertical_b, std::abs(v_b.z()) * (diving ? 0.0 : 1.0));
    max_dive_b = std::max(max_dive_b, v_b.tail<2>().norm());
  }
  EXPECT_NEAR(t_move, 60.0, 0.15);
  EXPECT_LT(t_turn - t_move, 20.0);
  EXPECT_GT(yaw_right, 4.0 * M_PI);  // at least two right circles' worth
  EXPECT_LT(yaw_left, -4.0 * M_PI);
  EXPECT_GT(max_rate, 10.0 * kDegToRad);
  EXPECT_LT(min_rate, -10.0 * kDegToRad);
  EXPECT_LT(max_dh, 5.0);
  EXPECT_GT(max_dh, 1.0);  // the hill is there
  EXPECT_NEAR(max_speed, 15.0, 0.1);
  EXPECT_NEAR(min_long_acc, -6.0, 0.3);  // the hard brake
  EXPECT_LT(max_lateral_b, 1e-9);        // no sideslip: the non-holonomic constraint holds
  EXPECT_LT(max_vertical_b, 1e-9);
  EXPECT_LT(max_dive_b, 12.0 * std::sin(1.5 * kDegToRad));
  const TruthState end = traj.at(600.0);
  EXPECT_LT(end.v_n0_mps.norm(), 1e-12);
  EXPECT_NEAR(local_rpy(end).y(), 3.0 * kDegToRad, 0.05 * kDegToRad);  // parked on the ramp
  EXPECT_NEAR(local_rpy(end).x(), 0.0, 0.05 * kDegToRad);
}

TEST(Trajectory, StaticScenarioVisitsTheThreeAttitudes) {
  const Trajectory traj(load_scenario("static").motion);
  const struct {
    double t, roll_deg, pitch_deg;
  } visits[] = {{10.0, 0.0, 0.0},    {170.0, 0.0, 0.0},   {210.0, -30.0, 0.0},
                {370.0, -30.0, 0.0}, {410.0, 0.0, -30.0}, {575.0, 0.0, -30.0}};
  for (const auto& v : visits) {
    const TruthState s = traj.at(v.t);
    EXPECT_NEAR(local_rpy(s).x(), v.roll_deg * kDegToRad, 1e-9) << "t = " << v.t;
    EXPECT_NEAR(local_rpy(s).y(), v.pitch_deg * kDegToRad, 1e-9) << "t = " << v.t;
    EXPECT_LT(s.w_eb_b_radps.norm(), 1e-15) << "t = " << v.t;
  }
  for (double t = 0.0; t <= traj.motion_duration_s(); t += 0.5) {
    ASSERT_LT(traj.at(t).v_n0_mps.norm(), 1e-15);
  }
}

TEST(Trajectory, ImuCentreAtRestSensesGravityAndEarthRotation) {
  const Trajectory traj(load_scenario("static").motion);
  const TruthState s = traj.at(300.0);  // roll -30 deg
  const Geodetic g = earth::ecef_to_geodetic(s.r_e_m);
  const Eigen::Matrix3d C_e_b = s.C_b_e.transpose();
  EXPECT_LT((s.f_b_mps2() + C_e_b * earth::gravity_e(s.r_e_m)).norm(), 1e-12);
  EXPECT_NEAR(s.f_b_mps2().norm(), 9.8128, 2e-3);  // normal gravity at 52 N
  EXPECT_LT((s.w_ib_b_radps() - C_e_b * earth::omega_ie_e()).norm(), 1e-18);
  EXPECT_NEAR(g.lat_rad, 52.0 * kDegToRad, 1e-12);
}

}  // namespace
}  // namespace navd::sim
