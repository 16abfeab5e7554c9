// The Gramian's accumulation: independent of where the run is cut into
// chunks, and its info form weighted by R^-1.
#include <gtest/gtest.h>

#include "tests/obs/obs_case.h"

namespace navd::test {
namespace {

double relative_difference(const StateMatrix& a, const StateMatrix& b) { return (a - b).norm() / b.norm(); }

// The whole run's Gramian (referred to its end) from chunks of 0.25 s, 1 s
// and 7 s: the products are cut at different places, the result is the same.
TEST(Gramian, DoesNotDependOnTheWindowSplit) {
  ObsCase c{"obs-circles", 80.0, true, true, 40.0};
  c.chunk_s = 1.0;
  const obs::ObsResult ref = run_case(c);
  ASSERT_GT(ref.chunks.size(), 60u);
  for (double chunk : {0.25, 7.0}) {
    c.chunk_s = chunk;
    const obs::ObsResult r = run_case(c);
    const obs::WindowResult &w = r.windows.back(), &w0 = ref.windows.back();
    EXPECT_LT(relative_difference(w.G.info, w0.G.info), 1e-8) << chunk;
    EXPECT_LT(relative_difference(w.G.plain, w0.G.plain), 1e-8) << chunk;
    // The weak end of the spectrum too, where precision goes first: every
    // singular value down to 1e-12 of the largest, the rank at the info
    // tolerance and the noise-free variance ratios of the table.
    const int n = static_cast<int>(w.info.sv.size());
    for (int i = 0; i < n; ++i)
      if (w0.info.sv(i) > 1e-12 * w0.info.sv(0)) {
        EXPECT_NEAR(w.info.sv(i), w0.info.sv(i), 1e-3 * w0.info.sv(i)) << i;
      }
    EXPECT_EQ(w.info.rank, w0.info.rank);
    EXPECT_LT((w.info.variance_ratio - w0.info.variance_ratio).cwiseAbs().maxCoeff(), 1e-4);
  }
}

// The accumulator fed by hand: the info form is sum Phi^T H^T R^-1 H Phi,
// the plain one the same without R^-1, over a correlated R.
TEST(Gramian, InfoFormIsWeightedByRInverse) {
  const int n = 4;
  GramianAccumulator acc(StateMatrix::Identity(n, n), 10.0);
  StateMatrix Phi = StateMatrix::Identity(n, n);
  Phi(0, 1) = 0.1;
  Phi(2, 3) = -0.2;
  JacobianMatrix H(2, n);
  H << 1, 0, 0.5, 0, 0, 1, 0, 2;
  MeasMatrix R(2, 2);
  R << 0.04, 0.01, 0.01, 0.09;
  Eigen::MatrixXd plain = Eigen::MatrixXd::Zero(n, n), info = plain, product = Eigen::MatrixXd::Identity(n, n);
  for (int k = 1; k <= 5; ++k) {
    acc.on_transition(k * 1'000'000, Phi);
    acc.on_measurement(k * 1'000'000, H, R);
    product = Eigen::MatrixXd(Phi) * product;
    const Eigen::MatrixXd M = Eigen::MatrixXd(H) * product;
    plain += M.transpose() * M;
    info += M.transpose() * Eigen::MatrixXd(R).inverse() * M;
  }
  acc.finish();
  ASSERT_EQ(acc.chunks().size(), 1u);
  const GramianChunk& c = acc.chunks().front();
  EXPECT_LT((Eigen::MatrixXd(c.G.plain) - plain).norm(), 1e-12 * plain.norm());
  EXPECT_LT((Eigen::MatrixXd(c.G.info) - info).norm(), 1e-12 * info.norm());
  EXPECT_EQ(c.measurement_epochs, 5);
}

}  // namespace
}  // namespace navd::test
