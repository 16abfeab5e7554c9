// Volts to physical units for the ADC card's IMU (Lorga et al., sec. 3.1).
//
// Accelerometer x, equation 2 (inputs in volts, output m/s^2):
//   a_x,real = C0 + C1 u + C2 u^2 + C3 u^3 + C4 u^4 + C5 v + C6 v^2 + C7 w + C8 w^2
//              + C9 u v + C10 u w + C11 v w
// with u = a_x, v = a_y, w = a_z. "Similar" for y and z: u is the axis' own
// output, v and w the other two in x, y, z order (y: u = a_y, v = a_x, w = a_z;
// z: u = a_z, v = a_x, w = a_y). Gyros, equation 3 (rad/s), the same monomials
// without C4, C6, C8: p_real = C0 + C1 p + C2 p^2 + C3 p^3 + C5 q + C7 r + C9 pq
// + C10 pr + C11 qr. The manufacturer model keeps C0 (bias) and C1 (scale).
//
// Before the polynomials, the charge the converter's hold capacitor keeps from
// the previous conversion is removed: v_k = v_meas,k - kappa_k v_meas,prev(k),
// prev(k) the channel converted just before k in scan order. The first channel
// of a scan has none (the converter rests between scans), so its kappa is 0.
// After them the thermal bias (core/thermal_model.h's form and sign: the
// sensor reads f + b_T(T)) is subtracted: for the accelerometers only when the
// filter does not carry the temperature states, for the gyros always (the
// filter has no gyro thermal model). Gyro axis i uses its own temperature
// channel, or the accelerometer temperature of axis i when it has none.
// Temperature channels are linear: T = offset_C + scale_C_per_V v.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/imu/adc_config.h"
#include "core/samples.h"
#include "core/thermal_model.h"

namespace navd::drv {

constexpr int kPolyTerms = 12;  // C0 .. C11 of equation 2
/// The paper's numbers of each model's coefficients, in file order.
constexpr std::array<int, 12> kAccelTerms{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
constexpr std::array<int, 9> kGyroTerms{0, 1, 2, 3, 5, 7, 9, 10, 11};
constexpr std::array<int, 2> kManufacturerTerms{0, 1};

/// The other two axes of axis i, in x, y, z order (v and w of equation 2).
constexpr int kOtherAxes[3][2] = {{1, 2}, {0, 2}, {0, 1}};

using Monomials = std::array<double, kPolyTerms>;

/// The monomials of equation 2 in u (own axis), v, w, by paper number.
inline Monomials equation2_monomials(double u, double v, double w) {
  return {1.0, u, u * u, u * u * u, u * u * u * u, v, v * v, w, w * w, u * v, u * w, v * w};
}
/// Their derivatives by u, v and w.
inline Monomials d_du(double u, double v, double w) {
  return {0, 1, 2 * u, 3 * u * u, 4 * u * u * u, 0, 0, 0, 0, v, w, 0};
}
inline Monomials d_dv(double u, double v, double w) { return {0, 0, 0, 0, 0, 1, 2 * v, 0, 0, u, 0, w}; }
inline Monomials d_dw(double u, double v, double w) { return {0, 0, 0, 0, 0, 0, 0, 1, 2 * w, 0, u, v}; }

/// One axis' fitted coefficients in its model's term order, with their covariance.
struct AxisFit {
  std::vector<double> c;
  Eigen::MatrixXd covariance;  // c.size() x c.size()
};

/// T_C = offset_C + scale_C_per_V * v.
struct TemperatureScale {
  double offset_C = 0.0;
  double scale_C_per_V = 0.0;
};

/// Everything a calibration file carries (docs/calibration.md).
struct ImuCalibration {
  std::uint32_t serial = 0;  // the card's registers 0-1 / CAN id frame
  std::string device_model, date;
  bool has_paper = false;
  std::array<AxisFit, 3> accel, gyro;  // equation 2 (12 terms), equation 3 (9 terms)
  bool has_manufacturer = false;
  std::array<AxisFit, 3> accel_mfr, gyro_mfr;  // [C0 bias, C1 scale]
  std::array<double, adc::kChannels> kappa{};  // charge injection per channel
  bool has_accel_temp = false, has_gyro_temp = false;
  std::array<TemperatureScale, 3> accel_temp, gyro_temp;
  ThermalModel accel_thermal;  // m/s^2 / degC^k: feeds the filter's [imu.thermal] too
  ThermalModel gyro_thermal;   // rad/s / degC^k
};

/// Three axes of the 12-monomial polynomial (absent terms are zero).
class TriadPolynomial {
 public:
  TriadPolynomial() = default;
  /// `terms` gives the paper number of each entry of fits[i].c.
  template <std::size_t N>
  TriadPolynomial(const std::array<AxisFit, 3>& fits, const std::array<int, N>& terms) {
    set(fits, terms.data(), N);
  }
  TriadPolynomial(const std::array<AxisFit, 3>& fits, const int* terms, std::size_t n) { set(fits, terms, n); }
  /// Physical value of the three axes from their volts.
  Eigen::Vector3d operator()(const Eigen::Vector3d& v_V) const;
  /// d output_i / d v_j.
  Eigen::Matrix3d jacobian(const Eigen::Vector3d& v_V) const;
  /// The volts whose image is y, by Newton iteration from the linear guess;
  /// false when it does not converge (y beyond what the polynomial reaches).
  bool inverse(const Eigen::Vector3d& y, Eigen::Vector3d& v_V) const;

 private:
  void set(const std::array<AxisFit, 3>& fits, const int* terms, std::size_t n);
  std::array<std::array<double, kPolyTerms>, 3> c_{};
};

/// The calibration as a config uses it: model choice, channel map, scan order.
class ImuCalibrator {
 public:
  /// Throws std::invalid_argument when the calibration lacks what the config
  /// needs (the chosen model, temperature scaling of a mapped channel) or has
  /// a non-zero kappa on the scan's first channel.
  ImuCalibrator(const ImuCalibration& cal, const AdcImuConfig& config);

  /// v (charge injection corrected) = v_meas - kappa v_meas,prev, per channel.
  void remove_charge_injection(const std::array<double, adc::kChannels>& v_meas,
                               std::array<double, adc::kChannels>& v) const;
  /// The forward model for the simulator: v_meas in scan order from v.
  void add_charge_injection(const std::array<double, adc::kChannels>& v,
                            std::array<double, adc::kChannels>& v_meas) const;

  /// Rates, specific force and temperatures from corrected channel volts;
  /// sets out's w_ib_b_radps, f_b_mps2, temp_a_C, has_temperature (t_ns untouched).
  void to_physical(const std::array<double, adc::kChannels>& v, ImuSample& out) const;
  /// The inverse for the simulator: the channel volts of a physical sample
  /// (thermal bias always included: it is the sensor's). Spare channels 0 V.
  /// Gyro temperature channels read the accelerometer temperature of their
  /// axis. False when a polynomial cannot reach the sample (volts then hold
  /// the last Newton iterate).
  bool to_volts(const ImuSample& s, std::array<double, adc::kChannels>& v) const;

  /// Whether the accelerometer thermal bias is removed here.
  bool accel_thermal_here() const { return accel_thermal_here_; }

 private:
  Eigen::Vector3d gyro_temperatures(const std::array<double, adc::kChannels>& v, bool& ok) const;

  std::array<int, adc::kChannels> scan_order_;
  std::array<int, 3> gyro_, accel_, accel_T_, gyro_T_;
  TriadPolynomial accel_poly_, gyro_poly_;
  std::array<double, adc::kChannels> kappa_;
  std::array<TemperatureScale, 3> accel_temp_, gyro_temp_;
  ThermalModel accel_thermal_, gyro_thermal_;
  bool accel_thermal_here_;
};

}  // namespace navd::drv
