// navd::post::evaluate on synthetic truth and solutions with known errors.
#include <gtest/gtest.h>

#include <random>

#include "core/units.h"
#include "filter/earth.h"
#include "filter/rotation.h"
#include "io/nav_table.h"
#include "tools/post/eval.h"

namespace navd::post {
namespace {

struct State {
  double t_s;
  Geodetic pos;
  Eigen::Vector3d v_n;
  Eigen::Matrix3d C_b_n;
};

// A turning drive: yaw sweeps through +-180 deg several times.
State truth_state(double t_s) {
  State s;
  s.t_s = t_s;
  s.pos = {(45.0 + 1e-5 * t_s) * kDegToRad, (7.0 + 2e-5 * t_s) * kDegToRad, 300.0 + 0.1 * t_s};
  s.v_n = {1.1, 1.6, -0.1};
  s.C_b_n = euler_to_C_b_n(2.0 * kDegToRad * std::sin(0.1 * t_s), -1.0 * kDegToRad, wrap_pi(0.05 * t_s + 3.0));
  return s;
}

std::vector<std::string> columns(bool sigma, bool covariance) {
  auto c = io::nav_columns();
  if (sigma) c.insert(c.end(), io::nav_sigma_columns().begin(), io::nav_sigma_columns().end());
  if (covariance) {
    const auto p = io::covariance_columns();
    c.insert(c.end(), p.begin(), p.end());
  }
  return c;
}

std::vector<double> nav_row(const State& s) {
  const Eigen::Vector3d rpy = C_b_n_to_euler(s.C_b_n) / kDegToRad;
  return {s.t_s,    s.pos.lat_rad / kDegToRad, s.pos.lon_rad / kDegToRad, s.pos.h_m, s.v_n.x(), s.v_n.y(),
          s.v_n.z(), rpy.x(),             rpy.y(),              rpy.z()};
}

io::NavTable truth_table(double rate_hz, double duration_s) {
  io::NavTable t(io::nav_columns());
  for (int k = 0; k * (1.0 / rate_hz) <= duration_s; ++k) t.add_row(nav_row(truth_state(k / rate_hz)));
  return t;
}

// The state moved by a position error (NED, m), velocity error and attitude
// error psi (C_sol = Exp(psi) C_true).
State perturbed(State s, const Eigen::Vector3d& dr_n, const Eigen::Vector3d& dv_n,
                const Eigen::Vector3d& psi) {
  const Eigen::Vector3d r_e = earth::geodetic_to_ecef(s.pos) +
                              earth::C_n_e(s.pos.lat_rad, s.pos.lon_rad) * dr_n;
  s.pos = earth::ecef_to_geodetic(r_e);
  s.v_n += dv_n;
  s.C_b_n = rot_exp(psi) * s.C_b_n;
  return s;
}

TEST(Evaluate, ConstantOffsetsGiveTheirRmsAndMax) {
  const io::NavTable truth = truth_table(200.0, 200.0);
  io::NavTable sol(io::nav_columns());
  for (std::size_t r = 0; r < truth.rows(); ++r) {
    State s = perturbed(truth_state(truth.t_s(r)), {1.0, 0.0, 0.0}, {0.0, -0.2, 0.0},
                        Eigen::Vector3d::Zero());
    std::vector<double> row = nav_row(s);
    row[9] = wrap_pi((row[9] - 0.5) * kDegToRad) / kDegToRad;  // heading -0.5 deg, wrapped as files hold it
    sol.add_row(row);
  }
  const EvalResult res = evaluate(truth, sol, 0.0);
  ASSERT_EQ(res.epochs.size(), truth.rows());
  EXPECT_EQ(res.outside_truth, 0u);
  EXPECT_NEAR(res.stats[0].rms, 1.0, 1e-6);
  EXPECT_NEAR(res.stats[0].max_abs, 1.0, 1e-6);
  EXPECT_LT(res.stats[1].max_abs, 1e-6);
  EXPECT_LT(res.stats[2].max_abs, 1e-6);
  EXPECT_NEAR(res.stats[4].rms, 0.2, 1e-12);
  EXPECT_NEAR(res.stats[8].rms, 0.5, 1e-9);  // across every +-180 crossing
  EXPECT_NEAR(res.stats[8].max_abs, 0.5, 1e-9);
  EXPECT_NEAR(res.epochs[0].error[8], -0.5, 1e-9);
  EXPECT_LT(res.stats[6].max_abs, 1e-9);
  EXPECT_FALSE(res.has_sigma);
  EXPECT_TRUE(std::isnan(res.stats[0].normalised_rms));
}

TEST(Evaluate, InterpolatesTruthBetweenItsEpochs) {
  const io::NavTable truth = truth_table(10.0, 100.0);
  io::NavTable sol(io::nav_columns());
  // Solution epochs between the truth epochs, one before and one after it.
  for (double t = -0.5; t < 101.0; t += 0.0371) sol.add_row(nav_row(truth_state(t)));
  const EvalResult res = evaluate(truth, sol, 0.0);
  EXPECT_EQ(res.outside_truth, 27u);  // t in (100, 101)
  for (int c = 0; c < 6; ++c) EXPECT_LT(res.stats[c].max_abs, 1e-4) << c;
  // Roll is a sine of period 63 s: linear interpolation over 0.1 s is good to ~1e-5 deg.
  for (int c = 6; c < 9; ++c) EXPECT_LT(res.stats[c].max_abs, 1e-4) << c;
}

TEST(Evaluate, FromExcludesTheEarlyEpochs) {
  const io::NavTable truth = truth_table(10.0, 100.0);
  io::NavTable sol(io::nav_columns());
  for (std::size_t r = 0; r < truth.rows(); ++r) {
    const double t = truth.t_s(r);
    const double err = t < 50.0 ? 100.0 : 0.3;
    sol.add_row(nav_row(perturbed(truth_state(t), {0, 0, err}, {0, 0, 0}, {0, 0, 0})));
  }
  const EvalResult res = evaluate(truth, sol, 50.0);
  EXPECT_EQ(res.epochs.size(), 501u);
  EXPECT_NEAR(res.stats[2].max_abs, 0.3, 1e-6);
  EXPECT_THROW(evaluate(truth, sol, 200.0), std::runtime_error);
}

// A random covariance with the given one-sigma scale and correlations.
Eigen::Matrix3d random_cov(std::mt19937& rng, double scale) {
  std::normal_distribution<double> n;
  Eigen::Matrix3d A;
  for (int i = 0; i < 9; ++i) A(i / 3, i % 3) = n(rng);
  return scale * scale * (A * A.transpose() + 0.3 * Eigen::Matrix3d::Identity());
}

// Solution whose errors are drawn from its covariance; the written covariance
// is that covariance times `claimed_scale`.
EvalResult nees_run(double claimed_scale) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n;
  const io::NavTable truth = truth_table(10.0, 600.0);
  io::NavTable sol(columns(true, true));
  const double scale[3] = {2.0, 0.05, 0.5 * kDegToRad};
  for (std::size_t r = 0; r < truth.rows(); ++r) {
    Eigen::Matrix<double, 9, 9> P = Eigen::Matrix<double, 9, 9>::Zero();
    Eigen::Vector3d e[3];
    for (int b = 0; b < 3; ++b) {
      const Eigen::Matrix3d Pb = random_cov(rng, scale[b]);
      P.block<3, 3>(3 * b, 3 * b) = claimed_scale * Pb;
      e[b] = Pb.llt().matrixL() * Eigen::Vector3d(n(rng), n(rng), n(rng));
    }
    std::vector<double> row = nav_row(perturbed(truth_state(truth.t_s(r)), e[0], e[1], e[2]));
    for (int i = 0; i < 6; ++i) row.push_back(std::sqrt(P(i, i)));
    for (int i = 6; i < 9; ++i) row.push_back(std::sqrt(P(i, i)) / kDegToRad);
    for (int i = 0; i < 9; ++i) {
      for (int j = i; j < 9; ++j) row.push_back(P(i, j));
    }
    sol.add_row(row);
  }
  return evaluate(truth, sol, 0.0);
}

TEST(Evaluate, NeesOfErrorsDrawnFromTheCovarianceAveragesThree) {
  const EvalResult res = nees_run(1.0);
  ASSERT_TRUE(res.has_covariance);
  ASSERT_TRUE(res.has_sigma);
  for (const NeesStats* s : {&res.nees_position, &res.nees_velocity, &res.nees_attitude}) {
    EXPECT_EQ(s->epochs, res.epochs.size());
    EXPECT_NEAR(s->mean, 3.0, 0.2);  // sigma of the mean over 6001 epochs: 0.03
    EXPECT_NEAR(s->fraction_in_band, 0.95, 0.015);
  }
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(res.stats[c].normalised_rms, 1.0, 0.05) << c;
}

TEST(Evaluate, NeesSeesAnOptimisticCovariance) {
  const EvalResult res = nees_run(0.25);  // claims half the true sigma
  EXPECT_NEAR(res.nees_position.mean, 12.0, 0.8);
  EXPECT_NEAR(res.nees_attitude.mean, 12.0, 0.8);
  EXPECT_LT(res.nees_velocity.fraction_in_band, 0.7);
}

TEST(Evaluate, PartialCovarianceColumnsAreAnError) {
  const io::NavTable truth = truth_table(10.0, 1.0);
  auto cols = io::nav_columns();
  cols.push_back("P_0_0");
  io::NavTable sol(cols);
  auto row = nav_row(truth_state(0.0));
  row.push_back(1.0);
  sol.add_row(row);
  EXPECT_THROW(evaluate(truth, sol, 0.0), std::invalid_argument);
}

TEST(Evaluate, JsonCarriesTheStatistics) {
  const io::NavTable truth = truth_table(10.0, 10.0);
  io::NavTable sol(io::nav_columns());
  for (std::size_t r = 0; r < truth.rows(); ++r) {
    sol.add_row(nav_row(perturbed(truth_state(truth.t_s(r)), {0, 2.0, 0}, {0, 0, 0}, {0, 0, 0})));
  }
  const std::string json = to_json(evaluate(truth, sol, 0.0));
  EXPECT_NE(json.find("\"east_m\": {\"rms\": 2"), std::string::npos) << json;
  EXPECT_NE(json.find("\"epochs\": 101"), std::string::npos) << json;
  EXPECT_NE(json.find("\"nees\": null"), std::string::npos) << json;
}

}  // namespace
}  // namespace navd::post
