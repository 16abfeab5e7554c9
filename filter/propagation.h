// Covariance prediction of the error state over one IMU interval,
//   P <- Phi P Phi^T + Q,   Phi = I + F dt,
// with the ECEF error dynamics (Groves, 2nd ed., sec. 14.2.3, for the left
// attitude error psi):
//   d(dr)/dt  = dv
//   d(dv)/dt  = G dr - 2 Omega_ie dv - [(C f) x] psi + C df
//   d(psi)/dt = -Omega_ie psi + C dw
// with df, dw from ImuCorrector, G the gravity gradient, and the sensor
// states constant (random walk) or first-order Gauss-Markov.
//
// Only the nine navigation rows of F are dense and the sensor rows are
// diagonal, so Phi P Phi^T is formed block-wise: O(9 n^2) instead of O(n^3).
#pragma once

#include <array>

#include "filter/imu_correction.h"

namespace navd {

class CovariancePropagator {
 public:
  CovariancePropagator(const FilterConfig& cfg, const StateLayout& L);

  /// Propagates P over dt_s at the state x (start of the interval) with the
  /// interval's mean corrected specific force and rate.
  void propagate(StateMatrix& P, const FilterState& x, const Eigen::Vector3d& f_b_mps2,
                 const Eigen::Vector3d& w_ib_b_radps, double dt_s, const ImuCorrector& imu) const;

  /// The navigation block (the first nine rows and columns) of what propagate
  /// would give, Phi P Phi^T + Q, without forming the sensor rows: O(81 n).
  Eigen::Matrix<double, 9, 9> propagate_nav(const StateMatrix& P, const FilterState& x,
                                            const Eigen::Vector3d& f_b_mps2, const Eigen::Vector3d& w_ib_b_radps,
                                            double dt_s, const ImuCorrector& imu) const;

  /// The dense Phi of the same step (for observability analysis and tests).
  void transition(StateMatrix& Phi, const FilterState& x, const Eigen::Vector3d& f_b_mps2,
                  const Eigen::Vector3d& w_ib_b_radps, double dt_s, const ImuCorrector& imu) const;

  /// Diagonal of the discrete process noise Q over dt_s.
  StateVector process_noise(double dt_s) const;

 private:
  using NavRowBlock = Eigen::Matrix<double, 9, Eigen::Dynamic, Eigen::ColMajor, 9, kMaxStates>;
  struct NavRows;  // the non-zero blocks of the navigation rows of F
  // out = the nine navigation rows of Phi a (a has the state rows).
  template <typename A, typename Out>
  void nav_rows_times(const NavRows& R, const A& a, double dt, Out&& out) const;
  void nav_rows(NavRows& R, const FilterState& x, const Eigen::Vector3d& f, const Eigen::Vector3d& w,
                const ImuCorrector& imu) const;

  StateLayout L_;
  StateVector q_psd_;  // white-noise power spectral density per state
  StateVector tau_inv_;  // 1/tau of Gauss-Markov states, else 0
  StateVector gm_var_;   // steady-state variance of Gauss-Markov states
  // First columns of the 3-wide chunks of the accelerometer- and gyro-error
  // states (every one of those blocks is 3 or 6 wide): the only columns where
  // d(df)/dx and d(dw)/dx are not zero.
  struct Chunks {
    std::array<int, kMaxStates / 3> first{};
    int count = 0;
  };
  Chunks accel_chunks_, gyro_chunks_;
};

}  // namespace navd
