#include "filter/fuse_mag.h"

#include "filter/earth.h"
#include "filter/rotation.h"

namespace navd {

void MagVectorModel::evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const {
  const Eigen::Matrix3d C_e_b = x.nav.q_b_e.conjugate().toRotationMatrix();
  r.segment<3>(row) = z_ - (C_e_b * B_ref_e_ + x.mag_bias_b_nT);
  H.block<3, 3>(row, L_.at(Block::Att)) = C_e_b * skew(B_ref_e_);
  if (L_.has(Block::MagBias)) H.block<3, 3>(row, L_.at(Block::MagBias)).setIdentity();
}

void MagHeadingModel::evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const {
  const Geodetic g = earth::ecef_to_geodetic(x.nav.r_e_m);
  const Eigen::Matrix3d C_e_n = earth::C_n_e(g.lat_rad, g.lon_rad).transpose();
  const Eigen::Matrix3d C_b_n = C_e_n * x.nav.q_b_e.toRotationMatrix();
  const Eigen::Vector3d u = C_b_n * (B_b_ - x.mag_bias_b_nT);
  const double dh = u.x() * u.x() + u.y() * u.y();
  r(row) = wrap_pi(ref_angle_ - std::atan2(u.y(), u.x()));
  // d(angle)/du, then du = psi_n x u with psi_n = C_e_n psi, and du = -C_b_n db_m.
  const Eigen::RowVector3d dadu(-u.y() / dh, u.x() / dh, 0.0);
  H.block<1, 3>(row, L_.at(Block::Att)) = -dadu * skew(u) * C_e_n;
  if (L_.has(Block::MagBias)) H.block<1, 3>(row, L_.at(Block::MagBias)) = -dadu * C_b_n;
}

Eigen::Matrix3d mag_calibration_matrix(const MagConfig& cfg) { return cfg.C_m_b * cfg.soft_iron.inverse(); }

double magnetic_heading_rad(const Eigen::Vector3d& B_b_nT, double roll_rad, double pitch_rad,
                            const Eigen::Vector3d& B_ref_n_nT) {
  const Eigen::Vector3d u = euler_to_C_b_n(roll_rad, pitch_rad, 0.0) * B_b_nT;
  return wrap_pi(std::atan2(B_ref_n_nT.y(), B_ref_n_nT.x()) - std::atan2(u.y(), u.x()));
}

MagGate mag_gate(const Eigen::Vector3d& B_b_nT, const Eigen::Matrix3d& C_b_n, const Eigen::Vector3d& B_ref_n_nT,
                 double magnitude_gate_nT, double dip_gate_rad) {
  if (std::fabs(B_b_nT.norm() - B_ref_n_nT.norm()) > magnitude_gate_nT) return MagGate::Magnitude;
  const Eigen::Vector3d u = C_b_n * B_b_nT;
  const auto dip = [](const Eigen::Vector3d& b) { return std::atan2(b.z(), b.head<2>().norm()); };
  if (std::fabs(dip(u) - dip(B_ref_n_nT)) > dip_gate_rad) return MagGate::Dip;
  return MagGate::Pass;
}

}  // namespace navd
