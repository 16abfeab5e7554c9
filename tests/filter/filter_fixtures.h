// Shared fixtures of the filter tests: state selections, a realistic filter
// state near Delft, and central-difference Jacobians in error coordinates.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <random>

#include "core/units.h"
#include "filter/earth.h"
#include "filter/filter_config.h"
#include "filter/filter_state.h"
#include "filter/rotation.h"

namespace navd::test {


/// Every optional block on: the 42-state filter.
inline StateSelection all_states() {
  StateSelection s;
  s.accel_scale = s.accel_nonorth = s.gyro_scale = s.gyro_misalign = true;
  s.accel_temp = s.mag_bias = s.lever_arm = s.gps_time_offset = s.mount = true;
  return s;
}

/// The angle (rad) of the rotation taking A to B.
inline double angle_between(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return rot_log(B * A.transpose()).norm();
}

/// A config with a third-order thermal model of realistic size (about 1 mg
/// over 10 degC) and the given states.
inline FilterConfig test_config(const StateSelection& sel) {
  FilterConfig c;
  c.states = sel;
  c.imu.thermal.order = 3;
  c.imu.thermal.T_ref_C = 20.0;
  // clang-format off
  c.imu.thermal.c << 8e-4, 2e-5, -4e-7,
                     -6e-4, 1.5e-5, 3e-7,
                     1e-3, -2.5e-5, 5e-7;
  // clang-format on
  c.gps.lever_arm_b_m = Eigen::Vector3d(0.5, 0.0, -1.5);
  return c;
}

/// A realistic state: Delft, 10 m/s, a non-trivial attitude, small non-zero
/// sensor errors, lever arm [0.5, 0, -1.5] m, accelerometers at 25 degC.
inline FilterState realistic_state(unsigned seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto rnd3 = [&](double s) {
    return Eigen::Vector3d(s * n01(rng), s * n01(rng), s * n01(rng));
  };
  FilterState x;
  const Geodetic delft{52.0116 * kDegToRad, 4.3571 * kDegToRad, 45.0};
  x.nav.t_ns = 1'000'000'000;
  x.nav.r_e_m = earth::geodetic_to_ecef(delft);
  const Eigen::Matrix3d C_n_e = earth::C_n_e(delft.lat_rad, delft.lon_rad);
  x.nav.v_e_mps = C_n_e * Eigen::Vector3d(7.0, 7.0, 0.3).normalized() * 10.0;
  const Eigen::Matrix3d C_b_n = euler_to_C_b_n(4.0 * kDegToRad, -7.0 * kDegToRad, 135.0 * kDegToRad);
  x.nav.q_b_e = Eigen::Quaterniond(C_n_e * C_b_n).normalized();
  x.imu.b_a_mps2 = rnd3(5e-3);
  x.imu.b_g_radps = rnd3(5.0 * kDegToRad / 3600.0);
  x.imu.s_a = rnd3(3e-4);
  x.imu.n_a = rnd3(2e-4);
  x.imu.s_g = rnd3(3e-4);
  for (int i = 0; i < 6; ++i) x.imu.a_g(i) = 2e-4 * n01(rng);
  x.temp_a_C = Eigen::Vector3d(25.0, 25.3, 24.6);
  x.mag_bias_b_nT = rnd3(150.0);
  x.lever_arm_b_m = Eigen::Vector3d(0.5, 0.0, -1.5);
  x.gps_time_offset_s = 0.004;
  x.mount_py_rad = Eigen::Vector2d(1.5, -2.5) * kDegToRad;
  return x;
}

/// Central-difference step per error state: large where the functions are
/// nearly linear and the state's magnitude would drown a small step in
/// rounding (ECEF position), small for the multiplicative terms.
inline StateVector difference_steps(const StateLayout& L) {
  StateVector h = StateVector::Zero(L.n());
  const auto set = [&](Block b, double v) {
    if (L.has(b)) h.segment(L.at(b), block_size(b)).setConstant(v);
  };
  set(Block::Pos, 1.0);
  set(Block::Vel, 1e-3);
  set(Block::Att, 1e-5);
  set(Block::AccelBias, 1e-4);
  set(Block::GyroBias, 1e-6);
  set(Block::AccelScale, 1e-5);
  set(Block::AccelNonorth, 1e-5);
  set(Block::GyroScale, 1e-5);
  set(Block::GyroMisalign, 1e-5);
  set(Block::AccelTemp, 1e-2);
  set(Block::MagBias, 1.0);
  set(Block::LeverArm, 1e-3);
  set(Block::GpsTimeOffset, 1e-5);
  set(Block::Mount, 1e-5);
  return h;
}

using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;

/// d f(x (+) dx) / d(dx) at dx = 0 by central differences with Richardson
/// extrapolation (truncation O(h^4)), one column per active error state;
/// step_scale multiplies difference_steps where f's values are so large that
/// rounding would dominate small steps (ECEF positions).
inline MatrixX numeric_jacobian(const StateLayout& L, const FilterState& x,
                                const std::function<VectorX(const FilterState&)>& f,
                                double step_scale = 1.0) {
  const StateVector h = step_scale * difference_steps(L);
  const int n = L.n();
  MatrixX J;
  const auto central = [&](int j, double hj) {
    StateVector d = StateVector::Zero(n);
    d(j) = hj;
    const VectorX fp = f(boxplus(x, d, L));
    d(j) = -hj;
    return VectorX((fp - f(boxplus(x, d, L))) / (2.0 * hj));
  };
  for (int j = 0; j < n; ++j) {
    const VectorX d1 = central(j, h(j)), d2 = central(j, 2.0 * h(j));
    if (j == 0) J.setZero(d1.size(), n);
    J.col(j) = (4.0 * d1 - d2) / 3.0;
  }
  return J;
}

/// Name of the block that error state i belongs to, for failure messages.
inline const char* block_name(const StateLayout& L, int i) {
  // clang-format off
  static const char* const names[kBlockCount] = {
      "pos", "vel", "att", "accel_bias", "gyro_bias", "accel_scale", "accel_nonorth",
      "gyro_scale", "gyro_misalign", "accel_temp", "mag_bias", "lever_arm", "gps_time_offset",
      "mount"};
  // clang-format on
  for (int b = 0; b < kBlockCount; ++b) {
    const Block bb = static_cast<Block>(b);
    if (L.has(bb) && i >= L.at(bb) && i < L.at(bb) + block_size(bb)) return names[b];
  }
  return "?";
}

}  // namespace navd::test
