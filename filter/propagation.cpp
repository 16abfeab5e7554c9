#include "filter/propagation.h"

#include <cmath>
#include <initializer_list>

#include "filter/earth.h"
#include "filter/rotation.h"

namespace navd {

struct CovariancePropagator::NavRows {
  Eigen::Matrix3d G;         // d(dv)/d(dr)
  Eigen::Matrix3d Om;        // Omega_ie
  Eigen::Matrix3d Fvpsi;     // -[(C f) x]
  RowBlock3 CJf, CJw;        // C df/dx, C dw/dx (3 x n)
};


CovariancePropagator::CovariancePropagator(const FilterConfig& cfg, const StateLayout& L) : L_(L) {
  const int n = L.n();
  q_psd_ = StateVector::Zero(n);
  tau_inv_ = StateVector::Zero(n);
  gm_var_ = StateVector::Zero(n);
  const ImuConfig& imu = cfg.imu;
  const auto set = [&](Block b, double psd) {
    if (L.has(b)) q_psd_.segment(L.at(b), block_size(b)).setConstant(psd);
  };
  set(Block::Vel, imu.accel_vrw_mps_per_sqrts * imu.accel_vrw_mps_per_sqrts);
  set(Block::Att, imu.gyro_arw_rad_per_sqrts * imu.gyro_arw_rad_per_sqrts);
  const auto bias = [&](Block b, double process) {
    if (!L.has(b)) return;
    if (imu.bias_process == BiasProcess::GaussMarkov) {
      tau_inv_.segment<3>(L.at(b)).setConstant(1.0 / imu.bias_tau_s);
      gm_var_.segment<3>(L.at(b)).setConstant(process * process);
    } else {
      set(b, process * process);
    }
  };
  bias(Block::AccelBias, imu.accel_bias_process);
  bias(Block::GyroBias, imu.gyro_bias_process);
  const double pp = imu.param_process * imu.param_process;
  for (Block b : {Block::AccelScale, Block::AccelNonorth, Block::GyroScale, Block::GyroMisalign}) set(b, pp);
  set(Block::AccelTemp, imu.temp_process_C_per_sqrts * imu.temp_process_C_per_sqrts);
  set(Block::MagBias, cfg.mag.bias_process_nT_per_sqrts * cfg.mag.bias_process_nT_per_sqrts);
  const auto chunks = [&](std::initializer_list<Block> blocks, Chunks& c) {
    for (Block b : blocks)
      if (L.has(b))
        for (int k = 0; k < block_size(b); k += 3) c.first[c.count++] = L.at(b) + k;
  };
  chunks({Block::AccelBias, Block::AccelScale, Block::AccelNonorth, Block::AccelTemp}, accel_chunks_);
  chunks({Block::GyroBias, Block::GyroScale, Block::GyroMisalign}, gyro_chunks_);
}

void CovariancePropagator::nav_rows(NavRows& R, const FilterState& x, const Eigen::Vector3d& f,
                                    const Eigen::Vector3d& w, const ImuCorrector& imu) const {
  const Eigen::Matrix3d C = x.nav.q_b_e.toRotationMatrix();
  R.G = earth::gravity_gradient_e(x.nav.r_e_m);
  R.Om = skew(earth::omega_ie_e());
  R.Fvpsi = -skew(C * f);
  // C J on the non-zero chunks of J alone.
  const auto rotate = [&](const RowBlock3& J, const Chunks& ch, RowBlock3& CJ) {
    CJ.setZero(3, L_.n());
    for (int i = 0; i < ch.count; ++i) CJ.middleCols<3>(ch.first[i]) = C * J.middleCols<3>(ch.first[i]);
  };
  RowBlock3 J;
  imu.accel_jacobian(x, f, J);
  rotate(J, accel_chunks_, R.CJf);
  imu.gyro_jacobian(x, w, J);
  rotate(J, gyro_chunks_, R.CJw);
}

StateVector CovariancePropagator::process_noise(double dt) const {
  StateVector q = q_psd_ * dt;
  for (int i = 0; i < L_.n(); ++i)
    if (tau_inv_(i) > 0.0) q(i) += gm_var_(i) * (1.0 - std::exp(-2.0 * dt * tau_inv_(i)));
  return q;
}

// Every product is coefficient-based (lazyProduct): Eigen sends a product of
// run-time size through its blocked GEMM (packing, kernels) once rows + cols +
// depth >= 20, which for these 3 x k by k x n products costs more than the
// arithmetic. Applied to transposes it forms T Phi^T column block by block.
template <typename A, typename Out>
void CovariancePropagator::nav_rows_times(const NavRows& R, const A& a, double dt, Out&& out) const {
  out.template middleRows<3>(0) = a.template middleRows<3>(0) + dt * a.template middleRows<3>(3);
  out.template middleRows<3>(3) =
      a.template middleRows<3>(3) +
      dt * (R.G.lazyProduct(a.template middleRows<3>(0)) - 2.0 * R.Om.lazyProduct(a.template middleRows<3>(3)) +
            R.Fvpsi.lazyProduct(a.template middleRows<3>(6)));
  out.template middleRows<3>(6) =
      a.template middleRows<3>(6) - dt * R.Om.lazyProduct(a.template middleRows<3>(6));
  // The sensor columns in fixed 3-wide chunks, the non-zero ones alone: a
  // run-time inner dimension would make each coefficient a loop of its own.
  for (int i = 0; i < accel_chunks_.count; ++i) {
    const int c = accel_chunks_.first[i];
    out.template middleRows<3>(3) +=
        dt * R.CJf.template middleCols<3>(c).lazyProduct(a.template middleRows<3>(c));
  }
  for (int i = 0; i < gyro_chunks_.count; ++i) {
    const int c = gyro_chunks_.first[i];
    out.template middleRows<3>(6) +=
        dt * R.CJw.template middleCols<3>(c).lazyProduct(a.template middleRows<3>(c));
  }
}

void CovariancePropagator::propagate(StateMatrix& P, const FilterState& x, const Eigen::Vector3d& f,
                                     const Eigen::Vector3d& w, double dt, const ImuCorrector& imu) const {
  NavRows R;
  nav_rows(R, x, f, w, imu);
  const int n = L_.n();
  const int m = n - 9;

  // With P symmetric, T = Phi P has the transpose U = P Phi^T, whose columns
  // are contiguous: its first nine are the nine computed rows of T, the rest
  // P's sensor columns scaled by the sensor rows' diagonal d. The new
  // navigation rows are then Phi's applied to U, vectorized like T's, and the
  // sensor corner is d_i d_j P_ij; both are symmetric as written.
  NavRowBlock T(9, n);  // the navigation rows of Phi P
  nav_rows_times(R, P, dt, T);
  StateVector d = StateVector::Ones(n);
  for (int i = 9; i < n; ++i)
    if (tau_inv_(i) > 0.0) d(i) = std::exp(-dt * tau_inv_(i));
  StateMatrix U(n, n);
  U.leftCols<9>() = T.transpose();
  U.rightCols(m) = P.rightCols(m) * d.tail(m).asDiagonal();
  NavRowBlock V(9, n);  // the navigation rows of Phi P Phi^T
  nav_rows_times(R, U, dt, V);
  P.bottomRightCorner(m, m).array() *= (d.tail(m) * d.tail(m).transpose()).array();
  P.topRows<9>() = V;
  P.bottomLeftCorner(m, 9) = V.rightCols(m).transpose();
  P.topLeftCorner<9, 9>() = 0.5 * (V.leftCols<9>() + V.leftCols<9>().transpose());
  P.diagonal() += process_noise(dt);
}

Eigen::Matrix<double, 9, 9> CovariancePropagator::propagate_nav(const StateMatrix& P, const FilterState& x,
                                                                const Eigen::Vector3d& f, const Eigen::Vector3d& w,
                                                                double dt, const ImuCorrector& imu) const {
  NavRows R;
  nav_rows(R, x, f, w, imu);
  NavRowBlock T(9, L_.n());  // the navigation rows of Phi P
  nav_rows_times(R, P, dt, T);
  // Pn = T Phi^T, by columns: T's fixed 9 x 3 blocks keep the products vectorized.
  Eigen::Matrix<double, 9, 9> Pn;
  Pn.middleCols<3>(0) = T.middleCols<3>(0) + dt * T.middleCols<3>(3);
  Eigen::Matrix<double, 9, 3> Tf = T.middleCols<3>(0) * R.G.transpose() -
                                   2.0 * T.middleCols<3>(3) * R.Om.transpose() +
                                   T.middleCols<3>(6) * R.Fvpsi.transpose();
  for (int i = 0; i < accel_chunks_.count; ++i) {
    const int c = accel_chunks_.first[i];
    Tf.noalias() += T.middleCols<3>(c) * R.CJf.middleCols<3>(c).transpose();
  }
  Pn.middleCols<3>(3) = T.middleCols<3>(3) + dt * Tf;
  Eigen::Matrix<double, 9, 3> Tw = -T.middleCols<3>(6) * R.Om.transpose();
  for (int i = 0; i < gyro_chunks_.count; ++i) {
    const int c = gyro_chunks_.first[i];
    Tw.noalias() += T.middleCols<3>(c) * R.CJw.middleCols<3>(c).transpose();
  }
  Pn.middleCols<3>(6) = T.middleCols<3>(6) + dt * Tw;
  Pn.diagonal() += process_noise(dt).head<9>();
  return Pn;
}

void CovariancePropagator::transition(StateMatrix& Phi, const FilterState& x, const Eigen::Vector3d& f,
                                      const Eigen::Vector3d& w, double dt, const ImuCorrector& imu) const {
  NavRows R;
  nav_rows(R, x, f, w, imu);
  const int n = L_.n();
  Phi.setIdentity(n, n);
  Phi.block<3, 3>(0, 3) += dt * Eigen::Matrix3d::Identity();
  Phi.block<3, 3>(3, 0) += dt * R.G;
  Phi.block<3, 3>(3, 3) += -2.0 * dt * R.Om;
  Phi.block<3, 3>(3, 6) += dt * R.Fvpsi;
  Phi.block<3, 3>(6, 6) += -dt * R.Om;
  Phi.middleRows<3>(3) += dt * R.CJf;
  Phi.middleRows<3>(6) += dt * R.CJw;
  for (int i = 9; i < n; ++i)
    if (tau_inv_(i) > 0.0) Phi(i, i) = std::exp(-dt * tau_inv_(i));
}

}  // namespace navd
