#include "filter/fuse_constraints.h"

#include "filter/earth.h"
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
  const Eigen::Matrix3d C_e_v = C_b_v_ * x.nav.q_b_e.conjugate().toRotationMatrix();
  const Eigen::Matrix<double, 2, 3> E_C = C_e_v.bottomRows<2>();
  r.segment<2>(row) = -E_C * x.nav.v_e_mps;
  H.block<2, 3>(row, L_.at(Block::Vel)) = E_C;
  H.block<2, 3>(row, L_.at(Block::Att)) = E_C * skew(x.nav.v_e_mps);
}

void TemperatureModel::evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const {
  r.segment<3>(row) = z_ - x.temp_a_C;
  H.block<3, 3>(row, L_.at(Block::AccelTemp)).setIdentity();
}

}  // namespace navd
