#include "filter/imu_correction.h"

namespace navd {
namespace {

// M^-1, where M is the identity unless the scale or misalignment states have
// moved it (always, when they are off): skipping the inverse there is exact.
Eigen::Matrix3d inverse_of(const Eigen::Matrix3d& M) {
  return M == Eigen::Matrix3d::Identity() ? Eigen::Matrix3d::Identity() : Eigen::Matrix3d(M.inverse());
}

// The parameters of M = I + diag(s) + off-diagonal terms o are all zero:
// then M is exactly the identity (and where tiny ones still round M to it,
// M.inverse() is exactly the identity too), so M^-1 v is v. Testing the
// parameters costs less than forming and comparing M on every sample.
template <typename Off>
bool zero_params(const Eigen::Vector3d& s, const Off& o) {
  return (s.array() == 0.0).all() && (o.array() == 0.0).all();
}

}  // namespace

ImuCorrector::ImuCorrector(const ImuConfig& cfg, const StateLayout& L)
    : thermal_(cfg.thermal), L_(L), thermal_in_filter_(L.has(Block::AccelTemp)), timing_(cfg.sample_timing) {}

void ImuCorrector::correct(const FilterState& x, const ImuSample& s, double dt_s,
                           Eigen::Vector3d& w_out, Eigen::Vector3d& f_out) const {
  const double k = s.increments ? dt_s : 1.0;
  Eigen::Vector3d b_a = x.imu.b_a_mps2;
  if (thermal_in_filter_) b_a += thermal_.bias(x.temp_a_C);
  f_out = s.f_b_mps2 - k * b_a;
  if (!zero_params(x.imu.s_a, x.imu.n_a)) f_out = accel_matrix(x.imu.s_a, x.imu.n_a).inverse() * f_out;
  w_out = s.w_ib_b_radps - k * x.imu.b_g_radps;
  if (!zero_params(x.imu.s_g, x.imu.a_g)) w_out = gyro_matrix(x.imu.s_g, x.imu.a_g).inverse() * w_out;
}

void ImuCorrector::accel_jacobian(const FilterState& x, const Eigen::Vector3d& f, RowBlock3& J) const {
  J.setZero(3, L_.n());
  const Eigen::Matrix3d Minv = -inverse_of(accel_matrix(x.imu.s_a, x.imu.n_a));
  if (L_.has(Block::AccelBias)) J.middleCols<3>(L_.at(Block::AccelBias)) = Minv;
  if (L_.has(Block::AccelScale)) J.middleCols<3>(L_.at(Block::AccelScale)) = Minv * f.asDiagonal();
  if (L_.has(Block::AccelNonorth)) {
    Eigen::Matrix3d dM_df;  // columns: n_yx, n_zx, n_zy
    dM_df << 0, 0, 0,
             f.x(), 0, 0,
             0, f.x(), f.y();
    J.middleCols<3>(L_.at(Block::AccelNonorth)) = Minv * dM_df;
  }
  if (L_.has(Block::AccelTemp))
    J.middleCols<3>(L_.at(Block::AccelTemp)) = Minv * thermal_.slope(x.temp_a_C).asDiagonal();
}

void ImuCorrector::gyro_jacobian(const FilterState& x, const Eigen::Vector3d& w, RowBlock3& J) const {
  J.setZero(3, L_.n());
  const Eigen::Matrix3d Minv = -inverse_of(gyro_matrix(x.imu.s_g, x.imu.a_g));
  if (L_.has(Block::GyroBias)) J.middleCols<3>(L_.at(Block::GyroBias)) = Minv;
  if (L_.has(Block::GyroScale)) J.middleCols<3>(L_.at(Block::GyroScale)) = Minv * w.asDiagonal();
  if (L_.has(Block::GyroMisalign)) {
    Eigen::Matrix<double, 3, 6> dM_dw;  // columns: g_xy, g_xz, g_yx, g_yz, g_zx, g_zy
    dM_dw << w.y(), w.z(), 0, 0, 0, 0,
             0, 0, w.x(), w.z(), 0, 0,
             0, 0, 0, 0, w.x(), w.y();
    J.middleCols<6>(L_.at(Block::GyroMisalign)) = Minv * dM_dw;
  }
}

}  // namespace navd
