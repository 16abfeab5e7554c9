#include "filter/propagation.h"

#include <cmath>
#include <initializer_list>

#include "filter/earth.h"
#include "filter/rotation.h"

namespace navd {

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
      gauss_markov_ = true;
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

void CovariancePropagator::nav_rows(Step& s, const FilterState& x, const Eigen::Vector3d& f,
                                    const Eigen::Vector3d& w, const ImuCorrector& imu) const {
  const Eigen::Matrix3d C = x.nav.q_b_e.toRotationMatrix();
  s.G = earth::gravity_gradient_e(x.nav.r_e_m);
  s.Fvpsi = -skew(C * f);
  // C J on the non-zero chunks of J alone.
  const auto rotate = [&](const RowBlock3& J, const Chunks& ch, RowBlock3& CJ) {
    CJ.setZero(3, L_.n());
    for (int i = 0; i < ch.count; ++i) CJ.middleCols<3>(ch.first[i]) = C * J.middleCols<3>(ch.first[i]);
  };
  RowBlock3 J;
  imu.accel_jacobian(x, f, J);
  rotate(J, accel_chunks_, s.CJf);
  imu.gyro_jacobian(x, w, J);
  rotate(J, gyro_chunks_, s.CJw);
}

void CovariancePropagator::linearize(Step& s, const StateMatrix& P, const FilterState& x, const Eigen::Vector3d& f,
                                     const Eigen::Vector3d& w, const ImuCorrector& imu) const {
  nav_rows(s, x, f, w, imu);
  s.PFt.resize(L_.n(), 9);
  times_nav_rows_t(s, P, s.PFt);
}

StateVector CovariancePropagator::process_noise(double dt) const {
  StateVector q = q_psd_ * dt;
  // Vel and Att are always on and side by side (filter/state_layout.h).
  if (white_scale_ != 1.0) q.segment<6>(L_.at(Block::Vel)) *= white_scale_;
  if (!gauss_markov_) return q;
  for (int i = 0; i < L_.n(); ++i)
    if (tau_inv_(i) > 0.0) q(i) += gm_var_(i) * (1.0 - std::exp(-2.0 * dt * tau_inv_(i)));
  return q;
}

// out = a F_n^T: column r of out is the combination of a's columns that row
// r of F names. The columns are contiguous, so each term is one vectorized
// axpy of a's column length, and the structural zeros of the blocks are
// skipped: Omega_ie has two non-zero entries, since the Earth turns about the
// ECEF z axis.
template <typename A, typename Out>
void CovariancePropagator::times_nav_rows_t(const Step& s, const A& a, Out& out) const {
  constexpr double w = earth::kOmega_ie_radps;
  for (int i = 0; i < 3; ++i) {
    out.col(i) = a.col(3 + i);
    out.col(3 + i) = s.G(i, 0) * a.col(0) + s.G(i, 1) * a.col(1) + s.G(i, 2) * a.col(2) +
                     s.Fvpsi(i, 0) * a.col(6) + s.Fvpsi(i, 1) * a.col(7) + s.Fvpsi(i, 2) * a.col(8);
  }
  out.col(3) += (2.0 * w) * a.col(4);  // Coriolis, -2 Omega_ie dv
  out.col(4) -= (2.0 * w) * a.col(3);
  out.col(6) = w * a.col(7);  // -Omega_ie psi
  out.col(7) = -w * a.col(6);
  out.col(8).setZero();
  const auto sensor = [&](const RowBlock3& CJ, const Chunks& ch, int row) {
    for (int k = 0; k < ch.count; ++k) {
      const int c = ch.first[k];
      for (int i = 0; i < 3; ++i)
        out.col(row + i) += CJ(i, c) * a.col(c) + CJ(i, c + 1) * a.col(c + 1) + CJ(i, c + 2) * a.col(c + 2);
    }
  };
  sensor(s.CJf, accel_chunks_, 3);
  sensor(s.CJw, gyro_chunks_, 6);
}

// Phi_n = [I 0] + dt F_n, so P Phi_n^T = P's first nine columns + dt P F_n^T,
// which is (Phi_n P)^T as P is symmetric; its transpose T = Phi_n P has the
// contiguous columns that give T Phi_n^T the same way.
Eigen::Matrix<double, 9, 9> CovariancePropagator::nav_block(const StateMatrix& P, const Step& s, double dt,
                                                            NavColumns& P_phit) const {
  P_phit = P.leftCols<9>() + dt * s.PFt;
  const Eigen::Matrix<double, 9, Eigen::Dynamic, Eigen::ColMajor, 9, kMaxStates> T = P_phit.transpose();
  Eigen::Matrix<double, 9, 9> TFt;
  times_nav_rows_t(s, T, TFt);
  Eigen::Matrix<double, 9, 9> Pn = T.leftCols<9>() + dt * TFt;
  return 0.5 * (Pn + Pn.transpose());
}

void CovariancePropagator::propagate(StateMatrix& P, const Step& s, double dt) const {
  const int n = L_.n();
  const int m = n - 9;
  // With the sensor rows of Phi diagonal (d), Phi P Phi^T is, block by block:
  // the navigation corner Phi_n P Phi_n^T, the sensor-navigation block
  // d_i (P Phi_n^T)_ij, and the sensor corner d_i d_j P_ij.
  NavColumns Pt(n, 9);
  const Eigen::Matrix<double, 9, 9> Pn = nav_block(P, s, dt, Pt);
  if (gauss_markov_) {
    StateVector d = StateVector::Ones(n);
    for (int i = 9; i < n; ++i)
      if (tau_inv_(i) > 0.0) d(i) = std::exp(-dt * tau_inv_(i));
    P.bottomRightCorner(m, m).array() *= (d.tail(m) * d.tail(m).transpose()).array();
    P.bottomLeftCorner(m, 9) = d.tail(m).asDiagonal() * Pt.bottomRows(m);
  } else {  // random walks: d is one
    P.bottomLeftCorner(m, 9) = Pt.bottomRows(m);
  }
  P.topRightCorner(9, m) = P.bottomLeftCorner(m, 9).transpose();
  P.topLeftCorner<9, 9>() = Pn;
  P.diagonal() += process_noise(dt);
}

void CovariancePropagator::propagate(StateMatrix& P, const FilterState& x, const Eigen::Vector3d& f,
                                     const Eigen::Vector3d& w, double dt, const ImuCorrector& imu) const {
  Step s;
  linearize(s, P, x, f, w, imu);
  propagate(P, s, dt);
}

Eigen::Matrix<double, 9, 9> CovariancePropagator::propagate_nav(const StateMatrix& P, const Step& s,
                                                                double dt) const {
  NavColumns Pt(L_.n(), 9);
  Eigen::Matrix<double, 9, 9> Pn = nav_block(P, s, dt, Pt);
  Pn.diagonal() += process_noise(dt).head<9>();
  return Pn;
}

Eigen::Matrix<double, 9, 9> CovariancePropagator::propagate_nav(const StateMatrix& P, const FilterState& x,
                                                                const Eigen::Vector3d& f, const Eigen::Vector3d& w,
                                                                double dt, const ImuCorrector& imu) const {
  Step s;
  linearize(s, P, x, f, w, imu);
  return propagate_nav(P, s, dt);
}

void CovariancePropagator::transition(StateMatrix& Phi, const FilterState& x, const Eigen::Vector3d& f,
                                      const Eigen::Vector3d& w, double dt, const ImuCorrector& imu) const {
  Step s;
  nav_rows(s, x, f, w, imu);
  const Eigen::Matrix3d Om = skew(earth::omega_ie_e());
  const int n = L_.n();
  Phi.setIdentity(n, n);
  Phi.block<3, 3>(0, 3) += dt * Eigen::Matrix3d::Identity();
  Phi.block<3, 3>(3, 0) += dt * s.G;
  Phi.block<3, 3>(3, 3) += -2.0 * dt * Om;
  Phi.block<3, 3>(3, 6) += dt * s.Fvpsi;
  Phi.block<3, 3>(6, 6) += -dt * Om;
  Phi.middleRows<3>(3) += dt * s.CJf;
  Phi.middleRows<3>(6) += dt * s.CJw;
  for (int i = 9; i < n; ++i)
    if (tau_inv_(i) > 0.0) Phi(i, i) = std::exp(-dt * tau_inv_(i));
}

}  // namespace navd
