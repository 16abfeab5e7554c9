// Measured optimisation opportunities (docs/performance.md): each pairs the
// library's way of computing something with a candidate replacement, so the
// gain is measured, not guessed. The candidates live here only; they check
// at start-up that they compute what the library does.
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "bench/filter_fixture.h"
#include "filter/earth.h"
#include "filter/rotation.h"

namespace navd::bench {
namespace {

// Column span of the active blocks among bs (as CovariancePropagator has it).
void span(const StateLayout& L, std::initializer_list<Block> bs, int& first, int& count) {
  int lo = kMaxStates, hi = -1;
  for (Block b : bs)
    if (L.has(b)) {
      lo = std::min(lo, L.at(b));
      hi = std::max(hi, L.at(b) + block_size(b));
    }
  first = hi < 0 ? 0 : lo;
  count = hi < 0 ? 0 : hi - lo;
}

// CovariancePropagator::propagate with every product coefficient-based
// (lazyProduct): Eigen sends a product of run-time size through its blocked
// GEMM (packing, kernels) once rows + cols + depth >= 20, which for these
// 3 x k by k x n products costs more than the arithmetic.
void propagate_lazy(const FilterFixture& f, StateMatrix& P, const Eigen::Vector3d& fb, const Eigen::Vector3d& wb) {
  const StateLayout& L = f.L;
  const int n = L.n(), m = n - 9;
  int a0, na, g0, ng;
  span(L, {Block::AccelBias, Block::AccelScale, Block::AccelNonorth, Block::AccelTemp}, a0, na);
  span(L, {Block::GyroBias, Block::GyroScale, Block::GyroMisalign}, g0, ng);
  const double dt = f.dt_s;
  const Eigen::Matrix3d C = f.x.nav.q_b_e.toRotationMatrix();
  const Eigen::Matrix3d G = earth::gravity_gradient_e(f.x.nav.r_e_m);
  const Eigen::Matrix3d Om = skew(earth::omega_ie_e());
  const Eigen::Matrix3d Fvpsi = -skew(C * fb);
  RowBlock3 J, CJf, CJw;
  f.imu.accel_jacobian(f.x, fb, J);
  CJf = C.lazyProduct(J);
  f.imu.gyro_jacobian(f.x, wb, J);
  CJw = C.lazyProduct(J);

  StateMatrix T(n, n);
  T.middleRows<3>(0) = P.middleRows<3>(0) + dt * P.middleRows<3>(3);
  T.middleRows<3>(3) = P.middleRows<3>(3) +
                       dt * (G.lazyProduct(P.middleRows<3>(0)) - 2.0 * Om.lazyProduct(P.middleRows<3>(3)) +
                             Fvpsi.lazyProduct(P.middleRows<3>(6)) +
                             CJf.middleCols(a0, na).lazyProduct(P.middleRows(a0, na)));
  T.middleRows<3>(6) = P.middleRows<3>(6) + dt * (-Om.lazyProduct(P.middleRows<3>(6)) +
                                                  CJw.middleCols(g0, ng).lazyProduct(P.middleRows(g0, ng)));
  T.bottomRows(m) = P.bottomRows(m);  // random-walk sensor states: identity rows

  P.middleCols<3>(0) = T.middleCols<3>(0) + dt * T.middleCols<3>(3);
  P.middleCols<3>(3) =
      T.middleCols<3>(3) +
      dt * (T.middleCols<3>(0).lazyProduct(G.transpose()) - 2.0 * T.middleCols<3>(3).lazyProduct(Om.transpose()) +
            T.middleCols<3>(6).lazyProduct(Fvpsi.transpose()) +
            T.middleCols(a0, na).lazyProduct(CJf.middleCols(a0, na).transpose()));
  P.middleCols<3>(6) = T.middleCols<3>(6) + dt * (-T.middleCols<3>(6).lazyProduct(Om.transpose()) +
                                                  T.middleCols(g0, ng).lazyProduct(CJw.middleCols(g0, ng).transpose()));
  P.rightCols(m) = T.rightCols(m);
  P.diagonal() += f.prop.process_noise(dt);
  P = 0.5 * (P + P.transpose()).eval();
}

void BM_PropagateLazyProducts(benchmark::State& state) {
  const FilterFixture f(config_with_states(static_cast<int>(state.range(0))));
  const Eigen::Vector3d w = f.cur.w_ib_b_radps, a = f.cur.f_b_mps2;
  StateMatrix P_lib = f.P, P = f.P;
  f.prop.propagate(P_lib, f.x, a, w, f.dt_s, f.imu);
  propagate_lazy(f, P, a, w);
  if ((P - P_lib).norm() > 1e-12 * P_lib.norm()) throw std::logic_error("propagate_lazy differs from propagate");
  for (auto _ : state) {
    propagate_lazy(f, P, a, w);
    benchmark::DoNotOptimize(P.data());
    benchmark::ClobberMemory();
  }
}

// Gravity: GeographicLib's NormalGravity::U (what strapdown_step calls, up
// to three times per IMU sample: filter, output predictor, re-propagation)
// against its first-order expansion about a point within a few metres,
// g(r) = g(r0) + G (r - r0), whose error over 10 m is below 1e-7 m/s^2 (checked).
void BM_GravityNormalGravityU(benchmark::State& state) {
  const FilterFixture f(config_with_states(15));
  Eigen::Vector3d r = f.x.nav.r_e_m;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    const Eigen::Vector3d g = earth::gravity_e(r);
    benchmark::DoNotOptimize(g);
  }
}

void BM_GravityLinearised(benchmark::State& state) {
  const FilterFixture f(config_with_states(15));
  const Eigen::Vector3d r0 = f.x.nav.r_e_m, g0 = earth::gravity_e(r0);
  const Eigen::Matrix3d G = earth::gravity_gradient_e(r0);
  Eigen::Vector3d r = r0 + Eigen::Vector3d(3.0, -4.0, 5.0);
  if ((g0 + G * (r - r0) - earth::gravity_e(r)).norm() > 1e-7) throw std::logic_error("linearised gravity is off");
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    const Eigen::Vector3d g = g0 + G * (r - r0);
    benchmark::DoNotOptimize(g);
  }
}

// Navigator::solution's NED covariance, called for every IMU sample: the
// 9 x 9 block-diagonal T P T^T as written (two 9 x 9 products through GEMM)
// against the nine 3 x 3 blocks C P_ij C^T.
using Mat9 = Eigen::Matrix<double, 9, 9>;

void BM_SolutionCovarianceAsWritten(benchmark::State& state) {
  const FilterFixture f(config_with_states(15));
  const Eigen::Matrix3d C_e_n = earth::C_n_e(0.9, 0.07).transpose();
  Mat9 out;
  for (auto _ : state) {
    Mat9 T = Mat9::Zero();
    for (int b = 0; b < 3; ++b) T.block<3, 3>(3 * b, 3 * b) = C_e_n;
    out = T * f.P.topLeftCorner<9, 9>() * T.transpose();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}

void BM_SolutionCovarianceBlocks(benchmark::State& state) {
  const FilterFixture f(config_with_states(15));
  const Eigen::Matrix3d C_e_n = earth::C_n_e(0.9, 0.07).transpose();
  Mat9 out, ref;
  Mat9 T = Mat9::Zero();
  for (int b = 0; b < 3; ++b) T.block<3, 3>(3 * b, 3 * b) = C_e_n;
  ref = T * f.P.topLeftCorner<9, 9>() * T.transpose();
  for (auto _ : state) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out.block<3, 3>(3 * i, 3 * j) = C_e_n * f.P.block<3, 3>(3 * i, 3 * j) * C_e_n.transpose();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  if ((out - ref).norm() > 1e-12 * ref.norm()) throw std::logic_error("block covariance rotation differs");
}

}  // namespace

BENCHMARK(BM_PropagateLazyProducts)->Arg(15)->Arg(18)->Arg(21)->Arg(40);
BENCHMARK(BM_GravityNormalGravityU);
BENCHMARK(BM_GravityLinearised);
BENCHMARK(BM_SolutionCovarianceAsWritten);
BENCHMARK(BM_SolutionCovarianceBlocks);

}  // namespace navd::bench
