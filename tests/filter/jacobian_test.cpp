// The filter's analytic Jacobians against central differences of the
// functions they linearize, in error coordinates (x (+) dx).
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "filter/fuse_constraints.h"
#include "filter/fuse_gps.h"
#include "filter/fuse_mag.h"
#include "filter/imu_correction.h"
#include "filter/propagation.h"
#include "filter_fixtures.h"

namespace navd {
namespace {

using test::MatrixX;
using test::VectorX;

// Worst discrepancy per block of columns, printed for the report.
class BlockWorst {
 public:
  explicit BlockWorst(const StateLayout& L) : L_(L) {}
  void add(int col, double err) {
    double& w = worst_[test::block_name(L_, col)];
    w = std::max(w, err);
  }
  std::string str() const {
    std::string s;
    char buf[64];
    for (const auto& [name, w] : worst_) {
      std::snprintf(buf, sizeof buf, "%s %.2e; ", name.c_str(), w);
      s += buf;
    }
    return s;
  }

 private:
  const StateLayout& L_;
  std::map<std::string, double> worst_;
};

// Raw rate samples at both ends of one interval: a van turning at 17 deg/s
// while braking, as the sensor (errors included) would report them.
void raw_pair(ImuSample& s0, ImuSample& s1, double dt) {
  s0.t_ns = 0;
  s0.w_ib_b_radps = Eigen::Vector3d(0.02, -0.04, 0.30);
  s0.f_b_mps2 = Eigen::Vector3d(-2.5, 0.9, -9.7);
  s1 = s0;
  s1.t_ns = s_to_ns(dt);
  s1.w_ib_b_radps += Eigen::Vector3d(0.01, 0.003, -0.02) * dt / 0.005;
  s1.f_b_mps2 += Eigen::Vector3d(-0.05, 0.02, 0.04) * dt / 0.005;
}

// One filter step of the nominal state: correct both samples with x's own
// sensor errors, form the increments, mechanize.
FilterState mechanize(const FilterState& x, const ImuSample& s0, const ImuSample& s1, double dt,
                      const ImuCorrector& imu) {
  Eigen::Vector3d w0, f0, w1, f1;
  imu.correct(x, s0, dt, w0, f0);
  imu.correct(x, s1, dt, w1, f1);
  FilterState y = x;
  strapdown_step(y.nav, increment_from_rates(w0, f0, w1, f1, dt));
  return y;
}

struct TransitionCheck {
  MatrixX Phi, Phi_num;
};

TransitionCheck check_transition(const StateSelection& sel, double dt) {
  const FilterConfig cfg = test::test_config(sel);
  const StateLayout L(sel);
  const ImuCorrector imu(cfg.imu, L);
  const CovariancePropagator prop(cfg, L);
  const FilterState x = test::realistic_state();
  ImuSample s0, s1;
  raw_pair(s0, s1, dt);
  const FilterState y = mechanize(x, s0, s1, dt, imu);
  TransitionCheck c;
  c.Phi_num = test::numeric_jacobian(L, x, [&](const FilterState& xt) {
    return VectorX(boxminus(mechanize(xt, s0, s1, dt, imu), y, L));
  });
  Eigen::Vector3d w0, f0, w1, f1;
  imu.correct(x, s0, dt, w0, f0);
  imu.correct(x, s1, dt, w1, f1);
  const ImuIncrement inc = increment_from_rates(w0, f0, w1, f1, dt);
  StateMatrix Phi;
  prop.transition(Phi, x, inc.dv_b_mps / dt, inc.dphi_b_rad / dt, dt, imu);
  c.Phi = Phi;
  return c;
}

// Phi = I + F dt is first order: at 200 Hz its columns agree with the exact
// step's to O(dt^2).
void expect_transition_matches(const StateSelection& sel) {
  const StateLayout L(sel);
  const TransitionCheck c = check_transition(sel, 0.005);
  BlockWorst worst(L);
  for (int j = 0; j < L.n(); ++j) {
    const double err = (c.Phi.col(j) - c.Phi_num.col(j)).norm();
    worst.add(j, err / c.Phi_num.col(j).norm());
    EXPECT_LE(err, 1e-3 * c.Phi_num.col(j).norm() + 1e-9)
        << "column " << L.state_name(j) << "\nPhi:\n"
        << c.Phi.col(j).transpose() << "\nnumerical:\n"
        << c.Phi_num.col(j).transpose();
  }
  std::printf("[ transition n=%d ] relative column error: %s\n", L.n(), worst.str().c_str());
}

TEST(TransitionJacobian, MatchesNumericalStepWithAllStates) {
  expect_transition_matches(test::all_states());
}

TEST(TransitionJacobian, MatchesNumericalStepWithDefaultStates) {
  expect_transition_matches(StateSelection{});
}

// The first-order terms themselves: as dt shrinks, F dt's columns must agree
// with the exact step's change to a relative O(dt), so a wrong F entry (which
// errs at O(1) relative) shows even where the identity dominates the column.
TEST(TransitionJacobian, FirstOrderTermsConvergeAsTheStepShrinks) {
  const StateSelection sel = test::all_states();
  const StateLayout L(sel);
  const double dt = 2e-4;
  const TransitionCheck c = check_transition(sel, dt);
  const MatrixX I = MatrixX::Identity(L.n(), L.n());
  BlockWorst worst(L);
  for (int j = 0; j < L.n(); ++j) {
    const VectorX Fdt = c.Phi.col(j) - I.col(j);
    const VectorX Fdt_num = c.Phi_num.col(j) - I.col(j);
    const double err = (Fdt - Fdt_num).norm();
    if (Fdt_num.norm() > 1e-12) worst.add(j, err / Fdt_num.norm());
    // The gravity gradient leaves out J2 (up to 6.6e-3 relative, earth_test).
    const double rel = std::string(test::block_name(L, j)) == "pos" ? 1e-2 : 4e-3;
    EXPECT_LE(err, rel * Fdt_num.norm() + 1e-12) << "column " << L.state_name(j) << "\nF dt:\n"
                                                 << Fdt.transpose() << "\nnumerical:\n"
                                                 << Fdt_num.transpose();
  }
  std::printf("[ transition dt=%g ] relative F dt column error: %s\n", dt, worst.str().c_str());
}

// A random SPD covariance with realistic scales per block.
StateMatrix random_covariance(const StateLayout& L, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01;
  const int n = L.n();
  MatrixX A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = n01(rng);
  const VectorX sig = test::difference_steps(L).head(n) * 3.0;
  const MatrixX P =
      sig.asDiagonal() * (A * A.transpose() / n + MatrixX::Identity(n, n)) * sig.asDiagonal();
  return P;
}

void expect_propagate_is_dense_product(const StateSelection& sel, BiasProcess process,
                                       int expected_n) {
  FilterConfig cfg = test::test_config(sel);
  cfg.imu.bias_process = process;
  cfg.imu.param_process = 1e-6;
  cfg.mag.bias_process_nT_per_sqrts = 0.5;
  const StateLayout L(sel);
  ASSERT_EQ(L.n(), expected_n);
  const ImuCorrector imu(cfg.imu, L);
  const CovariancePropagator prop(cfg, L);
  const FilterState x = test::realistic_state(3);
  const Eigen::Vector3d f(-2.5, 0.9, -9.7), w(0.02, -0.04, 0.3);
  const double dt = 0.005;
  const StateMatrix P0 = random_covariance(L, 5);
  StateMatrix Phi;
  prop.transition(Phi, x, f, w, dt, imu);
  StateMatrix P_dense = Phi * P0 * Phi.transpose();
  P_dense.diagonal() += prop.process_noise(dt);
  StateMatrix P = P0;
  prop.propagate(P, x, f, w, dt, imu);
  double worst = 0.0;
  for (int i = 0; i < L.n(); ++i)
    for (int j = 0; j < L.n(); ++j) {
      const double scale = std::sqrt(P_dense(i, i) * P_dense(j, j));
      worst = std::max(worst, std::fabs(P(i, j) - P_dense(i, j)) / scale);
    }
  std::printf("[ propagate n=%d ] worst correlation-scaled difference %.2e\n", L.n(), worst);
  EXPECT_LT(worst, 1e-12);
  // Q is really added, and shaped by the process.
  const StateVector q = prop.process_noise(dt);
  EXPECT_GT(q(L.at(Block::Vel)), 0.0);
  EXPECT_GT(q(L.at(Block::AccelBias)), 0.0);
}

StateSelection with(std::initializer_list<bool StateSelection::*> on) {
  StateSelection s;
  for (auto m : on) s.*m = true;
  return s;
}

TEST(CovariancePropagation, BlockwiseEqualsDenseProductWith15States) {
  expect_propagate_is_dense_product(StateSelection{}, BiasProcess::RandomWalk, 15);
}
TEST(CovariancePropagation, BlockwiseEqualsDenseProductWith18States) {
  expect_propagate_is_dense_product(with({&StateSelection::accel_temp}), BiasProcess::GaussMarkov,
                                    18);
}
TEST(CovariancePropagation, BlockwiseEqualsDenseProductWith21States) {
  expect_propagate_is_dense_product(
      with({&StateSelection::accel_scale, &StateSelection::gyro_scale}), BiasProcess::RandomWalk,
      21);
}
TEST(CovariancePropagation, BlockwiseEqualsDenseProductWith42States) {
  expect_propagate_is_dense_product(test::all_states(), BiasProcess::GaussMarkov, 42);
  expect_propagate_is_dense_product(test::all_states(), BiasProcess::RandomWalk, 42);
}
// The solution's covariance carried over the horizon is the navigation block
// of the full propagation, Q included, for every state set.
TEST(CovariancePropagation, NavigationBlockEqualsFullPropagation) {
  for (const StateSelection& sel : {StateSelection{}, with({&StateSelection::accel_temp}), test::all_states()}) {
    const FilterConfig cfg = test::test_config(sel);
    const StateLayout L(sel);
    const ImuCorrector imu(cfg.imu, L);
    const CovariancePropagator prop(cfg, L);
    const FilterState x = test::realistic_state(7);
    const Eigen::Vector3d f(1.5, -0.4, -9.9), w(-0.03, 0.05, -0.2);
    const double dt = 0.2;
    const StateMatrix P0 = random_covariance(L, 8);
    StateMatrix P = P0;
    prop.propagate(P, x, f, w, dt, imu);
    const Eigen::Matrix<double, 9, 9> Pn = prop.propagate_nav(P0, x, f, w, dt, imu);
    const Eigen::Matrix<double, 9, 9> full = P.topLeftCorner<9, 9>();
    EXPECT_LT((Pn - full).norm(), 1e-13 * full.norm()) << "n = " << L.n();
    EXPECT_EQ(Pn, Pn.transpose()) << "n = " << L.n();
  }
}

TEST(CovariancePropagation, BlockwiseEqualsDenseProductWithoutBiasStates) {
  StateSelection s;
  s.accel_bias = s.gyro_bias = false;
  s.mag_bias = s.lever_arm = true;
  FilterConfig cfg = test::test_config(s);
  const StateLayout L(s);
  ASSERT_EQ(L.n(), 15);
  const ImuCorrector imu(cfg.imu, L);
  const CovariancePropagator prop(cfg, L);
  const FilterState x = test::realistic_state(4);
  const Eigen::Vector3d f(-2.5, 0.9, -9.7), w(0.02, -0.04, 0.3);
  const StateMatrix P0 = random_covariance(L, 6);
  StateMatrix Phi;
  prop.transition(Phi, x, f, w, 0.005, imu);
  StateMatrix P_dense = Phi * P0 * Phi.transpose();
  P_dense.diagonal() += prop.process_noise(0.005);
  StateMatrix P = P0;
  prop.propagate(P, x, f, w, 0.005, imu);
  EXPECT_LT((P - P_dense).norm(), 1e-12 * P_dense.norm());
}

// --- Measurement models: H = dh/d(dx) = -dr/d(dx) -------------------------

struct ModelFixture {
  explicit ModelFixture(const StateSelection& s = test::all_states())
      : sel(s), cfg(test::test_config(s)), L(s), imu(cfg.imu, L) {}
  StateSelection sel;
  FilterConfig cfg;
  StateLayout L;
  ImuCorrector imu;
  FilterState x = test::realistic_state(2);
};

// Residual of the model at xt, dim rows.
VectorX residual(const MeasurementModel& m, const StateLayout& L, const FilterState& xt) {
  MeasVector r = MeasVector::Zero(m.dim());
  JacobianMatrix H = JacobianMatrix::Zero(m.dim(), L.n());
  m.evaluate(xt, 0, r, H);
  return r;
}

void expect_model_jacobian(const MeasurementModel& m, const StateLayout& L, const FilterState& x,
                           double rel_tol, double step_scale = 1.0) {
  // Evaluated below two rows of another model: only its own rows are written.
  const int row = 2, d = m.dim();
  MeasVector r = MeasVector::Zero(row + d);
  JacobianMatrix H = JacobianMatrix::Zero(row + d, L.n());
  m.evaluate(x, row, r, H);
  EXPECT_EQ(r.head(row).norm(), 0.0);
  EXPECT_EQ(H.topRows(row).norm(), 0.0);
  EXPECT_LT((r.segment(row, d) - residual(m, L, x)).norm(), 1e-12 * (1.0 + r.norm()));
  const MatrixX Hn = -test::numeric_jacobian(
      L, x, [&](const FilterState& xt) { return residual(m, L, xt); }, step_scale);
  const MatrixX Ha = H.bottomRows(d);
  BlockWorst worst(L);
  for (int i = 0; i < d; ++i) {
    const double scale = Hn.row(i).cwiseAbs().maxCoeff();
    for (int j = 0; j < L.n(); ++j) {
      const double err = std::fabs(Ha(i, j) - Hn(i, j));
      worst.add(j, err / scale);
      EXPECT_LE(err, rel_tol * scale)
          << meas_type_name(m.type()) << " row " << i << " state " << L.state_name(j) << ": H "
          << Ha(i, j) << " numerical " << Hn(i, j);
    }
  }
  std::printf("[ %s ] relative H error: %s\n", meas_type_name(m.type()), worst.str().c_str());
}

TEST(MeasurementJacobian, GpsPositionWithLeverArmAndTimeOffset) {
  ModelFixture f;
  GpsPositionModel m(f.L);
  m.set(f.x.nav.r_e_m + Eigen::Vector3d(0.3, -0.2, 0.5), 0.0004 * Eigen::Matrix3d::Identity(),
        0.035);
  // h is an ECEF position (~6e6 m, rounding ~1e-9 m): larger steps, 1e-6.
  expect_model_jacobian(m, f.L, f.x, 1e-6, 300.0);
}

TEST(MeasurementJacobian, GpsVelocityWithLeverArmTimeOffsetAndGyroErrors) {
  ModelFixture f;
  GpsVelocityModel m(f.L, f.imu);
  ImuSample raw;
  raw.w_ib_b_radps = Eigen::Vector3d(0.05, -0.08, 0.35);
  raw.f_b_mps2 = Eigen::Vector3d(-2.5, 0.9, -9.7);
  m.set(f.x.nav.v_e_mps + Eigen::Vector3d(0.1, 0.05, -0.02), 0.0004 * Eigen::Matrix3d::Identity(),
        0.035, raw, Eigen::Vector3d(1.0, -2.0, 0.5));
  expect_model_jacobian(m, f.L, f.x, 1e-7);
}

TEST(MeasurementJacobian, GpsHorizontalVelocityIsTheNorthEastRowsOfTheFull) {
  ModelFixture f;
  GpsVelocityModel full(f.L, f.imu), horizontal(f.L, f.imu);
  ImuSample raw;
  raw.w_ib_b_radps = Eigen::Vector3d(0.05, -0.08, 0.35);
  const Geodetic g = earth::ecef_to_geodetic(f.x.nav.r_e_m);
  const Eigen::Matrix3d C_n_e = earth::C_n_e(g.lat_rad, g.lon_rad);
  const Eigen::Matrix3d R_e = C_n_e * Eigen::Vector3d(4e-4, 9e-4, 1e-2).asDiagonal() * C_n_e.transpose();
  for (GpsVelocityModel* m : {&full, &horizontal})
    m->set(f.x.nav.v_e_mps + Eigen::Vector3d(0.1, 0.05, -0.02), R_e, 0.035, raw,
           Eigen::Vector3d(1.0, -2.0, 0.5));
  horizontal.set_horizontal_only(C_n_e);
  ASSERT_EQ(horizontal.dim(), 2);
  expect_model_jacobian(horizontal, f.L, f.x, 1e-7);

  MeasVector r3 = MeasVector::Zero(3), r2 = MeasVector::Zero(2);
  JacobianMatrix H3 = JacobianMatrix::Zero(3, f.L.n()), H2 = JacobianMatrix::Zero(2, f.L.n());
  full.evaluate(f.x, 0, r3, H3);
  horizontal.evaluate(f.x, 0, r2, H2);
  const Eigen::Matrix<double, 2, 3> C_h_e = C_n_e.transpose().topRows<2>();
  const VectorX r_projected = C_h_e * r3;
  const MatrixX H_projected = C_h_e * H3;
  EXPECT_LT((r2 - r_projected).norm(), 1e-12);
  EXPECT_LT((H2 - H_projected).norm(), 1e-12);
  MeasMatrix R = MeasMatrix::Zero(2, 2);
  horizontal.noise(0, R);
  EXPECT_NEAR(R(0, 0), 4e-4, 1e-15);
  EXPECT_NEAR(R(1, 1), 9e-4, 1e-15);
  EXPECT_NEAR(R(0, 1), 0.0, 1e-15);
}

TEST(MeasurementJacobian, MagVectorWithBias) {
  ModelFixture f;
  MagVectorModel m(f.L);
  const Geodetic g = earth::ecef_to_geodetic(f.x.nav.r_e_m);
  const Eigen::Vector3d B_n(18500.0, 300.0, 46000.0);
  m.set(Eigen::Vector3d(20000.0, -5000.0, 40000.0), earth::C_n_e(g.lat_rad, g.lon_rad) * B_n,
        200.0);
  expect_model_jacobian(m, f.L, f.x, 1e-7);
}

// The heading model reads the local north at the state's position, which
// turns by about 1.6e-7 rad per metre; H neglects that (relative to the
// attitude entries it is below 1e-6).
TEST(MeasurementJacobian, MagHeadingWithBias) {
  ModelFixture f;
  MagHeadingModel m(f.L);
  m.set(Eigen::Vector3d(20000.0, -5000.0, 40000.0), Eigen::Vector3d(18500.0, 300.0, 46000.0),
        1.0 * kDegToRad);
  expect_model_jacobian(m, f.L, f.x, 1e-6);
}

TEST(MeasurementJacobian, Zupt) {
  ModelFixture f;
  ZuptModel m(f.L);
  m.set(0.01);
  expect_model_jacobian(m, f.L, f.x, 1e-7);
}

TEST(MeasurementJacobian, ZaruWithGyroErrors) {
  ModelFixture f;
  ZaruModel m(f.L, f.imu);
  m.set(Eigen::Vector3d(1e-4, -3e-5, 6e-5), 1e-4);
  expect_model_jacobian(m, f.L, f.x, 1e-7);
}

TEST(MeasurementJacobian, NhcWithMountingRotation) {
  ModelFixture f;
  NhcModel m(f.L, euler_to_C_b_n(0.5 * kDegToRad, -1.0 * kDegToRad, 2.0 * kDegToRad));
  m.set(0.05);
  expect_model_jacobian(m, f.L, f.x, 1e-7);
}

TEST(MeasurementJacobian, Temperature) {
  ModelFixture f;
  TemperatureModel m(f.L);
  m.set(Eigen::Vector3d(25.2, 25.0, 24.9), 0.1);
  expect_model_jacobian(m, f.L, f.x, 1e-7);
}

// The same models with the default 15 states (no optional blocks to write).
TEST(MeasurementJacobian, AllModelsWithDefaultStates) {
  const ModelFixture f(StateSelection{});
  const ImuCorrector& imu = f.imu;
  GpsPositionModel gp(f.L);
  gp.set(f.x.nav.r_e_m, Eigen::Matrix3d::Identity(), 0.02);
  expect_model_jacobian(gp, f.L, f.x, 1e-6, 300.0);
  GpsVelocityModel gv(f.L, imu);
  ImuSample raw;
  raw.w_ib_b_radps = Eigen::Vector3d(0.05, -0.08, 0.35);
  gv.set(f.x.nav.v_e_mps, Eigen::Matrix3d::Identity(), 0.02, raw, Eigen::Vector3d(1.0, -2.0, 0.5));
  MagVectorModel mv(f.L);
  mv.set(Eigen::Vector3d(20000.0, -5000.0, 40000.0), Eigen::Vector3d(-3000.0, 2000.0, 48000.0),
         200.0);
  ZaruModel za(f.L, imu);
  za.set(Eigen::Vector3d(1e-4, -3e-5, 6e-5), 1e-4);
  NhcModel nh(f.L, Eigen::Matrix3d::Identity());
  for (const MeasurementModel* m :
       std::initializer_list<const MeasurementModel*>{&gv, &mv, &za, &nh})
    expect_model_jacobian(*m, f.L, f.x, 1e-7);
}

// --- IMU error correction ---------------------------------------------------

TEST(ImuCorrection, InvertsEquationOneIncludingTheThermalBias) {
  ModelFixture f;
  const Eigen::Vector3d f_true(-2.5, 0.9, -9.7), w_true(0.05, -0.08, 0.35);
  const ThermalModel& th = f.cfg.imu.thermal;
  ImuSample s;
  s.f_b_mps2 = apply_accel_errors(f.x.imu, f_true) + th.bias(f.x.temp_a_C);
  s.w_ib_b_radps = apply_gyro_errors(f.x.imu, w_true);
  Eigen::Vector3d w, fc;
  f.imu.correct(f.x, s, 0.0, w, fc);
  EXPECT_LT((fc - f_true).norm(), 1e-13);
  EXPECT_LT((w - w_true).norm(), 1e-15);
  // Increments: the biases act over the interval.
  const double dt = 0.005;
  ImuSample inc = s;
  inc.increments = true;
  inc.f_b_mps2 = dt * (f.x.imu.b_a_mps2 + th.bias(f.x.temp_a_C) +
                       accel_matrix(f.x.imu.s_a, f.x.imu.n_a) * f_true);
  inc.w_ib_b_radps = dt * (f.x.imu.b_g_radps + gyro_matrix(f.x.imu.s_g, f.x.imu.a_g) * w_true);
  f.imu.correct(f.x, inc, dt, w, fc);
  EXPECT_LT((fc - f_true * dt).norm(), 1e-15);
  EXPECT_LT((w - w_true * dt).norm(), 1e-16);
}

TEST(ImuCorrection, WithoutTemperatureStatesTheThermalModelIsNotApplied) {
  StateSelection sel;
  const FilterConfig cfg = test::test_config(sel);
  const StateLayout L(sel);
  const ImuCorrector imu(cfg.imu, L);
  EXPECT_FALSE(imu.thermal_in_filter());
  FilterState x = test::realistic_state();
  x.imu = ImuErrors{};
  ImuSample s;
  s.f_b_mps2 = Eigen::Vector3d(1.0, 2.0, -9.0);
  Eigen::Vector3d w, f;
  imu.correct(x, s, 0.0, w, f);
  EXPECT_EQ(f, s.f_b_mps2);
}

void expect_corrector_jacobians(const ModelFixture& f) {
  ImuSample s;
  s.w_ib_b_radps = Eigen::Vector3d(0.05, -0.08, 0.35);
  s.f_b_mps2 = Eigen::Vector3d(-2.5, 0.9, -9.7);
  Eigen::Vector3d w, fc;
  f.imu.correct(f.x, s, 0.0, w, fc);
  RowBlock3 Ja, Jg;
  f.imu.accel_jacobian(f.x, fc, Ja);
  f.imu.gyro_jacobian(f.x, w, Jg);
  const MatrixX Ja_num = test::numeric_jacobian(f.L, f.x, [&](const FilterState& xt) {
    Eigen::Vector3d wt, ft;
    f.imu.correct(xt, s, 0.0, wt, ft);
    return VectorX(ft);
  });
  const MatrixX Jg_num = test::numeric_jacobian(f.L, f.x, [&](const FilterState& xt) {
    Eigen::Vector3d wt, ft;
    f.imu.correct(xt, s, 0.0, wt, ft);
    return VectorX(wt);
  });
  BlockWorst wa(f.L), wg(f.L);
  for (int j = 0; j < f.L.n(); ++j) {
    const double ea = (Ja.col(j) - Ja_num.col(j)).norm(), eg = (Jg.col(j) - Jg_num.col(j)).norm();
    wa.add(j, ea / (1e-300 + Ja_num.col(j).norm()));
    wg.add(j, eg / (1e-300 + Jg_num.col(j).norm()));
    EXPECT_LE(ea, 1e-7 * Ja_num.col(j).norm() + 1e-12) << "accel, state " << f.L.state_name(j);
    EXPECT_LE(eg, 1e-7 * Jg_num.col(j).norm() + 1e-14) << "gyro, state " << f.L.state_name(j);
  }
  std::printf("[ accel_jacobian n=%d ] %s\n[ gyro_jacobian n=%d ] %s\n", f.L.n(), wa.str().c_str(),
              f.L.n(), wg.str().c_str());
}

TEST(ImuCorrection, JacobiansMatchNumericalDerivativesWithAllStates) {
  expect_corrector_jacobians(ModelFixture{});
}

TEST(ImuCorrection, JacobiansMatchNumericalDerivativesWithDefaultStates) {
  expect_corrector_jacobians(ModelFixture(StateSelection{}));
}

// --- Error-state algebra and the reset --------------------------------------

TEST(ErrorState, BoxminusInvertsBoxplus) {
  const StateLayout L(test::all_states());
  const FilterState x = test::realistic_state();
  std::mt19937_64 rng(12);
  std::normal_distribution<double> n01;
  StateVector d(L.n());
  for (int i = 0; i < L.n(); ++i) d(i) = n01(rng) * test::difference_steps(L)(i) * 100.0;
  d.segment<3>(L.at(Block::Att)) = Eigen::Vector3d(0.4, -1.1, 0.7);
  const StateVector back = boxminus(boxplus(x, d, L), x, L);
  EXPECT_LT((back - d).cwiseAbs().maxCoeff(), 1e-9);
  // Attitude is a left perturbation in ECEF.
  const FilterState y = boxplus(x, d, L);
  const Eigen::Matrix3d expected =
      rot_exp(d.segment<3>(L.at(Block::Att))) * x.nav.q_b_e.toRotationMatrix();
  EXPECT_LT((y.nav.q_b_e.toRotationMatrix() - expected).norm(), 1e-14);
}

// After the update x_post = x_prior (+) d, a prior-tangent error e becomes
// the posterior-tangent error eps with x_prior (+) (d + e) == x_post (+) eps;
// d(eps)/d(e) is J_l(d_psi) on attitude and the identity elsewhere.
TEST(ErrorState, ResetJacobianIsLeftJacobianOnAttitude) {
  const StateLayout L(test::all_states());
  const FilterState prior = test::realistic_state();
  StateVector d = StateVector::Zero(L.n());
  d.segment<3>(L.at(Block::Att)) = Eigen::Vector3d(0.3, -0.5, 0.2);
  d.segment<3>(L.at(Block::Pos)) = Eigen::Vector3d(2.0, -1.0, 0.5);
  d(L.at(Block::GpsTimeOffset)) = 1e-3;
  const FilterState post = boxplus(prior, d, L);
  const StateVector h = test::difference_steps(L);
  MatrixX G(L.n(), L.n());
  for (int j = 0; j < L.n(); ++j) {
    StateVector e = StateVector::Zero(L.n());
    e(j) = h(j);
    const StateVector ep = boxminus(boxplus(prior, d + e, L), post, L);
    const StateVector em = boxminus(boxplus(prior, d - e, L), post, L);
    G.col(j) = (ep - em) / (2.0 * h(j));
  }
  MatrixX expected = MatrixX::Identity(L.n(), L.n());
  const int ia = L.at(Block::Att);
  expected.block<3, 3>(ia, ia) = so3_left_jacobian(d.segment<3>(ia));
  const double err = (G - expected).cwiseAbs().maxCoeff();
  std::printf("[ reset ] max |G_numerical - G| = %.2e\n", err);
  EXPECT_LT(err, 1e-8);
  EXPECT_GT((expected.block<3, 3>(ia, ia) - Eigen::Matrix3d::Identity()).norm(),
            0.1);  // not trivially I
}

}  // namespace
}  // namespace navd
