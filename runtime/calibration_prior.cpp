#include "runtime/calibration_prior.h"

#include <iomanip>
#include <sstream>

#include "core/units.h"

namespace navd::runtime {

drv::CalibrationUncertainty uncertainty_at_rest(const NavdConfig& cfg, const drv::ImuCalibration& cal) {
  const Eigen::Vector3d f0_b_mps2 = cfg.filter.imu.C_b_v.transpose() * Eigen::Vector3d(0.0, 0.0, -kG0_mps2);
  return drv::calibration_uncertainty(cal, cfg.devices.imu.model, f0_b_mps2);
}

CalibrationPrior calibration_prior(const drv::CalibrationUncertainty& u) {
  CalibrationPrior p;
  const Eigen::Matrix3d Ea = u.accel.matrix_sigma.array().square().matrix();
  const Eigen::Matrix3d Eg = u.gyro.matrix_sigma.array().square().matrix();
  p.accel_bias_var_mps2_2 = u.accel.bias_sigma.array().square().matrix();
  p.gyro_bias_var_radps_2 = u.gyro.bias_sigma.array().square().matrix();
  p.accel_scale_var = Ea.diagonal();
  p.gyro_scale_var = Eg.diagonal();
  // n_a = (yx, zx, zy); a_g = (xy, xz, yx, yz, zx, zy).
  p.accel_nonorth_var << Ea(1, 0) + Ea(0, 1), Ea(2, 0) + Ea(0, 2), Ea(2, 1) + Ea(1, 2);
  const auto rot = [&](int i, int j) { return i < j ? Ea(i, j) : Ea(j, i); };
  int k = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) p.gyro_misalign_var(k++) = Eg(i, j) + rot(i, j);
  return p;
}

std::string describe(const drv::CalibrationUncertainty& u) {
  if (u.accel.bias_sigma.isZero() && u.gyro.bias_sigma.isZero() && u.accel.matrix_sigma.isZero() &&
      u.gyro.matrix_sigma.isZero())
    return "";
  std::ostringstream s;
  s << std::setprecision(3);
  const auto triple = [&s](const Eigen::Vector3d& v, double unit) {
    s << v.x() / unit << ' ' << v.y() / unit << ' ' << v.z() / unit;
  };
  s << "calibration's 1-sigma at rest: accel bias x y z ";
  triple(u.accel.bias_sigma, kMilliG_mps2);
  s << " mg, scale ";
  triple(u.accel.matrix_sigma.diagonal(), 1e-6);
  s << " ppm; gyro bias ";
  triple(u.gyro.bias_sigma, kDegToRad / 3600.0);
  s << " deg/h, scale ";
  triple(u.gyro.matrix_sigma.diagonal(), 1e-6);
  s << " ppm";
  return s.str();
}

}  // namespace navd::runtime
