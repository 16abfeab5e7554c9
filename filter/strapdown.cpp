#include "filter/strapdown.h"

#include "filter/rotation.h"

namespace navd {

ImuIncrement increment_from_rates(const Eigen::Vector3d& w0, const Eigen::Vector3d& f0,
                                  const Eigen::Vector3d& w1, const Eigen::Vector3d& f1, double dt) {
  // alpha(tau) = w0 tau + dw tau^2/(2T), f(tau) = f0 + df tau/T; integrating
  // alpha x f over the interval gives the rotation-plus-sculling term below.
  const Eigen::Vector3d dw = w1 - w0;
  const Eigen::Vector3d df = f1 - f0;
  const double T2 = dt * dt;
  ImuIncrement inc;
  inc.dt_s = dt;
  inc.dphi_b_rad = 0.5 * (w0 + w1) * dt + (T2 / 12.0) * w0.cross(w1);
  inc.dv_b_mps = 0.5 * (f0 + f1) * dt +
                 T2 * (w0.cross(f0) / 2.0 + w0.cross(df) / 3.0 + dw.cross(f0) / 6.0 + dw.cross(df) / 8.0);
  return inc;
}

ImuIncrement increment_from_deltas(const Eigen::Vector3d& dth_prev, const Eigen::Vector3d& dv_prev,
                                   const Eigen::Vector3d& dth, const Eigen::Vector3d& dv, double dt) {
  ImuIncrement inc;
  inc.dt_s = dt;
  inc.dphi_b_rad = dth + dth_prev.cross(dth) / 12.0;
  inc.dv_b_mps = dv + 0.5 * dth.cross(dv) + (dth_prev.cross(dv) + dv_prev.cross(dth)) / 12.0;
  return inc;
}

namespace {

// gravity: callable giving g_e (m/s^2) at an ECEF position.
template <typename Gravity>
void step(NavState& s, const ImuIncrement& inc, Gravity&& gravity) {
  const double dt = inc.dt_s;
  const Eigen::Vector3d w_ie = earth::omega_ie_e();
  const Eigen::Matrix3d C_old = s.q_b_e.toRotationMatrix();

  // The specific-force increment is resolved with the frame rotated half the
  // Earth rotation of the interval (Groves eq. 5.29-5.30 in first order).
  const Eigen::Vector3d dv_e = C_old * inc.dv_b_mps - 0.5 * dt * w_ie.cross(C_old * inc.dv_b_mps);

  // Gravity and Coriolis at the interval's midpoint; gravity changes so slowly
  // with position that r + v dt/2 is midpoint enough.
  const Eigen::Vector3d g_mid = gravity(s.r_e_m + 0.5 * dt * s.v_e_mps);
  const Eigen::Vector3d v_mid = s.v_e_mps + 0.5 * (dv_e + g_mid * dt);
  const Eigen::Vector3d v_new = s.v_e_mps + dv_e + (g_mid - 2.0 * w_ie.cross(v_mid)) * dt;

  s.r_e_m += 0.5 * dt * (s.v_e_mps + v_new);
  s.v_e_mps = v_new;
  s.q_b_e = (quat_exp(-w_ie * dt) * s.q_b_e * quat_exp(inc.dphi_b_rad)).normalized();
  s.t_ns += static_cast<std::int64_t>(dt * 1e9 + 0.5);
}

}  // namespace

void strapdown_step(NavState& s, const ImuIncrement& inc) {
  step(s, inc, [](const Eigen::Vector3d& r) { return earth::gravity_e(r); });
}

void strapdown_step(NavState& s, const ImuIncrement& inc, earth::GravityCache& gravity) {
  step(s, inc, [&gravity](const Eigen::Vector3d& r) { return gravity.at(r); });
}

}  // namespace navd
