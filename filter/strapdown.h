// Strapdown inertial navigation in the ECEF frame.
//
// One step integrates attitude, velocity and position over one IMU interval
// from compensated increments: the coning-corrected rotation vector and the
// rotation- and sculling-corrected velocity increment, both resolved in the
// body frame at the start of the interval.
//
//   C_b_e(k)  = Exp(-w_ie dt) C_b_e(k-1) Exp(dphi)
//   v_e(k)    = v_e(k-1) + C_b_e(k-1) dv  - (Omega_ie C dv dt / 2)
//               + (g_e(r_mid) - 2 Omega_ie v_mid) dt
//   r_e(k)    = r_e(k-1) + (v_e(k-1) + v_e(k)) dt / 2
//
// References: Groves, 2nd ed., sec. 5.2 (ECEF mechanization) and 5.5
// (precision); Savage, "Strapdown Inertial Navigation Integration Algorithm
// Design", JGCD 21(1), 1998 (coning and sculling).
#pragma once

#include <Eigen/Dense>
#include <cstdint>

#include "filter/earth.h"

namespace navd {

/// Navigation state of the IMU centre: ECEF position (m) and velocity (m/s),
/// body-to-ECEF attitude, at time t_ns.
struct NavState {
  std::int64_t t_ns = 0;
  Eigen::Vector3d r_e_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_e_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_b_e = Eigen::Quaterniond::Identity();
};

/// Compensated IMU increments of one interval of length dt_s, in the body
/// frame at the start of the interval.
struct ImuIncrement {
  double dt_s = 0.0;
  Eigen::Vector3d dphi_b_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv_b_mps = Eigen::Vector3d::Zero();
};

/// Increments from two consecutive corrected rate samples (w in rad/s, f in
/// m/s^2), each taken as varying linearly over the interval. The coning term
/// (1/12) w0 x w1 dt^2 and the rotation/sculling integral of alpha x f are
/// exact to second order for linear rates.
ImuIncrement increment_from_rates(const Eigen::Vector3d& w0_radps, const Eigen::Vector3d& f0_mps2,
                                  const Eigen::Vector3d& w1_radps, const Eigen::Vector3d& f1_mps2,
                                  double dt_s);

/// Increments from corrected sensor increments (rad, m/s) of the previous and
/// the current interval: two-sample coning and sculling (Savage 1998).
ImuIncrement increment_from_deltas(const Eigen::Vector3d& dtheta_prev, const Eigen::Vector3d& dv_prev,
                                   const Eigen::Vector3d& dtheta, const Eigen::Vector3d& dv,
                                   double dt_s);

/// Advances s by one interval; s.t_ns advances by dt_s. Renormalizes q_b_e.
void strapdown_step(NavState& s, const ImuIncrement& inc);

/// The same with gravity from a cache that follows s (the filter's own
/// states): within 1e-10 m/s^2 of the exact step's, at a fraction of its cost.
void strapdown_step(NavState& s, const ImuIncrement& inc, earth::GravityCache& gravity);

}  // namespace navd
