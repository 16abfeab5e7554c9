// The calibration's uncertainty reaches the filter's prior covariance: the
// mapping into the filter's frame convention, and the wiring through
// config_for_decoded into prior_covariance.
#include "runtime/calibration_prior.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "filter/alignment.h"
#include "runtime/log_inputs.h"

namespace navd::runtime {
namespace {

TEST(CalibrationPrior, CrossAxisTermsFollowTheFiltersFrameConvention) {
  drv::CalibrationUncertainty u;
  u.accel.matrix_sigma << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  u.gyro.matrix_sigma << 10, 20, 30, 40, 50, 60, 70, 80, 90;
  u.accel.bias_sigma << 0.5, 0.25, 2;
  u.gyro.bias_sigma << 1.5, 3, 0.125;
  const CalibrationPrior p = calibration_prior(u);
  EXPECT_EQ(p.accel_bias_var_mps2_2, Eigen::Vector3d(0.25, 0.0625, 4));
  EXPECT_EQ(p.gyro_bias_var_radps_2, Eigen::Vector3d(2.25, 9, 0.015625));
  EXPECT_EQ(p.accel_scale_var, Eigen::Vector3d(1, 25, 81));
  EXPECT_EQ(p.gyro_scale_var, Eigen::Vector3d(100, 2500, 8100));
  // n_yx = E_yx + E_xy, n_zx = E_zx + E_xz, n_zy = E_zy + E_yz.
  EXPECT_EQ(p.accel_nonorth_var, Eigen::Vector3d(16 + 4, 49 + 9, 64 + 36));
  // Gyro xy, xz, yx, yz, zx, zy, each with the triad's rotation (E_xy, E_xz, E_yz).
  Eigen::Matrix<double, 6, 1> g;
  g << 400 + 4, 900 + 9, 1600 + 4, 3600 + 36, 4900 + 9, 6400 + 36;
  EXPECT_EQ(p.gyro_misalign_var, g);
}

drv::AxisFit scale_and_bias(double c0, double c1, double var0, double var1) {
  drv::AxisFit f;
  f.c = {c0, c1};
  f.covariance = Eigen::Vector2d(var0, var1).asDiagonal();
  return f;
}

TEST(CalibrationPrior, TheFilterStartsFromTheConfigsSigmasPlusTheCalibrations) {
  drv::ImuCalibration cal;
  cal.has_manufacturer = true;
  for (int i = 0; i < 3; ++i) {
    // At rest the z accelerometer reads -g at V = -g / 10: its bias variance is
    // C0's plus V^2 C1's; the scale's is C1's / C1^2.
    cal.accel_mfr[i] = scale_and_bias(0.0, 10.0, 1e-4 * (i + 1), 1e-6);
    cal.gyro_mfr[i] = scale_and_bias(0.0, 0.5, 1e-8, 1e-8 * (i + 1));
  }
  NavdConfig cfg;
  cfg.devices.imu.model = drv::CalibrationModel::Manufacturer;
  cfg.filter.states.accel_scale = cfg.filter.states.gyro_scale = true;
  const NavdConfig c = config_for_decoded(cfg, cal);
  const StateLayout L(c.filter.states);
  StateMatrix P;
  prior_covariance(c.filter, L, Eigen::Matrix3d::Identity(), 0.01, P);
  const ImuConfig& imu = cfg.filter.imu;
  for (int i = 0; i < 3; ++i) {
    const double V_rest = i == 2 ? -kG0_mps2 / 10.0 : 0.0;
    EXPECT_NEAR(P(L.at(Block::AccelBias) + i, L.at(Block::AccelBias) + i),
                imu.accel_bias_sigma_mps2 * imu.accel_bias_sigma_mps2 + 1e-4 * (i + 1) + V_rest * V_rest * 1e-6,
                1e-15);
    EXPECT_NEAR(P(L.at(Block::AccelScale) + i, L.at(Block::AccelScale) + i),
                imu.accel_scale_sigma * imu.accel_scale_sigma + 1e-8, 1e-18);
    EXPECT_NEAR(P(L.at(Block::GyroBias) + i, L.at(Block::GyroBias) + i),
                imu.gyro_bias_sigma_radps * imu.gyro_bias_sigma_radps + 1e-8, 1e-18);
    EXPECT_NEAR(P(L.at(Block::GyroScale) + i, L.at(Block::GyroScale) + i),
                imu.gyro_scale_sigma * imu.gyro_scale_sigma + 1e-8 * (i + 1) / 0.25, 1e-18);
  }
  // The paper model is in force by default and this calibration has none: the config's sigmas alone.
  cfg.devices.imu.model = drv::CalibrationModel::Paper;
  EXPECT_TRUE(config_for_decoded(cfg, cal).filter.imu.calibration_prior.accel_bias_var_mps2_2.isZero());
}

}  // namespace
}  // namespace navd::runtime
