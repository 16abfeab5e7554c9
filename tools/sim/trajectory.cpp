#include "tools/sim/trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "filter/rotation.h"

namespace navd::sim {
namespace {

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
template <int N>
struct GaussLegendre {
  std::array<double, N> x{}, w{};
  GaussLegendre() {
    for (int i = 0; i < N; ++i) {
      double z = std::cos(M_PI * (i + 0.75) / (N + 0.5));
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= N; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = N * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};

const GaussLegendre<12>& gauss_legendre() {
  static const GaussLegendre<12> gl;
  return gl;
}

constexpr double kMaxKnotSpacing_s = 1.0;

// Index i of the interval [b[i], b[i+1]) holding t, for t within [b.front(), b.back()].
std::size_t interval_index(const std::vector<double>& b, double t) {
  const auto it = std::upper_bound(b.begin(), b.end() - 1, t);
  return static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - b.begin() - 1, 0));
}

}  // namespace

Eigen::Vector3d TruthState::f_b_mps2() const {
  const Eigen::Vector3d w_ie = earth::omega_ie_e();
  return C_b_e.transpose() * (a_e_mps2 + 2.0 * w_ie.cross(v_e_mps) - earth::gravity_e(r_e_m));
}

Eigen::Vector3d TruthState::w_ib_b_radps() const {
  return w_eb_b_radps + C_b_e.transpose() * earth::omega_ie_e();
}

TruthState rotated(const TruthState& body, const Eigen::Matrix3d& C_i_b) {
  TruthState s = body;
  s.C_b_n0 = body.C_b_n0 * C_i_b;
  s.C_b_e = body.C_b_e * C_i_b;
  s.w_eb_b_radps = C_i_b.transpose() * body.w_eb_b_radps;
  return s;
}

Trajectory::Trajectory(const Motion& motion, const VehicleLevels& vehicle)
    : motion_(motion), vehicle_(vehicle) {
  if (motion_.segments.empty()) throw std::runtime_error("trajectory: the motion has no segments");
  r0_e_ = earth::geodetic_to_ecef(motion_.origin);
  C_n0_e_ = earth::C_n_e(motion_.origin.lat_rad, motion_.origin.lon_rad);

  std::array<double, 5> value = {0.0, motion_.initial_yaw_rad, 0.0, 0.0, 0.0};
  double t = 0.0;
  for (const Segment& s : motion_.segments) {
    starts_.push_back(t);
    const std::array<double, 5> target = {s.speed_mps, value[1] + s.yaw_change_rad, s.grade_rad,
                                          s.pitch_rad, s.roll_rad};
    std::array<ProfilePiece, 5> p;
    for (int c = 0; c < 5; ++c) {
      p[c] = {value[c], target[c] - value[c], s.ramp_s, s.duration_s};
      value[c] = target[c];
    }
    pieces_.push_back(p);
    // Break points of the pieces: the integrand is analytic between them.
    for (const double b : {t, t + s.ramp_s, t + s.duration_s - s.ramp_s}) {
      if (knots_.empty() || b > knots_.back()) knots_.push_back(b);
    }
    t += s.duration_s;
  }
  starts_.push_back(t);
  knots_.push_back(t);
  // Subdivide long intervals so that each quadrature spans at most ~1 s.
  std::vector<double> fine;
  for (std::size_t i = 0; i + 1 < knots_.size(); ++i) {
    const int n = static_cast<int>(std::ceil((knots_[i + 1] - knots_[i]) / kMaxKnotSpacing_s));
    for (int k = 0; k < n; ++k) fine.push_back(knots_[i] + (knots_[i + 1] - knots_[i]) * k / n);
  }
  fine.push_back(t);
  knots_ = std::move(fine);
  p_knots_.assign(1, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i + 1 < knots_.size(); ++i) {
    p_knots_.push_back(p_knots_.back() + integrate_velocity(knots_[i], knots_[i + 1]));
  }
}

Trajectory::Channels Trajectory::channels(double t_s) const {
  const double t = std::clamp(t_s, 0.0, starts_.back());
  const std::size_t i = interval_index(starts_, t);
  const double tau = t - starts_[i];
  const auto& p = pieces_[i];
  // Every rate is zero at a piece's ends, so outside the motion the channels
  // hold their end values exactly.
  return {p[0].at(tau), p[1].at(tau), p[2].at(tau), p[3].at(tau), p[4].at(tau)};
}

Eigen::Vector3d Trajectory::velocity_n0(double t_s) const {
  const Channels c = channels(t_s);
  const double cg = std::cos(c.grade.value), sg = std::sin(c.grade.value);
  const double cy = std::cos(c.yaw.value), sy = std::sin(c.yaw.value);
  return c.speed.value * Eigen::Vector3d(cg * cy, cg * sy, -sg);
}

Eigen::Vector3d Trajectory::integrate_velocity(double t0_s, double t1_s) const {
  const auto& gl = gauss_legendre();
  const double half = 0.5 * (t1_s - t0_s), mid = 0.5 * (t0_s + t1_s);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < gl.x.size(); ++i) sum += gl.w[i] * velocity_n0(mid + half * gl.x[i]);
  return half * sum;
}

TruthState Trajectory::at(double t_s) const {
  TruthState s;
  s.t_s = t_s;
  const Channels c = channels(t_s);
  const double cg = std::cos(c.grade.value), sg = std::sin(c.grade.value);
  const double cy = std::cos(c.yaw.value), sy = std::sin(c.yaw.value);
  const Eigen::Vector3d dir(cg * cy, cg * sy, -sg);
  const Eigen::Vector3d ddir_dyaw(-cg * sy, cg * cy, 0.0);
  const Eigen::Vector3d ddir_dgrade(-sg * cy, -sg * sy, -cg);
  const double u = c.speed.value;
  s.v_n0_mps = u * dir;
  s.a_n0_mps2 = c.speed.rate * dir + u * (ddir_dyaw * c.yaw.rate + ddir_dgrade * c.grade.rate);

  const double t = std::clamp(t_s, 0.0, starts_.back());
  const std::size_t k = interval_index(knots_, t);
  s.p_n0_m =
      p_knots_[k] + (t > knots_[k] ? integrate_velocity(knots_[k], t) : Eigen::Vector3d::Zero());
  // After the motion the vehicle keeps its final (constant) velocity.
  if (t_s > t) s.p_n0_m += s.v_n0_mps * (t_s - t);

  // Body attitude z-y-x: yaw psi, pitch theta = grade + pitch offset, roll phi;
  // body rate from the Euler rates (Titterton & Weston eq. 3.47).
  double phi = c.roll.value, theta = c.grade.value + c.pitch.value, psi = c.yaw.value;
  double dphi = c.roll.rate, dtheta = c.grade.rate + c.pitch.rate, dpsi = c.yaw.rate;
  if (vehicle_.any()) {
    const double a_lat = u * c.yaw.rate, da_lat = c.speed.rate * c.yaw.rate + u * c.yaw.accel;
    phi -= vehicle_.roll_rad_per_mps2 * a_lat;
    dphi -= vehicle_.roll_rad_per_mps2 * da_lat;
    theta += vehicle_.pitch_rad_per_mps2 * c.speed.rate;
    dtheta += vehicle_.pitch_rad_per_mps2 * c.speed.accel;
    psi -= vehicle_.sideslip_rad_per_mps2 * a_lat;
    dpsi -= vehicle_.sideslip_rad_per_mps2 * da_lat;
  }
  s.C_b_n0 = euler_to_C_b_n(phi, theta, psi);
  const double sf = std::sin(phi), cf = std::cos(phi), st = std::sin(theta), ct = std::cos(theta);
  s.w_eb_b_radps = {dphi - dpsi * st, dtheta * cf + dpsi * ct * sf, -dtheta * sf + dpsi * ct * cf};

  s.r_e_m = r0_e_ + C_n0_e_ * s.p_n0_m;
  s.v_e_mps = C_n0_e_ * s.v_n0_mps;
  s.a_e_mps2 = C_n0_e_ * s.a_n0_mps2;
  s.C_b_e = C_n0_e_ * s.C_b_n0;
  return s;
}

}  // namespace navd::sim
