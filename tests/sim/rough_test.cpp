// The rough sensors of the car-mems scenario (issue 10), each measured in
// the simulator's output the way a user or a filter would see it: the engine
// harmonics aliased at 100 Hz, the vibration level, the IMU-to-receiver time
// offset from the gyro and the GPS course, the accelerometer scale factors,
// the fix switching, overconfident sigmas, multipath, outages, dropped and
// jittered samples, the mounting and lever arm, the vehicle's sideslip and
// roll, and the three IMU timing conventions for rates and increments.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "config/config_loader.h"
#include "core/units.h"
#include "filter/earth.h"
#include "filter/rotation.h"
#include "tests/support/temp_dir.h"
#include "tools/sim/imu_clock.h"
#include "tools/sim/scenario.h"
#include "tools/sim/sim_writer.h"
#include "tools/sim/simulator.h"
#include "tools/sim/trajectory.h"

namespace navd::sim {
namespace {

Simulation car(std::uint64_t seed, double duration_s = 0.0) {
  return simulate(load_scenario("car-mems"), seed, duration_s);
}

// |periodogram|^2 of one IMU column at frequency f_hz over the samples with
// stamps in [t0, t1) (a direct DFT at the actual stamps).
double power(const std::vector<ImuSample>& imu, int column, double f_hz, double t0, double t1) {
  std::complex<double> sum = 0.0, mean = 0.0;
  std::size_t n = 0;
  for (const ImuSample& s : imu) {
    const double t = ns_to_s(s.t_ns);
    if (t < t0 || t >= t1) continue;
    mean += column < 3 ? s.w_ib_b_radps(column) : s.f_b_mps2(column - 3);
    ++n;
  }
  mean /= static_cast<double>(n);
  for (const ImuSample& s : imu) {
    const double t = ns_to_s(s.t_ns);
    if (t < t0 || t >= t1) continue;
    const double y = (column < 3 ? s.w_ib_b_radps(column) : s.f_b_mps2(column - 3)) - mean.real();
    sum += y * std::polar(1.0, -2.0 * M_PI * f_hz * t);
  }
  return std::norm(sum) / static_cast<double>(n);
}

// Where a tone of f_hz appears in data sampled at rate_hz without an anti-alias filter.
double aliased(double f_hz, double rate_hz) { return std::abs(f_hz - rate_hz * std::round(f_hz / rate_hz)); }

TEST(RoughSensors, EngineHarmonicsAppearAliasedInTheStaticMinute) {
  int aliased_seeds = 0;
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const Simulation s = car(seed, 58.0);
    const double f0 = s.drawn.engine_hz;
    ASSERT_GE(f0, 20.0);
    ASSERT_LE(f0, 30.0);
    for (const int column : {2, 5}) {  // gyro z, accel z
      // The strongest line of the spectrum between 0.5 and 50 Hz.
      double best_f = 0.0, best_p = 0.0;
      for (double f = 0.5; f < 50.0; f += 0.04) {
        const double p = power(s.imu, column, f, 1.0, 57.0);
        if (p > best_p) best_p = p, best_f = f;
      }
      const double a1 = aliased(f0, 100.0), a2 = aliased(2.0 * f0, 100.0);
      EXPECT_LT(std::min(std::abs(best_f - a1), std::abs(best_f - a2)), 0.05)
          << "seed " << seed << " column " << column << ": peak at " << best_f << " Hz, engine "
          << f0 << " Hz";
      // Both harmonics stand far above the floor, the second at its alias.
      const double floor = power(s.imu, column, 0.5 * (a1 + a2) + 1.3, 1.0, 57.0);
      EXPECT_GT(power(s.imu, column, a1, 1.0, 57.0), 30.0 * floor) << seed;
      EXPECT_GT(power(s.imu, column, a2, 1.0, 57.0), 30.0 * floor) << seed;
    }
    if (2.0 * f0 > 50.0) ++aliased_seeds;
  }
  // At least one seed's second harmonic lies above the 50 Hz Nyquist frequency
  // and was seen folded back to 100 - 2 f0.
  EXPECT_GE(aliased_seeds, 1);
}

// Per-sample standard deviation times sqrt(T) of a column over [t0, t1): the
// white-noise level a filter would have to assume.
double level(const std::vector<ImuSample>& imu, int column, double t0, double t1) {
  double n = 0, s1 = 0, s2 = 0;
  for (const ImuSample& x : imu) {
    const double t = ns_to_s(x.t_ns);
    if (t < t0 || t >= t1) continue;
    const double y = column < 3 ? x.w_ib_b_radps(column) : x.f_b_mps2(column - 3);
    n += 1, s1 += y, s2 += y * y;
  }
  return std::sqrt((s2 - s1 * s1 / n) / (n - 1) * 0.01);
}

TEST(RoughSensors, VibrationIsThirtyTimesTheDatasheetAtRestAndGrowsWithSpeed) {
  const Simulation s = car(4);
  const Scenario& sc = s.scenario;
  const double datasheet_g = sc.imu.gyro_arw_rad_per_sqrts, datasheet_a = sc.imu.accel_vrw_mps_per_sqrts;
  // At rest, engine running: sqrt(engine^2 + datasheet^2).
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(level(s.imu, axis, 2.0, 57.0) / std::hypot(sc.vibration.engine_gyro_rad_per_sqrts, datasheet_g), 1.0, 0.1) << axis;
    EXPECT_NEAR(level(s.imu, 3 + axis, 2.0, 57.0) / std::hypot(sc.vibration.engine_accel_mps_per_sqrts, datasheet_a), 1.0, 0.1) << axis;
  }
  EXPECT_GT(level(s.imu, 0, 2.0, 57.0), 25.0 * datasheet_g);
  // The straight at 10 m/s from 98 to 108 s: the road noise joins in.
  const double moving = level(s.imu, 0, 99.0, 107.0);
  const double expected = std::sqrt(std::pow(sc.vibration.engine_gyro_rad_per_sqrts, 2) +
                                    std::pow(sc.vibration.road_gyro_rad_per_sqrts, 2) + datasheet_g * datasheet_g);
  EXPECT_NEAR(moving / expected, 1.0, 0.12);
}

// The IMU-to-receiver time offset from the files alone: the lag that best
// matches the gyro's heading change to the GPS course change between fixes.
double offset_from_files(const Simulation& s) {
  // The vertical in IMU axes from the static minute's accelerometers (the
  // mounting tilts the IMU's z away from it).
  Eigen::Vector3d f_rest = Eigen::Vector3d::Zero();
  for (const ImuSample& x : s.imu)
    if (ns_to_s(x.t_ns) < 50.0) f_rest += x.f_b_mps2;
  const Eigen::Vector3d down = -f_rest.normalized();
  std::vector<double> t_imu, cum;  // the integrated yaw rate at the IMU stamps
  double angle = 0.0;
  for (std::size_t k = 0; k < s.imu.size(); ++k) {
    const double t = ns_to_s(s.imu[k].t_ns);
    if (k > 0) angle += s.imu[k].w_ib_b_radps.dot(down) * (t - t_imu.back());
    t_imu.push_back(t);
    cum.push_back(angle);
  }
  const auto angle_at = [&](double t) {
    const auto it = std::lower_bound(t_imu.begin(), t_imu.end(), t);
    const std::size_t i = std::clamp<std::size_t>(it - t_imu.begin(), 1, t_imu.size() - 1);
    const double a = (t - t_imu[i - 1]) / (t_imu[i] - t_imu[i - 1]);
    return cum[i - 1] + a * (cum[i] - cum[i - 1]);
  };
  std::vector<double> t0, t1, dcourse;
  for (std::size_t i = 1; i < s.gps.size(); ++i) {
    const GpsSample &a = s.gps[i - 1], &b = s.gps[i];
    const double dt = ns_to_s(b.t_ns - a.t_ns);
    if (dt > 0.3 || a.v_n_mps.head<2>().norm() < 3.0 || b.v_n_mps.head<2>().norm() < 3.0) continue;
    double d = std::atan2(b.v_n_mps.y(), b.v_n_mps.x()) - std::atan2(a.v_n_mps.y(), a.v_n_mps.x());
    d = std::remainder(d, 2.0 * M_PI);
    t0.push_back(ns_to_s(a.t_ns));
    t1.push_back(ns_to_s(b.t_ns));
    dcourse.push_back(d);
  }
  double best_lag = 0.0, best_r = -2.0;
  for (double lag = -0.3; lag <= 0.3; lag += 0.001) {
    double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (std::size_t i = 0; i < dcourse.size(); ++i) {
      const double x = angle_at(t1[i] + lag) - angle_at(t0[i] + lag), y = dcourse[i];
      n += 1, sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
    }
    const double r = (n * sxy - sx * sy) / std::sqrt((n * sxx - sx * sx) * (n * syy - sy * sy));
    if (r > best_r) best_r = r, best_lag = lag;
  }
  return best_lag;
}

TEST(RoughSensors, TheTimeOffsetIsRecoverableFromGyroAndGpsCourse) {
  for (const std::uint64_t seed : {1u, 2u, 5u}) {
    // Without sideslip and body roll, and with the antenna above the IMU, the
    // body turns with the antenna's course, so the lag that matches them is
    // the offset.
    Scenario sc = load_scenario("car-mems");
    sc.vehicle = {};
    sc.gps.lever_arm_b_m.head<2>().setZero();
    const Simulation s = simulate(sc, seed);
    const double truth = s.drawn.imu_time_offset_s;
    EXPECT_LE(std::abs(truth), 0.2);
    // The vibration on the gyro limits this simple estimate to a few
    // hundredths of a second (the drawn offsets span +-0.2 s).
    EXPECT_NEAR(offset_from_files(s), truth, 0.03) << "seed " << seed;
    // With them the heading lags the antenna's course by k u (sideslip: yaw =
    // course - k u dcourse/dt) + x_l / u (the antenna 0.4 m ahead moves into
    // the turn first), and the antenna 0.9 m above sways with the body roll:
    // at 8 to 15 m/s, 0.06 to 0.14 s more.
    const double biased = offset_from_files(car(seed)) - truth;
    EXPECT_GT(biased, 0.05) << "seed " << seed;
    EXPECT_LT(biased, 0.15) << "seed " << seed;
  }
}


// The true specific force at the part's sampling instant, in IMU axes.
Eigen::Vector3d true_f_imu(const Trajectory& traj, const Simulation& s, const ImuSample& x) {
  const double t = ns_to_s(x.t_ns) - s.drawn.imu_time_offset_s;
  return rotated(traj.at(t), s.drawn.C_imu_vehicle).f_b_mps2();
}

TEST(RoughSensors, AccelerometerScaleFactorsShowAgainstTheTrueSpecificForce) {
  const Simulation s = car(6);
  const Trajectory traj(s.scenario.motion, s.scenario.vehicle);
  // Least squares f_meas_i = c + m f_true_i per horizontal axis: the slope is 1 + s_a.
  for (int axis = 0; axis < 2; ++axis) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const ImuSample& x : s.imu) {
      const Eigen::Vector3d f = true_f_imu(traj, s, x);
      // The non-orthogonality couples the other axes into y: take it out with its truth.
      double y = x.f_b_mps2(axis);
      if (axis == 1) y -= s.drawn.turn_on.n_a(0) * f.x();
      n += 1, sx += f(axis), sy += y, sxx += f(axis) * f(axis), sxy += f(axis) * y;
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    EXPECT_NEAR(slope - 1.0, s.drawn.turn_on.s_a(axis), 1.5e-3) << axis;
    EXPECT_GT(std::abs(s.drawn.turn_on.s_a(axis)), 0.0);
  }
}

TEST(RoughSensors, TheReceiverSwitchesFixTypesAndReportsLessThanItsError) {
  std::map<int, int> codes;
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const Simulation s = car(seed);
    const Trajectory traj(s.scenario.motion, s.scenario.vehicle);
    double ss_fixed = 0, n_fixed = 0;
    for (const GpsSample& g : s.gps) {
      const double t = ns_to_s(g.t_ns);
      const FixSpan* span = s.drawn.receiver.fix_at(t);
      ASSERT_NE(span, nullptr);
      EXPECT_EQ(static_cast<int>(g.fix), fix_code(span->state)) << t;
      ++codes[static_cast<int>(g.fix)];
      if (span->state != 0 || !s.drawn.receiver.multipath_at(t).isZero()) continue;
      EXPECT_DOUBLE_EQ(g.sigma_r_n_m.x(), 0.01);
      // The true antenna, from the vehicle's truth and the lever arm in vehicle axes.
      const TruthState st = traj.at(t);
      const Eigen::Vector3d r_a = st.r_e_m + st.C_b_e * s.scenario.gps.lever_arm_b_m;
      const Geodetic ga = earth::ecef_to_geodetic(r_a);
      const Eigen::Vector3d d_n = earth::C_n_e(ga.lat_rad, ga.lon_rad).transpose() *
                                  (earth::geodetic_to_ecef({g.lat_rad, g.lon_rad, g.h_m}) - r_a);
      ss_fixed += d_n.head<2>().squaredNorm() / 2.0;
      ++n_fixed;
    }
    ASSERT_GT(n_fixed, 200);
    // RTK fixed: 2.5 cm x U(0.8, 1.2) of true error against 1 cm reported.
    const double ratio = std::sqrt(ss_fixed / n_fixed) / 0.01;
    EXPECT_NEAR(ratio, 2.5 * s.drawn.receiver.sigma_factor, 0.3) << seed;
    EXPECT_GE(ratio, 1.8);
  }
  EXPECT_GT(codes[4], 0);
  EXPECT_GT(codes[5], 0);
  EXPECT_GT(codes[1], 0);
}

TEST(RoughSensors, MultipathJumpsAndOutagesAreInGpsCsvWhereTheParametersSay) {
  std::size_t jumps = 0, outages = 0;
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const Simulation s = car(seed);
    const Trajectory traj(s.scenario.motion, s.scenario.vehicle);
    const ReceiverEvents& ev = s.drawn.receiver;
    for (const auto& o : ev.outages_s) {
      ++outages;
      for (const GpsSample& g : s.gps) {
        const double t = ns_to_s(g.t_ns);
        EXPECT_FALSE(t >= o[0] && t < o[1]) << "a fix at " << t << " in the outage " << o[0];
      }
    }
    for (const MultipathJump& j : ev.multipath) {
      double n = 0;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero(), expected = Eigen::Vector3d::Zero();
      for (const GpsSample& g : s.gps) {
        const double t = ns_to_s(g.t_ns);
        if (t < j.t0_s || t >= j.t1_s || ev.fix_at(t)->state != 0) continue;
        const TruthState st = traj.at(t);
        const Eigen::Vector3d r_a = st.r_e_m + st.C_b_e * s.scenario.gps.lever_arm_b_m;
        const Geodetic ga = earth::ecef_to_geodetic(r_a);
        sum += earth::C_n_e(ga.lat_rad, ga.lon_rad).transpose() *
               (earth::geodetic_to_ecef({g.lat_rad, g.lon_rad, g.h_m}) - r_a);
        expected += ev.multipath_at(t);
        n += 1;
      }
      if (n < 8) continue;
      ++jumps;
      // The receiver's noise averages down to about 1.5 cm over 8 or more fixes.
      EXPECT_LT((sum - expected).norm() / n, 0.05) << seed;
      EXPECT_GT(j.dr_n_m.norm(), 0.19);
    }
    EXPECT_TRUE(s.drawn.receiver.rate_hz == 4.0 || s.drawn.receiver.rate_hz == 5.0);
  }
  EXPECT_GT(jumps, 2u);
  EXPECT_GT(outages, 0u);
}

TEST(RoughSensors, SamplesAreJitteredAndSomeAreDropped) {
  const Simulation s = car(7);
  const double T = 0.01;
  std::size_t gaps = 0;
  double n = 0, ss = 0;
  for (std::size_t k = 1; k < s.imu.size(); ++k) {
    const double dt = ns_to_s(s.imu[k].t_ns - s.imu[k - 1].t_ns);
    ASSERT_GT(dt, 0.0);
    if (dt > 1.5 * T) {
      gaps += static_cast<std::size_t>(std::lround(dt / T)) - 1;  // samples lost in this gap
      continue;
    }
    n += 1, ss += (dt - T) * (dt - T);
  }
  EXPECT_EQ(gaps, s.drawn.imu_dropped);
  EXPECT_GT(gaps, 40u);  // 0.2 % of 60 000
  EXPECT_EQ(s.imu.size() + s.drawn.imu_dropped, s.truth.size());
  // The interval jitters by the difference of two stamps' jitters: sqrt(2) sigma.
  EXPECT_NEAR(std::sqrt(ss / n) / (std::sqrt(2.0) * s.scenario.mems.jitter_s), 1.0, 0.1);
}

// Lateral and vertical velocity over speed in IMU axes on a straight at
// constant speed, from truth.csv's attitude and velocity.
TEST(RoughSensors, TheMountingBreaksTheNonHolonomicConstraintInImuAxes) {
  const Simulation s = car(8);
  const Eigen::Matrix3d& C_i_v = s.drawn.C_imu_vehicle;
  const Eigen::Vector3d rpy = C_b_n_to_euler(C_i_v);
  EXPECT_GT(rpy.cwiseAbs().maxCoeff(), 0.5 * kDegToRad);
  // t = 100..107 s: straight at 10 m/s; the vehicle's velocity is along its x.
  for (const NavState& x : s.truth) {
    const double t = ns_to_s(x.t_ns);
    if (t < 100.0 || t > 107.0) continue;
    const Eigen::Vector3d v_i = x.q_b_e.toRotationMatrix().transpose() * x.v_e_mps;
    const Eigen::Vector3d expected = C_i_v.transpose() * Eigen::Vector3d(v_i.norm(), 0.0, 0.0);
    EXPECT_LT((v_i - expected).norm(), 1e-6 * v_i.norm() + 1e-9) << t;
  }
}

TEST(RoughSensors, TheConfigLeverArmIsOffByAtMostHalfAMetreAndTheTruthIsInImuAxes) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const Simulation s = car(seed, 5.0);
    const Eigen::Vector3d& l_v = s.scenario.gps.lever_arm_b_m;
    EXPECT_NEAR(l_v.norm(), 1.0, 0.05);
    EXPECT_LT((s.drawn.lever_arm_imu_m - s.drawn.C_imu_vehicle.transpose() * l_v).norm(), 1e-12);
    const double err = (s.config.filter.gps.lever_arm_b_m - l_v).norm();
    EXPECT_LE(err, 0.5);
    EXPECT_GT(err, 0.0);
    EXPECT_TRUE(s.config.filter.gps.lever_arm_b_m.isApprox(s.drawn.lever_arm_config_m));
    // The user's noise, not the truth's.
    EXPECT_NEAR(s.config.filter.imu.gyro_arw_rad_per_sqrts / (kDegToRad / 60.0), 10.0, 1e-9);
    EXPECT_NEAR(s.config.filter.imu.accel_vrw_mps_per_sqrts * 60.0, 0.8, 1e-9);
  }
}

TEST(RoughSensors, SideslipAndBodyRollFollowTheLateralAccelerationWithConsistentRates) {
  const Scenario sc = load_scenario("car-mems");
  const Trajectory traj(sc.motion, sc.vehicle);
  const double h = 1e-4;
  double max_slip = 0.0;
  for (double t = 60.0; t < 590.0; t += 0.37) {
    const TruthState st = traj.at(t);
    const double u = st.v_n0_mps.norm();
    // a_lat = u dpsi/dt from the path heading (the velocity's).
    const TruthState a = traj.at(t - h), b = traj.at(t + h);
    const double dpsi = std::remainder(std::atan2(b.v_n0_mps.y(), b.v_n0_mps.x()) -
                                           std::atan2(a.v_n0_mps.y(), a.v_n0_mps.x()), 2 * M_PI) / (2 * h);
    const double a_lat = u * dpsi;
    if (u > 1.0) {
      // The velocity's heading minus the body's yaw: the sideslip.
      const double slip = std::remainder(std::atan2(st.v_n0_mps.y(), st.v_n0_mps.x()) -
                                             C_b_n_to_euler(st.C_b_n0)(2), 2 * M_PI);
      EXPECT_NEAR(slip, sc.vehicle.sideslip_rad_per_mps2 * a_lat, 1e-7) << t;
      max_slip = std::max(max_slip, std::abs(slip));
    }
    // The body rate is the derivative of the attitude (closed form and consistent).
    const Eigen::Matrix3d dC = (b.C_b_n0 - a.C_b_n0) / (2 * h);
    const Eigen::Matrix3d W = st.C_b_n0.transpose() * dC;
    const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
    EXPECT_LT((w - st.w_eb_b_radps).norm(), 1e-6) << t;
  }
  EXPECT_GT(max_slip, 0.5 * kDegToRad);
}

// The three timing conventions, for rates and increments, on error-free data:
// each sample is the rate at its instant, or the mean (the integral, for an
// increment) over the interval before or after it (Simpson on 200 points).
TEST(RoughSensors, EachTimingConventionIsWhatItSaysForRatesAndIncrements) {
  Scenario sc = load_scenario("van");
  sc.perfect = true;
  sc.imu.rate_hz = 100.0;
  const Trajectory traj(sc.motion);
  for (const bool increments : {false, true}) {
    for (const SampleTiming timing : {SampleTiming::Instant, SampleTiming::MeanBefore, SampleTiming::MeanAfter}) {
      sc.mems.increments = increments;
      sc.mems.timing = timing;
      const Simulation s = simulate(sc, 1, 90.0);
      double worst = 0.0, differs = 0.0;
      for (std::size_t k = 7000; k < 8000; ++k) {  // the left circle at 70-80 s
        const ImuSample& x = s.imu[k];
        const double t = ns_to_s(x.t_ns), T = 0.01;
        Eigen::Vector3d expected = traj.at(t).w_ib_b_radps();
        if (timing != SampleTiming::Instant) {
          const double a = timing == SampleTiming::MeanBefore ? t - T : t;
          const int n = 200;
          expected.setZero();
          for (int i = 0; i <= n; ++i) {
            const double wgt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            expected += wgt * traj.at(a + T * i / n).w_ib_b_radps();
          }
          expected /= 3.0 * n;
        }
        const Eigen::Vector3d got = increments ? Eigen::Vector3d(x.w_ib_b_radps / T) : x.w_ib_b_radps;
        EXPECT_EQ(x.increments, increments);
        worst = std::max(worst, (got - expected).norm());
        differs = std::max(differs, (got - traj.at(t).w_ib_b_radps()).norm());
      }
      EXPECT_LT(worst, 1e-9) << to_string(timing) << (increments ? " increments" : " rates");
      // A mean differs from the instant value by about dw/dt T/2 in the circle's entry.
      if (timing != SampleTiming::Instant) {
        EXPECT_GT(differs, 1e-4) << to_string(timing);
      }
    }
  }
}

TEST(RoughSensors, TruthParamsJsonHoldsTheDrawnValues) {
  const Simulation s = car(9, 30.0);
  test::TempDir dir;
  write_simulation(s, dir.path());
  std::ifstream in(dir.file("truth_params.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["scenario"], "car-mems");
  EXPECT_DOUBLE_EQ(j["imu"]["time_offset_s"].get<double>(), s.drawn.imu_time_offset_s);
  EXPECT_DOUBLE_EQ(j["imu"]["scale_accel"][2].get<double>(), s.drawn.turn_on.s_a(2));
  EXPECT_DOUBLE_EQ(j["gps"]["lever_arm_b_m"][0].get<double>(), s.drawn.lever_arm_imu_m(0));
  EXPECT_DOUBLE_EQ(j["imu"]["engine_hz"].get<double>(), s.drawn.engine_hz);
  const Eigen::Vector3d rpy = C_b_n_to_euler(s.drawn.C_imu_vehicle) * kRadToDeg;
  EXPECT_DOUBLE_EQ(j["imu"]["imu_to_vehicle_rpy_deg"][1].get<double>(), rpy(1));
  EXPECT_FALSE(std::filesystem::exists(dir.file("mag.csv")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("raw.navlog")));
}

TEST(RoughSensors, TheSampleTimingGoesIntoNavdToml) {
  Scenario sc = load_scenario("car-mems");
  sc.mems.timing = SampleTiming::MeanBefore;
  const Simulation s = simulate(sc, 1, 5.0);
  test::TempDir dir;
  write_simulation(s, dir.path());
  std::ifstream in(dir.file("navd.toml"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\nsample_timing = \"mean_before\""), std::string::npos) << text.substr(0, 400);
  EXPECT_EQ(load_config(dir.file("navd.toml")).filter.imu.sample_timing, SampleTiming::MeanBefore);
}

}  // namespace
}  // namespace navd::sim
