// The true trajectory: closed-form, smooth motion built in the local tangent
// frame n0 (NED at the site origin) and carried into ECEF,
//   r_e(t) = r0_e + C_n0_e p_n0(t),   C_b_e(t) = C_n0_e C_b_n0(t).
// Speed u along the path, path heading psi and grade gamma, body pitch and
// roll offsets are smoothed-trapezoid profiles (profile.h); the velocity is
//   v_n0 = u [cos(gamma) cos(psi), cos(gamma) sin(psi), -sin(gamma)]
// (along body x while the pitch offset is zero and without the vehicle's own
// motion below), acceleration
// and body rate are its analytic derivatives, and the position is the
// integral of v_n0 by Gauss-Legendre quadrature between the profiles' break
// points (the integrand is analytic there; error far below 1e-9 m).
// The vehicle's own motion (VehicleLevels) turns the body away from the path
// in proportion to the lateral acceleration a_lat = u dpsi/dt (sideslip:
// yaw -= k_slip a_lat; body roll out of the turn: roll -= k_roll a_lat) and
// pitches it with the longitudinal one (pitch += k_pitch du/dt); the body
// rates follow from the profiles' second derivatives, still closed-form.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "filter/earth.h"
#include "tools/sim/profile.h"
#include "tools/sim/scenario.h"

namespace navd::sim {

/// The true kinematic state of the IMU centre at time t_s.
struct TruthState {
  double t_s = 0.0;
  Eigen::Vector3d p_n0_m = Eigen::Vector3d::Zero();  // position in the tangent frame
  Eigen::Vector3d v_n0_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_n0_mps2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d C_b_n0 = Eigen::Matrix3d::Identity();
  Eigen::Vector3d w_eb_b_radps = Eigen::Vector3d::Zero();  // body rate relative to the Earth
  // ECEF: r_e, v_e = dr_e/dt, a_e = dv_e/dt (derivatives in the rotating frame).
  Eigen::Vector3d r_e_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_e_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_e_mps2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d C_b_e = Eigen::Matrix3d::Identity();

  /// Specific force in body axes: C_e_b (a_e + 2 Omega_ie v_e - g_e(r_e)).
  Eigen::Vector3d f_b_mps2() const;
  /// Inertial body rate in body axes: w_eb_b + C_e_b w_ie_e.
  Eigen::Vector3d w_ib_b_radps() const;
};

class Trajectory {
 public:
  /// Validates the motion (throws std::runtime_error for an empty segment
  /// list). After the last segment the vehicle keeps its final speed,
  /// heading and attitude (at rest when the last segment stops).
  explicit Trajectory(const Motion& motion, const VehicleLevels& vehicle = {});

  TruthState at(double t_s) const;

  /// Sum of the segment durations (s).
  double motion_duration_s() const { return starts_.back(); }
  const Motion& motion() const { return motion_; }

 private:
  struct Channels {
    ProfileValue speed, yaw, grade, pitch, roll;
  };
  Channels channels(double t_s) const;
  Eigen::Vector3d velocity_n0(double t_s) const;
  Eigen::Vector3d integrate_velocity(double t0_s, double t1_s) const;

  Motion motion_;
  VehicleLevels vehicle_;
  std::vector<double> starts_;  // segment start times; back() is the end
  // Per segment: speed, yaw, grade, pitch, roll pieces.
  std::vector<std::array<ProfilePiece, 5>> pieces_;
  std::vector<double> knots_;             // quadrature break points
  std::vector<Eigen::Vector3d> p_knots_;  // p_n0 at the knots
  Eigen::Vector3d r0_e_;
  Eigen::Matrix3d C_n0_e_;
};

/// The state of a frame i rigidly turned from the body b by C_i_b (i axes to b
/// axes) at the same point: C_i_e = C_b_e C_i_b, w_ei_i = C_b_i w_eb_b (an IMU
/// mounted off the vehicle axes).
TruthState rotated(const TruthState& body, const Eigen::Matrix3d& C_i_b);

}  // namespace navd::sim
