// The iterated update is Gauss-Newton on the MAP cost: checked against an
// independent Levenberg-Marquardt minimisation of that cost, against the
// Kalman filter on a linear model, and for its gating.
#include "filter/iekf.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <utility>

#include "filter/chi_square.h"
#include "filter/fuse_gps.h"
#include "filter/fuse_mag.h"
#include "filter_fixtures.h"

namespace navd {
namespace {

using test::MatrixX;
using test::VectorX;

// A magnetometer vector measurement of a prior whose attitude is 35 deg off:
// far outside the range where one linearization holds.
struct MagCase {
  StateLayout L{StateSelection{}};
  FilterState prior = test::realistic_state(21);
  FilterState truth;
  StateMatrix P;
  MagVectorModel mag{L};
  Eigen::Vector3d B_ref_e;

  MagCase() {
    const int n = L.n();
    StateVector d_true = StateVector::Zero(n);
    d_true.segment<3>(L.at(Block::Att)) =
        35.0 * kDegToRad * Eigen::Vector3d(0.6, -0.3, 0.74).normalized();
    truth = boxplus(prior, d_true, L);
    const Geodetic g = earth::ecef_to_geodetic(prior.nav.r_e_m);
    B_ref_e = earth::C_n_e(g.lat_rad, g.lon_rad) * Eigen::Vector3d(18500.0, 300.0, 46000.0);
    // Exact: the truth (with the known bias) explains it to zero residual.
    mag.set(truth.nav.q_b_e.conjugate() * B_ref_e + prior.mag_bias_b_nT, B_ref_e, 1.0);
    StateVector sig = test::difference_steps(L) * 10.0;
    sig.segment<3>(L.at(Block::Att)).setConstant(30.0 * kDegToRad);
    P = sig.cwiseAbs2().asDiagonal();
  }

  VectorX residual(const StateVector& d) const {
    MeasVector r = MeasVector::Zero(3);
    JacobianMatrix H = JacobianMatrix::Zero(3, L.n());
    mag.evaluate(boxplus(prior, d, L), 0, r, H);
    return r;
  }

  // |d|^2_{P^-1} + |r(prior (+) d)|^2_{R^-1}, R = 1 nT^2 I.
  double cost(const StateVector& d) const {
    const MatrixX Pd = P;
    return d.dot(Pd.ldlt().solve(VectorX(d))) + residual(d).squaredNorm();
  }

  // d r(prior (+) d) / d(d) by central differences in the prior's tangent space.
  MatrixX residual_jacobian(const StateVector& d) const {
    MatrixX J(3, L.n());
    for (int j = 0; j < L.n(); ++j) {
      const double h = j >= L.at(Block::Att) && j < L.at(Block::Att) + 3 ? 1e-6 : 1e-3;
      StateVector e = StateVector::Zero(L.n());
      e(j) = h;
      J.col(j) = (residual(d + e) - residual(d - e)) / (2.0 * h);
    }
    return J;
  }

  // Levenberg-Marquardt on the cost above, with numerical Jacobians, then
  // plain Gauss-Newton steps to polish where cost differences drown in rounding.
  StateVector minimise() const {
    const int n = L.n();
    const MatrixX Pinv = MatrixX(P).inverse();
    StateVector d = StateVector::Zero(n);
    double lambda = 1e-3, c = cost(d);
    for (int it = 0; it < 500; ++it) {
      const MatrixX J = residual_jacobian(d);
      const VectorX r = residual(d);
      const MatrixX A = Pinv + J.transpose() * J;
      const VectorX g = Pinv * VectorX(d) + J.transpose() * r;
      MatrixX Ad = A;
      Ad.diagonal() += lambda * A.diagonal();
      const VectorX step = -Ad.ldlt().solve(g);
      const StateVector trial = d + StateVector(step);
      const double ct = cost(trial);
      if (ct < c) {
        d = trial;
        c = ct;
        lambda = std::max(lambda / 10.0, 1e-12);
        if (step.norm() < 1e-14) break;
      } else {
        lambda *= 10.0;
        if (lambda > 1e12) break;
      }
    }
    for (int it = 0; it < 10; ++it) {
      const MatrixX J = residual_jacobian(d);
      const VectorX g = Pinv * VectorX(d) + J.transpose() * residual(d);
      d -= StateVector((Pinv + J.transpose() * J).ldlt().solve(g));
    }
    return d;
  }
};

TEST(IteratedUpdate, ConvergedUpdateIsTheMapEstimateOfAStronglyNonlinearMagCase) {
  const MagCase c;
  FilterState x = c.prior;
  StateMatrix P = c.P;
  const IteratedUpdate iekf(c.L, 50, 1e-12);
  const MeasurementModel* models[] = {&c.mag};
  const double gate[] = {0.0};
  const UpdateStats st = iekf.update(x, P, models, 1, gate);
  ASSERT_TRUE(st.converged);
  EXPECT_FALSE(st.numerical_fault);
  EXPECT_GT(st.iterations, 2);

  const StateVector d_iekf = boxminus(x, c.prior, c.L);
  const StateVector d_star = c.minimise();
  const int ia = c.L.at(Block::Att);
  const double diff_att = (d_iekf.segment<3>(ia) - d_star.segment<3>(ia)).norm();
  std::printf(
      "[ IEKF vs LM ] %d iterations; |d_iekf - d*| attitude %.2e rad, all %.2e; cost %.6e vs "
      "%.6e\n",
      st.iterations, diff_att, (d_iekf - d_star).norm(), c.cost(d_iekf), c.cost(d_star));
  EXPECT_LT(diff_att, 1e-8);
  EXPECT_LT((d_iekf - d_star).cwiseAbs().maxCoeff(), 1e-8);
  // The measurement is exact and sharp: the MAP attitude reproduces it.
  EXPECT_LT(c.residual(d_star).norm(), 1e-3);

  // The posterior covariance is the inverse Hessian of the cost at the
  // optimum, moved to the posterior's tangent space by J_l(d_psi).
  const MatrixX Jr = c.residual_jacobian(d_star);
  const MatrixX info = MatrixX(c.P).inverse() + Jr.transpose() * Jr;
  MatrixX G = MatrixX::Identity(c.L.n(), c.L.n());
  G.block<3, 3>(ia, ia) = so3_left_jacobian(d_star.segment<3>(ia));
  const MatrixX P_expected = G * info.inverse() * G.transpose();
  const MatrixX Pm = P;
  double worst = 0.0;
  for (int i = 0; i < c.L.n(); ++i)
    for (int j = 0; j < c.L.n(); ++j)
      worst = std::max(worst, std::fabs(Pm(i, j) - P_expected(i, j)) /
                                  std::sqrt(P_expected(i, i) * P_expected(j, j)));
  std::printf("[ IEKF posterior covariance ] worst correlation-scaled difference %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(IteratedUpdate, SingleIterationIsTheEkfAndMissesTheMapEstimate) {
  const MagCase c;
  const MeasurementModel* models[] = {&c.mag};
  const double gate[] = {0.0};
  FilterState x1 = c.prior, x50 = c.prior;
  StateMatrix P1 = c.P, P50 = c.P;
  const UpdateStats s1 = IteratedUpdate(c.L, 1, 1e-12).update(x1, P1, models, 1, gate);
  IteratedUpdate(c.L, 50, 1e-12).update(x50, P50, models, 1, gate);
  EXPECT_EQ(s1.iterations, 1);
  EXPECT_FALSE(s1.converged);
  const StateVector d1 = boxminus(x1, c.prior, c.L), d50 = boxminus(x50, c.prior, c.L);
  const double cost1 = c.cost(d1), cost50 = c.cost(d50);
  const int ia = c.L.at(Block::Att);
  std::printf("[ EKF vs IEKF ] cost %.3e vs %.3e; attitude differs by %.2f deg\n", cost1, cost50,
              (d1.segment<3>(ia) - d50.segment<3>(ia)).norm() / kDegToRad);
  EXPECT_GT(cost1, 100.0 * cost50);
  EXPECT_GT((d1.segment<3>(ia) - d50.segment<3>(ia)).norm(), 0.1 * kDegToRad);

  // The one-step answer is the EKF: d = K r with K from the model's H at the
  // prior. (The model's own H, checked in jacobian_test: the radial part of
  // r, ~9000 nT here, is weighted by R = 1 nT^2 and must meet H's exact null
  // vector, so a 1e-11 relative Jacobian error would move d by 1e-3.)
  MeasVector r0 = MeasVector::Zero(3);
  JacobianMatrix H0 = JacobianMatrix::Zero(3, c.L.n());
  c.mag.evaluate(c.prior, 0, r0, H0);
  const MatrixX H = H0;
  const MatrixX Pm = c.P;
  const MatrixX K =
      Pm * H.transpose() * (H * Pm * H.transpose() + MatrixX::Identity(3, 3)).inverse();
  const VectorX d_ekf = K * VectorX(r0);
  EXPECT_LT((VectorX(d1) - d_ekf).norm(), 1e-6 * d_ekf.norm());
}

// With a linear model (no lever arm, no time offset) every iteration count
// gives the Kalman filter: x + K r, (I - K H) P.
TEST(IteratedUpdate, LinearModelUpdateEqualsTheKalmanFilter) {
  const StateLayout L{StateSelection{}};
  FilterState prior = test::realistic_state(5);
  prior.lever_arm_b_m.setZero();
  prior.gps_time_offset_s = 0.0;
  const int n = L.n();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;
  MatrixX A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = n01(rng);
  const VectorX sig = test::difference_steps(L).head(n) * 5.0;
  const MatrixX P0 =
      sig.asDiagonal() * (A * A.transpose() / n + MatrixX::Identity(n, n)) * sig.asDiagonal();
  GpsPositionModel gps(L);
  const Eigen::Matrix3d R = Eigen::Vector3d(0.04, 0.09, 0.16).asDiagonal();
  gps.set(prior.nav.r_e_m + Eigen::Vector3d(1.0, -2.0, 0.5), R, 0.0);
  MatrixX H = MatrixX::Zero(3, n);
  H.block<3, 3>(0, L.at(Block::Pos)).setIdentity();
  const MatrixX K = P0 * H.transpose() * (H * P0 * H.transpose() + MatrixX(R)).inverse();
  const VectorX dx = K * Eigen::Vector3d(1.0, -2.0, 0.5);
  const MatrixX P_kf = (MatrixX::Identity(n, n) - K * H) * P0;
  for (int iterations : {1, 5}) {
    FilterState x = prior;
    StateMatrix P = P0;
    const MeasurementModel* models[] = {&gps};
    const double gate[] = {0.0};
    IteratedUpdate(L, iterations, 1e-12).update(x, P, models, 1, gate);
    const StateVector d = boxminus(x, prior, L);
    EXPECT_LT((VectorX(d) - dx).norm(), 1e-9 * dx.norm()) << iterations << " iterations";
    // The reset has J_l(d_psi) on attitude; compare before it acts on it.
    MatrixX G = MatrixX::Identity(n, n);
    G.block<3, 3>(L.at(Block::Att), L.at(Block::Att)) =
        so3_left_jacobian(d.segment<3>(L.at(Block::Att)));
    const MatrixX P_exp = G * P_kf * G.transpose();
    EXPECT_LT((MatrixX(P) - P_exp).norm(), 1e-9 * P_exp.norm()) << iterations << " iterations";
  }
}

// Innovation r = chol(S) u scaled to a chosen NIS.
Eigen::Vector3d innovation_with_nis(const MeasurementModel& m, const StateLayout& L,
                                    const FilterState& x, const StateMatrix& P,
                                    const Eigen::Vector3d& u, double nis) {
  MeasVector r = MeasVector::Zero(3);
  JacobianMatrix H = JacobianMatrix::Zero(3, L.n());
  MeasMatrix R = MeasMatrix::Zero(3, 3);
  m.evaluate(x, 0, r, H);
  m.noise(0, R);
  const Eigen::Matrix3d S = H * P * H.transpose() + R;
  return Eigen::LLT<Eigen::Matrix3d>(S).matrixL() * u.normalized() * std::sqrt(nis);
}

TEST(IteratedUpdate, GateRejectsA100SigmaOutlierAndAcceptsAConsistentMeasurement) {
  const StateLayout L{StateSelection{}};
  const FilterState prior = test::realistic_state(6);
  StateVector sig = test::difference_steps(L) * 2.0;
  const StateMatrix P0 = sig.cwiseAbs2().asDiagonal();
  GpsPositionModel good(L), bad(L);
  const Eigen::Matrix3d R = 0.01 * Eigen::Matrix3d::Identity();
  // The model's prediction at the prior, then an innovation of chosen size.
  good.set(Eigen::Vector3d::Zero(), R, 0.02);
  bad.set(Eigen::Vector3d::Zero(), R, 0.02);
  MeasVector r0 = MeasVector::Zero(3);
  JacobianMatrix H0 = JacobianMatrix::Zero(3, L.n());
  good.evaluate(prior, 0, r0, H0);
  const Eigen::Vector3d h0 = -r0;
  good.set(h0 + innovation_with_nis(good, L, prior, P0, Eigen::Vector3d(1, 2, -1), 0.7), R, 0.02);
  bad.set(h0 + innovation_with_nis(bad, L, prior, P0, Eigen::Vector3d(0, 1, 0), 100.0 * 100.0), R,
          0.02);

  const double gate = chi_square_quantile(0.9999, 3);
  const MeasurementModel* models[] = {&good, &bad};
  const double gates[] = {gate, gate};
  FilterState x = prior;
  StateMatrix P = P0;
  const UpdateStats st = IteratedUpdate(L, 3, 1e-12).update(x, P, models, 2, gates);
  ASSERT_EQ(st.models, 2);
  EXPECT_TRUE(st.outcome[0].accepted);
  EXPECT_FALSE(st.outcome[1].accepted);
  EXPECT_EQ(st.outcome[0].type, MeasType::GpsPos);
  EXPECT_EQ(st.outcome[1].dim, 3);
  EXPECT_NEAR(st.outcome[0].nis, 0.7, 1e-9);
  EXPECT_NEAR(st.outcome[1].nis, 1e4, 1e-6);
  std::printf("[ gating ] NIS %.4f accepted, %.1f rejected (gate %.3f)\n", st.outcome[0].nis,
              st.outcome[1].nis, gate);

  // Only the good one was fused: the same as fusing it alone.
  FilterState x_alone = prior;
  StateMatrix P_alone = P0;
  const MeasurementModel* only[] = {&good};
  IteratedUpdate(L, 3, 1e-12).update(x_alone, P_alone, only, 1, gates);
  EXPECT_LT(boxminus(x, x_alone, L).norm(), 1e-12);
  EXPECT_LT((P - P_alone).norm(), 1e-15 * P_alone.norm());
  EXPECT_GT(boxminus(x, prior, L).norm(), 0.0);
  // And with the outlier first in the batch, so the fused rows are not the leading ones.
  FilterState x_swapped = prior;
  StateMatrix P_swapped = P0;
  const MeasurementModel* swapped[] = {&bad, &good};
  IteratedUpdate(L, 3, 1e-12).update(x_swapped, P_swapped, swapped, 2, gates);
  EXPECT_LT(boxminus(x_swapped, x_alone, L).norm(), 1e-12);
  EXPECT_LT((P_swapped - P_alone).norm(), 1e-15 * P_alone.norm());

  // The outlier alone changes nothing.
  FilterState x_bad = prior;
  StateMatrix P_bad = P0;
  const MeasurementModel* outlier[] = {&bad};
  const UpdateStats sb = IteratedUpdate(L, 3, 1e-12).update(x_bad, P_bad, outlier, 1, gates);
  EXPECT_FALSE(sb.outcome[0].accepted);
  EXPECT_EQ(sb.iterations, 0);
  EXPECT_EQ(boxminus(x_bad, prior, L).norm(), 0.0);
  EXPECT_EQ((P_bad - P0).norm(), 0.0);

  // Without a gate the outlier is fused.
  const double no_gate[] = {0.0};
  const UpdateStats sn = IteratedUpdate(L, 3, 1e-12).update(x_bad, P_bad, outlier, 1, no_gate);
  EXPECT_TRUE(sn.outcome[0].accepted);
}

// Above its Huber NIS c a fix is fused with R / w, w = sqrt(c / NIS): the
// same update as a model with that noise, smaller than the unweighted one;
// below c nothing changes.
TEST(IteratedUpdate, HuberDownWeightsAFixAboveItsNisAndLeavesOthersAlone) {
  const StateLayout L{StateSelection{}};
  const FilterState prior = test::realistic_state(8);
  StateVector sig = test::difference_steps(L) * 2.0;
  const StateMatrix P0 = sig.cwiseAbs2().asDiagonal();
  // Noise as large as the prior's position variance, so that weighting it matters.
  const Eigen::Matrix3d R = P0.block<3, 3>(L.at(Block::Pos), L.at(Block::Pos)).diagonal().mean() *
                            Eigen::Matrix3d::Identity();
  GpsPositionModel probe(L);
  probe.set(Eigen::Vector3d::Zero(), R, 0.02);
  MeasVector r0 = MeasVector::Zero(3);
  JacobianMatrix H0 = JacobianMatrix::Zero(3, L.n());
  probe.evaluate(prior, 0, r0, H0);
  const double c = chi_square_quantile(0.9999, 3);
  const double gate[] = {chi_square_quantile(1.0 - 1e-9, 3)};
  auto fused = [&](const GpsPositionModel& m, UpdateStats* st) {
    FilterState x = prior;
    StateMatrix P = P0;
    const MeasurementModel* models[] = {&m};
    const UpdateStats s = IteratedUpdate(L, 3, 1e-12).update(x, P, models, 1, gate);
    if (st) *st = s;
    return std::make_pair(VectorX(boxminus(x, prior, L)), MatrixX(P));
  };
  for (const double nis : {40.0, 5.0}) {
    const Eigen::Vector3d z = -r0.head<3>() + innovation_with_nis(probe, L, prior, P0, Eigen::Vector3d(1, -2, 1), nis);
    GpsPositionModel robust(L), plain(L), reweighted(L);
    robust.set(z, R, 0.02);
    robust.set_huber_nis(c);
    plain.set(z, R, 0.02);
    const double w = nis > c ? std::sqrt(c / nis) : 1.0;
    reweighted.set(z, R / w, 0.02);
    UpdateStats st;
    const auto [d_robust, P_robust] = fused(robust, &st);
    const auto [d_plain, P_plain] = fused(plain, nullptr);
    const auto [d_rew, P_rew] = fused(reweighted, nullptr);
    ASSERT_TRUE(st.outcome[0].accepted) << nis;
    EXPECT_NEAR(st.outcome[0].nis, nis, 1e-6 * nis);
    EXPECT_NEAR(st.outcome[0].weight, w, 1e-9 * w) << nis;
    EXPECT_LT((d_robust - d_rew).norm(), 1e-9 * d_rew.norm()) << nis;
    EXPECT_LT((P_robust - P_rew).norm(), 1e-9 * P_rew.norm()) << nis;
    // R is isotropic: each component of the position correction shrinks.
    const int ip = L.at(Block::Pos);
    if (nis > c)
      EXPECT_LT(d_robust.segment<3>(ip).norm(), 0.9 * d_plain.segment<3>(ip).norm()) << "down-weighted at NIS " << nis;
    else
      EXPECT_LT((d_robust - d_plain).norm(), 1e-12 * d_plain.norm()) << "untouched at NIS " << nis;
  }
}

TEST(IteratedUpdate, RejectsInvalidSettings) {
  const StateLayout L{StateSelection{}};
  EXPECT_THROW(IteratedUpdate(L, 0, 1e-9), std::invalid_argument);
  EXPECT_THROW(IteratedUpdate(L, 3, -1.0), std::invalid_argument);
}

TEST(ChiSquare, QuantilesMatchTables) {
  EXPECT_NEAR(chi_square_quantile(0.95, 1), 3.841459, 1e-6);
  EXPECT_NEAR(chi_square_quantile(0.95, 3), 7.814728, 1e-6);
  EXPECT_NEAR(chi_square_quantile(0.9999, 3), 21.10751, 1e-5);
  EXPECT_NEAR(chi_square_quantile(0.99, 2), 9.210340, 1e-6);
}

TEST(ChiSquare, CdfInvertsQuantile) {
  for (int k : {1, 2, 3, 6, 24})
    for (double p : {0.01, 0.5, 0.9, 0.9999})
      EXPECT_NEAR(chi_square_cdf(chi_square_quantile(p, k), k), p, 1e-10);
  // k = 2: the cdf is 1 - exp(-x/2).
  EXPECT_NEAR(chi_square_cdf(3.0, 2), 1.0 - std::exp(-1.5), 1e-12);
}

}  // namespace
}  // namespace navd
