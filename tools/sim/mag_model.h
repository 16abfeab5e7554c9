// The simulated magnetometer: the true field is the reference model
// (WMM2025 through MagneticReference) at the true position plus a fixed
// model error (one draw per seed, NED), resolved in body axes and then in
// the magnetometer's axes (B_b = C_m_b B_m), and distorted by the
// hard/soft-iron calibration of filter/filter_config.h plus white noise:
//   B_meas = soft_iron * B_true_m + hard_iron + w.
#pragma once

#include <cstdint>

#include "filter/magnetic_field.h"
#include "core/samples.h"
#include "tools/sim/random.h"
#include "tools/sim/scenario.h"
#include "tools/sim/trajectory.h"

namespace navd::sim {

class MagModel {
 public:
  /// perfect: no model error, no hard/soft iron, no noise.
  MagModel(const MagLevels& levels, bool perfect, MagneticReference reference, double decimal_year,
           std::uint64_t seed);

  MagSample sample(const TruthState& truth);

  /// The true field (local NED, nT) at g: reference plus model error.
  Eigen::Vector3d true_field_n_nT(const Geodetic& g) const;

  /// The calibration actually simulated (identity/zero in error-free mode).
  const Eigen::Matrix3d& soft_iron() const { return levels_.soft_iron; }
  const Eigen::Vector3d& hard_iron_nT() const { return levels_.hard_iron_nT; }
  const Eigen::Vector3d& model_error_n_nT() const { return model_error_n_nT_; }

 private:
  MagLevels levels_;
  MagneticReference reference_;
  double decimal_year_;
  Normal normal_;
  Eigen::Vector3d model_error_n_nT_;
};

}  // namespace navd::sim
