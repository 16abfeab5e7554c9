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

  /// One step's linearization at the state x (start of the interval) with
  /// the interval's mean corrected specific force and rate: the non-zero
  /// blocks of the navigation rows F_n of F, and P F_n^T. It does not depend
  /// on the step's length, so one Step serves the step itself and the
  /// solution's covariance carried over the horizon from the same P and x.
  /// n x 9: the navigation columns of an n x n matrix.
  using NavColumns = Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::ColMajor, kMaxStates, 9>;
  struct Step {
    Eigen::Matrix3d G;      // d(dv)/d(dr), the gravity gradient
    Eigen::Matrix3d Fvpsi;  // d(dv)/d(psi) = -[(C f) x]
    RowBlock3 CJf, CJw;     // C df/dx, C dw/dx (3 x n)
    NavColumns PFt;         // P F_n^T
  };
  void linearize(Step& s, const StateMatrix& P, const FilterState& x, const Eigen::Vector3d& f_b_mps2,
                 const Eigen::Vector3d& w_ib_b_radps, const ImuCorrector& imu) const;

  /// Propagates P over dt_s with the step s, linearized at this P.
  void propagate(StateMatrix& P, const Step& s, double dt_s) const;
  /// The same, linearizing first.
  void propagate(StateMatrix& P, const FilterState& x, const Eigen::Vector3d& f_b_mps2,
                 const Eigen::Vector3d& w_ib_b_radps, double dt_s, const ImuCorrector& imu) const;

  /// The navigation block (the first nine rows and columns) of what propagate
  /// would give, Phi P Phi^T + Q, without forming the sensor rows: O(81 n).
  Eigen::Matrix<double, 9, 9> propagate_nav(const StateMatrix& P, const Step& s, double dt_s) const;
  Eigen::Matrix<double, 9, 9> propagate_nav(const StateMatrix& P, const FilterState& x,
                                            const Eigen::Vector3d& f_b_mps2, const Eigen::Vector3d& w_ib_b_radps,
                                            double dt_s, const ImuCorrector& imu) const;

  /// The dense Phi of the same step (for observability analysis and tests).
  void transition(StateMatrix& Phi, const FilterState& x, const Eigen::Vector3d& f_b_mps2,
                  const Eigen::Vector3d& w_ib_b_radps, double dt_s, const ImuCorrector& imu) const;

  /// Diagonal of the discrete process noise Q over dt_s.
  StateVector process_noise(double dt_s) const;

  /// Factor (>= 1) on the variance of the IMU's white noise (the velocity
  /// and attitude random walks of imu.accel_vrw and imu.gyro_arw): what the
  /// GPS innovations show the motion adds to the sensor's own noise
  /// (filter/gps_consistency.h). 1 at construction.
  void set_white_noise_scale(double k2) { white_scale_ = k2; }

 private:
  // out = a F_n^T (a has n columns).
  template <typename A, typename Out>
  void times_nav_rows_t(const Step& s, const A& a, Out& out) const;
  void nav_rows(Step& s, const FilterState& x, const Eigen::Vector3d& f, const Eigen::Vector3d& w,
                const ImuCorrector& imu) const;
  // Phi_n P Phi_n^T (symmetrized), Phi_n the nine navigation rows of Phi;
  // Pt = P Phi_n^T on the way.
  Eigen::Matrix<double, 9, 9> nav_block(const StateMatrix& P, const Step& s, double dt, NavColumns& P_phit) const;

  StateLayout L_;
  StateVector q_psd_;  // white-noise power spectral density per state
  double white_scale_ = 1.0;  // on the velocity and attitude entries of q_psd_
  StateVector tau_inv_;  // 1/tau of Gauss-Markov states, else 0
  StateVector gm_var_;   // steady-state variance of Gauss-Markov states
  bool gauss_markov_ = false;  // any state is Gauss-Markov (else every sensor row of Phi is the identity's)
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
