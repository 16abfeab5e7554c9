#include "filter/fuse_constraints.h"

#include "filter/earth.h"
#include "filter/filter_state.h"
#include "filter/rotation.h"

namespace navd {

void ZuptModel::evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const {
  r.segment<3>(row) = -x.nav.v_e_mps;
  H.block<3, 3>(row, L_.at(Block::Vel)).setIdentity();
}

void ZaruModel::evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const {
  const Eigen::Matrix3d C_e_b = x.nav.q_b_e.conjugate().toRotationMatrix();
  Eigen::Vector3d w, f;
  imu_.correct(x, raw_, 0.0, w, f);
  const Eigen::Vector3d w_ie = earth::omega_ie_e();
  r.segment<3>(row) = -(w - C_e_b * w_ie);
  H.block<3, 3>(row, L_.at(Block::Att)) = -C_e_b * skew(w_ie);
  RowBlock3 Jw;
  imu_.gyro_jacobian(x, w, Jw);
  H.middleRows<3>(row) += Jw;
}

void NhcModel::evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const {
  const Eigen::Vector3d a(0.0, x.mount_py_rad.x(), x.mount_py_rad.y());
  const Eigen::Matrix3d E_a = rot_exp(a);
  const Eigen::Matrix3d C_b_v = C_b_v_ * E_a;
  const Eigen::Matrix3d C_e_v = C_b_v * x.nav.q_b_e.conjugate().toRotationMatrix();
  const Eigen::Matrix<double, 2, 3> E_C = C_e_v.bottomRows<2>();
  r.segment<2>(row) = -E_C * x.nav.v_e_mps;
  H.block<2, 3>(row, L_.at(Block::Vel)) = E_C;
  H.block<2, 3>(row, L_.at(Block::Att)) = E_C * skew(x.nav.v_e_mps);
  if (!L_.has(Block::Mount)) return;
  // Exp(a + da) = Exp(J_l(a) da) Exp(a): v_v moves by
  // -C_b_v_config [Exp(a) v_b]x J_l(a) da; pitch and yaw are a's y and z.
  const Eigen::Vector3d v_b = x.nav.q_b_e.conjugate() * x.nav.v_e_mps;
  const Eigen::Matrix3d dv_da = -C_b_v_ * skew(E_a * v_b) * so3_left_jacobian(a);
  H.block<2, 2>(row, L_.at(Block::Mount)) = dv_da.bottomRightCorner<2, 2>();
}

void TemperatureModel::evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const {
  r.segment<3>(row) = z_ - x.temp_a_C;
  H.block<3, 3>(row, L_.at(Block::AccelTemp)).setIdentity();
}

}  // namespace navd
