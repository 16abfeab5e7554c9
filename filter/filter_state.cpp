#include "filter/filter_state.h"

#include "filter/rotation.h"

namespace navd {
namespace {

// Visits every active additive block as (offset, pointer to its first value).
template <typename State, typename F>
void for_each_additive(State& x, const StateLayout& L, F&& f) {
  auto visit = [&](Block b, auto* data) {
    if (L.has(b)) f(L.at(b), block_size(b), data);
  };
  visit(Block::Pos, x.nav.r_e_m.data());
  visit(Block::Vel, x.nav.v_e_mps.data());
  visit(Block::AccelBias, x.imu.b_a_mps2.data());
  visit(Block::GyroBias, x.imu.b_g_radps.data());
  visit(Block::AccelScale, x.imu.s_a.data());
  visit(Block::AccelNonorth, x.imu.n_a.data());
  visit(Block::GyroScale, x.imu.s_g.data());
  visit(Block::GyroMisalign, x.imu.a_g.data());
  visit(Block::AccelTemp, x.temp_a_C.data());
  visit(Block::MagBias, x.mag_bias_b_nT.data());
  visit(Block::LeverArm, x.lever_arm_b_m.data());
  visit(Block::GpsTimeOffset, &x.gps_time_offset_s);
  visit(Block::Mount, x.mount_py_rad.data());
}

}  // namespace

FilterState boxplus(const FilterState& x, const StateVector& dx, const StateLayout& L) {
  FilterState y = x;
  for_each_additive(y, L, [&](int off, int size, double* v) {
    for (int k = 0; k < size; ++k) v[k] += dx(off + k);
  });
  const Eigen::Vector3d psi = dx.segment<3>(L.at(Block::Att));
  y.nav.q_b_e = (quat_exp(psi) * x.nav.q_b_e).normalized();
  return y;
}

StateVector boxminus(const FilterState& a, const FilterState& b, const StateLayout& L) {
  StateVector d = StateVector::Zero(L.n());
  const FilterState& bb = b;
  for_each_additive(a, L, [&](int off, int size, const double* v) {
    for (int k = 0; k < size; ++k) d(off + k) = v[k];
  });
  for_each_additive(bb, L, [&](int off, int size, const double* v) {
    for (int k = 0; k < size; ++k) d(off + k) -= v[k];
  });
  d.segment<3>(L.at(Block::Att)) = quat_log(a.nav.q_b_e * b.nav.q_b_e.conjugate());
  return d;
}

namespace {
// Every block active, so that each block's offset names it.
const StateLayout& full_layout() {
  StateSelection all;
  all.accel_scale = all.accel_nonorth = all.gyro_scale = all.gyro_misalign = true;
  all.accel_temp = all.mag_bias = all.lever_arm = all.gps_time_offset = all.mount = true;
  static const StateLayout full(all);
  return full;
}
}  // namespace

void block_values(const FilterState& x, Block b, double* out) {
  const StateLayout& full = full_layout();
  for_each_additive(x, full, [&](int off, int size, const double* v) {
    if (off == full.at(b))
      for (int k = 0; k < size; ++k) out[k] = v[k];
  });
}

void set_block_values(FilterState& x, Block b, const double* in) {
  const StateLayout& full = full_layout();
  for_each_additive(x, full, [&](int off, int size, double* v) {
    if (off == full.at(b))
      for (int k = 0; k < size; ++k) v[k] = in[k];
  });
}

Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& phi) {
  const double a = phi.norm();
  const Eigen::Matrix3d S = skew(phi);
  if (a < 1e-6) return Eigen::Matrix3d::Identity() + 0.5 * S + S * S / 6.0;
  const double a2 = a * a;
  return Eigen::Matrix3d::Identity() + (1.0 - std::cos(a)) / a2 * S + (a - std::sin(a)) / (a2 * a) * S * S;
}

}  // namespace navd
