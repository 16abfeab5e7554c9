#include "drivers/imu/calibration.h"

#include <cmath>
#include <stdexcept>

namespace navd::drv {
namespace {

double dot(const std::array<double, kPolyTerms>& c, const Monomials& m) {
  double s = 0.0;
  for (int j = 0; j < kPolyTerms; ++j) s += c[j] * m[j];
  return s;
}

bool mapped(const std::array<int, 3>& ch) {
  return ch[0] != AdcImuConfig::kNone && ch[1] != AdcImuConfig::kNone &&
         ch[2] != AdcImuConfig::kNone;
}

void require(bool ok, const std::string& why) {
  if (!ok) throw std::invalid_argument("IMU calibration: " + why);
}

}  // namespace

void TriadPolynomial::set(const std::array<AxisFit, 3>& fits, const int* terms, std::size_t n) {
  for (int i = 0; i < 3; ++i) {
    if (fits[i].c.size() != n)
      throw std::invalid_argument("IMU calibration: axis " + std::to_string(i) + " has " +
                                  std::to_string(fits[i].c.size()) + " coefficients, its model " +
                                  std::to_string(n));
    for (std::size_t j = 0; j < n; ++j) c_[i][terms[j]] = fits[i].c[j];
  }
}

Eigen::Vector3d TriadPolynomial::operator()(const Eigen::Vector3d& x) const {
  Eigen::Vector3d y;
  for (int i = 0; i < 3; ++i)
    y(i) = dot(c_[i], equation2_monomials(x(i), x(kOtherAxes[i][0]), x(kOtherAxes[i][1])));
  return y;
}

Eigen::Matrix3d TriadPolynomial::jacobian(const Eigen::Vector3d& x) const {
  Eigen::Matrix3d J;
  for (int i = 0; i < 3; ++i) {
    const double u = x(i), v = x(kOtherAxes[i][0]), w = x(kOtherAxes[i][1]);
    J(i, i) = dot(c_[i], d_du(u, v, w));
    J(i, kOtherAxes[i][0]) = dot(c_[i], d_dv(u, v, w));
    J(i, kOtherAxes[i][1]) = dot(c_[i], d_dw(u, v, w));
  }
  return J;
}

bool TriadPolynomial::inverse(const Eigen::Vector3d& y, Eigen::Vector3d& x) const {
  for (int i = 0; i < 3; ++i) x(i) = c_[i][1] != 0.0 ? (y(i) - c_[i][0]) / c_[i][1] : 0.0;
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector3d r = (*this)(x) - y;
    if (!r.allFinite()) return false;
    if (r.norm() <= 1e-13 * (1.0 + y.norm())) return true;
    const Eigen::Vector3d dx = jacobian(x).partialPivLu().solve(r);
    x -= dx;
    if (dx.norm() <= 1e-15 * (1.0 + x.norm()))
      return ((*this)(x) - y).norm() <= 1e-9 * (1.0 + y.norm());
  }
  return false;
}

ImuCalibrator::ImuCalibrator(const ImuCalibration& cal, const AdcImuConfig& config)
    : scan_order_(config.scan_order),
      gyro_(config.gyro_channel),
      accel_(config.accel_channel),
      accel_T_(config.accel_temp_channel),
      gyro_T_(config.gyro_temp_channel),
      kappa_(cal.kappa),
      accel_temp_(cal.accel_temp),
      gyro_temp_(cal.gyro_temp),
      accel_thermal_(cal.accel_thermal),
      gyro_thermal_(cal.gyro_thermal),
      accel_thermal_here_(!config.thermal_in_filter) {
  config.validate();
  const std::string dev = "calibration of device " + std::to_string(cal.serial);
  if (config.model == CalibrationModel::Paper) {
    require(cal.has_paper, dev + " has no [paper] coefficients, but the config asks for "
                                 "calibration_model = \"paper\"");
    require(!cal.accel[0].c.empty(), dev + " has no [paper.accel] (navtool cal accel makes it)");
    require(!cal.gyro[0].c.empty(), dev + " has no [paper.gyro] (navtool cal gyro makes it)");
    accel_poly_ = TriadPolynomial(cal.accel, kAccelTerms);
    gyro_poly_ = TriadPolynomial(cal.gyro, kGyroTerms);
  } else {
    require(cal.has_manufacturer, dev + " has no [manufacturer] coefficients, but the config "
                                        "asks for calibration_model = \"manufacturer\"");
    require(!cal.accel_mfr[0].c.empty(), dev + " has no [manufacturer.accel]");
    require(!cal.gyro_mfr[0].c.empty(), dev + " has no [manufacturer.gyro]");
    accel_poly_ = TriadPolynomial(cal.accel_mfr, kManufacturerTerms);
    gyro_poly_ = TriadPolynomial(cal.gyro_mfr, kManufacturerTerms);
  }
  for (int i = 0; i < 3; ++i) {
    require(accel_T_[i] == AdcImuConfig::kNone || cal.has_accel_temp,
            dev + " has no [temperature] accel scaling, but the config maps accel_temp_channel");
    require(gyro_T_[i] == AdcImuConfig::kNone || cal.has_gyro_temp,
            dev + " has no [temperature] gyro scaling, but the config maps gyro_temp_channel");
    require(gyro_thermal_.order == 0 || gyro_T_[i] != AdcImuConfig::kNone ||
                accel_T_[i] != AdcImuConfig::kNone,
            dev + " has gyro thermal coefficients but gyro axis " + std::to_string(i) +
                " has no temperature channel (gyro_temp_channel or accel_temp_channel)");
  }
  require(accel_thermal_.order == 0 || mapped(accel_T_),
          dev + " has accelerometer thermal coefficients but the config maps no "
                "accel_temp_channel for every axis");
  require(kappa_[config.scan_order[0]] == 0.0,
          dev + ": kappa of channel " + std::to_string(config.scan_order[0]) +
              ", the first in scan order, must be 0 (no previous conversion in the scan)");
}

void ImuCalibrator::remove_charge_injection(const std::array<double, adc::kChannels>& vm,
                                            std::array<double, adc::kChannels>& v) const {
  const auto& order = scan_order_;
  v[order[0]] = vm[order[0]];
  for (int k = 1; k < adc::kChannels; ++k)
    v[order[k]] = vm[order[k]] - kappa_[order[k]] * vm[order[k - 1]];
}

void ImuCalibrator::add_charge_injection(const std::array<double, adc::kChannels>& v,
                                         std::array<double, adc::kChannels>& vm) const {
  const auto& order = scan_order_;
  vm[order[0]] = v[order[0]];
  for (int k = 1; k < adc::kChannels; ++k)
    vm[order[k]] = v[order[k]] + kappa_[order[k]] * vm[order[k - 1]];
}

Eigen::Vector3d ImuCalibrator::gyro_temperatures(const std::array<double, adc::kChannels>& v,
                                                 bool& ok) const {
  Eigen::Vector3d T = Eigen::Vector3d::Zero();
  ok = true;
  for (int i = 0; i < 3; ++i) {
    if (gyro_T_[i] != AdcImuConfig::kNone)
      T(i) = gyro_temp_[i].offset_C + gyro_temp_[i].scale_C_per_V * v[gyro_T_[i]];
    else if (accel_T_[i] != AdcImuConfig::kNone)
      T(i) = accel_temp_[i].offset_C + accel_temp_[i].scale_C_per_V * v[accel_T_[i]];
    else
      ok = false;
  }
  return T;
}

void ImuCalibrator::to_physical(const std::array<double, adc::kChannels>& v, ImuSample& out) const {
  Eigen::Vector3d va, vg;
  for (int i = 0; i < 3; ++i) va(i) = v[accel_[i]], vg(i) = v[gyro_[i]];
  out.has_temperature = mapped(accel_T_);
  if (out.has_temperature)
    for (int i = 0; i < 3; ++i)
      out.temp_a_C(i) = accel_temp_[i].offset_C + accel_temp_[i].scale_C_per_V * v[accel_T_[i]];
  out.increments = false;
  out.f_b_mps2 = accel_poly_(va);
  if (accel_thermal_here_ && out.has_temperature) out.f_b_mps2 -= accel_thermal_.bias(out.temp_a_C);
  out.w_ib_b_radps = gyro_poly_(vg);
  if (gyro_thermal_.order > 0) {
    bool ok = false;
    const Eigen::Vector3d T_g = gyro_temperatures(v, ok);
    if (ok) out.w_ib_b_radps -= gyro_thermal_.bias(T_g);
  }
}

bool ImuCalibrator::to_volts(const ImuSample& s, std::array<double, adc::kChannels>& v) const {
  v.fill(0.0);
  const Eigen::Vector3d T =
      s.has_temperature ? s.temp_a_C : Eigen::Vector3d::Constant(accel_thermal_.T_ref_C);
  for (int i = 0; i < 3; ++i) {
    if (accel_T_[i] != AdcImuConfig::kNone)
      v[accel_T_[i]] = (T(i) - accel_temp_[i].offset_C) / accel_temp_[i].scale_C_per_V;
    if (gyro_T_[i] != AdcImuConfig::kNone)
      v[gyro_T_[i]] = (T(i) - gyro_temp_[i].offset_C) / gyro_temp_[i].scale_C_per_V;
  }
  Eigen::Vector3d va, vg;
  const bool ok = accel_poly_.inverse(s.f_b_mps2 + accel_thermal_.bias(T), va) &
                  gyro_poly_.inverse(s.w_ib_b_radps + gyro_thermal_.bias(T), vg);
  for (int i = 0; i < 3; ++i) v[accel_[i]] = va(i), v[gyro_[i]] = vg(i);
  return ok;
}

}  // namespace navd::drv
