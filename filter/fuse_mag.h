// Magnetometer fusion: the calibrated field in body axes against the
// reference Earth field at the current position (Lorga et al., sec. 3),
//   vector:  h = C_b_e^T B_ref_e + b_m                       (nT, body)
//   heading: h = horizontal angle of C_b_n (B_b - b_m) minus that of B_ref_n,
//            whose true value is zero (rad)
// The gates on field magnitude and dip, which reject a disturbed field before
// it reaches the chi-square gate, are in mag_gate().
#pragma once

#include "filter/filter_config.h"
#include "filter/measurement.h"

namespace navd {

class MagVectorModel final : public IsotropicNoiseModel<3> {
 public:
  explicit MagVectorModel(const StateLayout& L) : L_(L) {}
  /// B_b_nT: calibrated measurement in body axes; B_ref_e_nT: reference field.
  void set(const Eigen::Vector3d& B_b_nT, const Eigen::Vector3d& B_ref_e_nT, double sigma_nT) {
    z_ = B_b_nT;
    B_ref_e_ = B_ref_e_nT;
    set_sigma(sigma_nT);
  }
  MeasType type() const override { return MeasType::MagVector; }
  void evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const override;

 private:
  StateLayout L_;
  Eigen::Vector3d z_ = Eigen::Vector3d::Zero(), B_ref_e_ = Eigen::Vector3d::Zero();
};

class MagHeadingModel final : public IsotropicNoiseModel<1> {
 public:
  explicit MagHeadingModel(const StateLayout& L) : L_(L) {}
  void set(const Eigen::Vector3d& B_b_nT, const Eigen::Vector3d& B_ref_n_nT, double sigma_rad) {
    B_b_ = B_b_nT;
    ref_angle_ = std::atan2(B_ref_n_nT.y(), B_ref_n_nT.x());
    set_sigma(sigma_rad);
  }
  MeasType type() const override { return MeasType::MagHeading; }
  void evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const override;

 private:
  StateLayout L_;
  Eigen::Vector3d B_b_ = Eigen::Vector3d::Zero();
  double ref_angle_ = 0.0;
};

/// The off-line calibration as one map: B_b = A (B_m - hard_iron), with
/// A = C_m_b soft_iron^-1 (B_m = soft_iron B_true_m + hard_iron).
Eigen::Matrix3d mag_calibration_matrix(const MagConfig& cfg);

/// Heading (rad, true north) of a field measured in body axes at the given
/// roll and pitch: the compass, levelled, with the reference field's
/// declination. Groves, 2nd ed., eq. 6.6.
double magnetic_heading_rad(const Eigen::Vector3d& B_b_nT, double roll_rad, double pitch_rad,
                            const Eigen::Vector3d& B_ref_n_nT);

/// Why a magnetometer sample was refused before fusion.
enum class MagGate { Pass, Magnitude, Dip };

/// Compares the measured field (body axes, bias removed) rotated into NED with
/// the estimated attitude C_b_n against the reference field in NED.
MagGate mag_gate(const Eigen::Vector3d& B_b_nT, const Eigen::Matrix3d& C_b_n, const Eigen::Vector3d& B_ref_n_nT,
                 double magnitude_gate_nT, double dip_gate_rad);

}  // namespace navd
