#include "filter/fuse_gps.h"

#include "filter/earth.h"
#include "filter/rotation.h"

namespace navd {

void GpsPositionModel::evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const {
  const Eigen::Matrix3d C = x.nav.q_b_e.toRotationMatrix();
  const Eigen::Vector3d Cl = C * x.lever_arm_b_m;
  const double dt = dt_ + x.gps_time_offset_s;
  r.segment<3>(row) = z_ - (x.nav.r_e_m + Cl + x.nav.v_e_mps * dt);
  H.block<3, 3>(row, L_.at(Block::Pos)).setIdentity();
  H.block<3, 3>(row, L_.at(Block::Vel)) = dt * Eigen::Matrix3d::Identity();
  H.block<3, 3>(row, L_.at(Block::Att)) = -skew(Cl);
  if (L_.has(Block::LeverArm)) H.block<3, 3>(row, L_.at(Block::LeverArm)) = C;
  if (L_.has(Block::GpsTimeOffset)) H.block<3, 1>(row, L_.at(Block::GpsTimeOffset)) = x.nav.v_e_mps;
}

void GpsVelocityModel::evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const {
  Eigen::Vector3d r3;
  RowBlock3 H3 = RowBlock3::Zero(3, H.cols());
  const Eigen::Matrix3d C = x.nav.q_b_e.toRotationMatrix();
  const Eigen::Matrix3d Om = skew(earth::omega_ie_e());
  Eigen::Vector3d w, f;
  imu_.correct(x, raw_, 0.0, w, f);
  const Eigen::Vector3d& l = x.lever_arm_b_m;
  const Eigen::Vector3d Cl = C * l;
  const Eigen::Vector3d Cwl = C * w.cross(l);
  const double dt = dt_ + x.gps_time_offset_s;
  r3 = z_ - (x.nav.v_e_mps + Cwl - Om * Cl + a_e_ * dt);
  H3.block<3, 3>(0, L_.at(Block::Vel)).setIdentity();
  H3.block<3, 3>(0, L_.at(Block::Att)) = -skew(Cwl) + Om * skew(Cl);
  if (L_.has(Block::LeverArm)) H3.block<3, 3>(0, L_.at(Block::LeverArm)) = C * skew(w) - Om * C;
  if (L_.has(Block::GpsTimeOffset)) H3.block<3, 1>(0, L_.at(Block::GpsTimeOffset)) = a_e_;
  RowBlock3 Jw;
  imu_.gyro_jacobian(x, w, Jw);
  H3 += -C * skew(l) * Jw;
  if (horizontal_) {
    r.segment<2>(row) = C_h_e_ * r3;
    H.middleRows<2>(row) = C_h_e_ * H3;
  } else {
    r.segment<3>(row) = r3;
    H.middleRows<3>(row) = H3;
  }
}

void GpsVelocityModel::noise(int row, MeasMatrix& R) const {
  if (horizontal_)
    R.block<2, 2>(row, row) = C_h_e_ * R_ * C_h_e_.transpose();
  else
    R.block<3, 3>(row, row) = R_;
}

}  // namespace navd
