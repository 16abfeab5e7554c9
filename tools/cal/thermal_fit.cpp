#include "tools/cal/thermal_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/units.h"
#include "tools/cal/apply.h"
#include "tools/cal/cal_csv.h"
#include "tools/cal/tables.h"

namespace navd::cal {
namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};

LinearFit fit_poly(const std::vector<double>& T, const std::vector<double>& e,
                   const std::vector<std::size_t>& rows, int order, double T_ref, const std::string& what) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), order + 1);
  Eigen::VectorXd y(static_cast<Eigen::Index>(rows.size()));
  std::vector<std::string> names;
  for (int k = 0; k <= order; ++k) names.push_back("c" + std::to_string(k));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto i = static_cast<Eigen::Index>(r);
    double p = 1.0;
    for (int k = 0; k <= order; ++k, p *= T[rows[r]] - T_ref) A(i, k) = p;
    y(i) = e[rows[r]];
  }
  try {
    return fit_linear(A, y, names, {});
  } catch (const std::invalid_argument& ex) {
    throw std::invalid_argument(what + ": " + ex.what() +
                                " (the temperature range is too small for this order)");
  }
}

ThermalAxis fit_axis(const std::vector<double>& T, const std::vector<double>& e,
                     const std::vector<std::size_t>& all, const std::vector<std::size_t>& up,
                     const std::vector<std::size_t>& down, int order, double T_ref, const std::string& what) {
  ThermalAxis a;
  a.all = fit_poly(T, e, all, order, T_ref, what);
  a.heating = fit_poly(T, e, up, order, T_ref, what + " heating");
  a.cooling = fit_poly(T, e, down, order, T_ref, what + " cooling");
  auto range = [&](const std::vector<std::size_t>& rows) {
    double lo = INFINITY, hi = -INFINITY;
    for (const std::size_t r : rows) lo = std::min(lo, T[r]), hi = std::max(hi, T[r]);
    return std::pair{lo, hi};
  };
  const auto [lu, hu] = range(up);
  const auto [ld, hd] = range(down);
  const double lo = std::max(lu, ld), hi = std::min(hu, hd);
  for (int k = 0; k <= 100; ++k) {
    const double t = lo + (hi - lo) * k / 100.0;
    const double d = std::abs(thermal_poly(a.heating, t - T_ref) - thermal_poly(a.cooling, t - T_ref));
    if (d > a.hysteresis) a.hysteresis = d, a.hysteresis_at_C = t;
  }
  return a;
}

}  // namespace

double thermal_poly(const LinearFit& f, double dT) {
  double y = 0.0, p = 1.0;
  for (Eigen::Index k = 0; k < f.c.size(); ++k, p *= dT) y += f.c(k) * p;
  return y;
}

ThermalResult fit_thermal(const std::string& path, const drv::ImuCalibration& cal, const ThermalOptions& o) {
  const CalCsv in(path, {"t_s", "temp_C", "v_ax_V", "v_ay_V", "v_az_V", "v_gx_V", "v_gy_V", "v_gz_V"});
  Calibrations cs;
  cs.has_imu = true;
  cs.imu = cal;
  cs.manufacturer = o.manufacturer;
  drv::TriadPolynomial pa, pg;
  if (!accel_polynomial(cs, pa) || !gyro_polynomial(cs, pg))
    throw std::invalid_argument(
        "the calibration file has no accelerometer and gyro model of that kind "
        "to express the chamber's volts in physical units (navtool cal accel, gyro)");
  const std::vector<double> t = in.numbers("t_s"), T = in.numbers("temp_C");
  std::array<std::vector<double>, 3> va, vg;
  const char* vn[6] = {"v_ax_V", "v_ay_V", "v_az_V", "v_gx_V", "v_gy_V", "v_gz_V"};
  for (int i = 0; i < 3; ++i) va[i] = in.numbers(vn[i]), vg[i] = in.numbers(vn[3 + i]);
  const std::size_t n = in.rows();
  ThermalResult r;
  r.options = o;
  r.samples = static_cast<int>(n);
  const Eigen::Vector3d f = specific_force_at_rest(o.site, o.roll_rad, o.pitch_rad);
  std::array<std::vector<double>, 3> ea, eg;
  for (int i = 0; i < 3; ++i) ea[i].resize(n), eg[i].resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d a = pa({va[0][k], va[1][k], va[2][k]}) - f;
    const Eigen::Vector3d g = pg({vg[0][k], vg[1][k], vg[2][k]});
    for (int i = 0; i < 3; ++i) ea[i][k] = a(i), eg[i][k] = g(i);
  }
  // Heating or cooling from the temperature change over +-30 s.
  std::vector<std::size_t> all(n), up, down;
  r.phase.assign(n, 0);
  std::size_t lo = 0, hi = 0;
  for (std::size_t k = 0; k < n; ++k) {
    all[k] = k;
    while (t[lo] < t[k] - 30.0) ++lo;
    while (hi + 1 < n && t[hi + 1] <= t[k] + 30.0) ++hi;
    const double rate = t[hi] > t[lo] ? (T[hi] - T[lo]) / (t[hi] - t[lo]) * 60.0 : 0.0;
    if (rate > kThermalRateThreshold_C_per_min) {
      up.push_back(k);
      r.phase[k] = 1;
    } else if (rate < -kThermalRateThreshold_C_per_min) {
      down.push_back(k);
      r.phase[k] = -1;
    }
  }
  r.heating = static_cast<int>(up.size());
  r.cooling = static_cast<int>(down.size());
  if (up.empty() || down.empty())
    throw std::invalid_argument(path + ": needs both heating and cooling (temperature changing faster than " +
                                std::to_string(kThermalRateThreshold_C_per_min) + " degC/min): found " +
                                std::to_string(up.size()) + " heating and " + std::to_string(down.size()) +
                                " cooling samples");
  r.T_min_C = *std::min_element(T.begin(), T.end());
  r.T_max_C = *std::max_element(T.begin(), T.end());
  for (int i = 0; i < 3; ++i) {
    r.accel[i] = fit_axis(T, ea[i], all, up, down, o.accel_order, o.reference_C,
                          std::string("accelerometer ") + kAxisNames[i]);
    r.gyro[i] =
        fit_axis(T, eg[i], all, up, down, o.gyro_order, o.reference_C, std::string("gyro ") + kAxisNames[i]);
  }
  r.temp_C = T;
  r.accel_error_mps2 = std::move(ea);
  r.gyro_error_radps = std::move(eg);
  return r;
}

void store(const ThermalResult& r, drv::ImuCalibration& cal) {
  auto put = [&](const std::array<ThermalAxis, 3>& axes, int order, ThermalModel& m) {
    m.order = order;
    m.T_ref_C = r.options.reference_C;
    m.c.setZero();
    for (int i = 0; i < 3; ++i)
      for (int k = 1; k <= order; ++k) m.c(i, k - 1) = axes[i].all.c(k);
  };
  put(r.accel, r.options.accel_order, cal.accel_thermal);
  put(r.gyro, r.options.gyro_order, cal.gyro_thermal);
}

std::string describe(const ThermalResult& r) {
  std::ostringstream o;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "Thermal fit, %d samples (%d heating, %d cooling), %.1f to %.1f degC, T_ref %.1f degC\n",
                r.samples, r.heating, r.cooling, r.T_min_C, r.T_max_C, r.options.reference_C);
  o << buf;
  auto axes = [&](const char* sensor, const std::array<ThermalAxis, 3>& a, const char* unit) {
    for (int i = 0; i < 3; ++i) {
      const Eigen::VectorXd se = a[i].all.standard_error();
      std::snprintf(buf, sizeof buf, "%s %s:", sensor, kAxisNames[i]);
      o << buf;
      for (Eigen::Index k = 0; k < a[i].all.c.size(); ++k) {
        std::snprintf(buf, sizeof buf, " c%d %+.4e +- %.1e", static_cast<int>(k), a[i].all.c(k), se(k));
        o << buf;
      }
      std::snprintf(
          buf, sizeof buf,
          "\n  residual RMS %.3g %s (heating %.3g, cooling %.3g); hysteresis %.3g %s at %.1f degC\n",
          a[i].all.rms(), unit, a[i].heating.rms(), a[i].cooling.rms(), a[i].hysteresis, unit,
          a[i].hysteresis_at_C);
      o << buf;
    }
  };
  axes("accelerometer", r.accel, "m/s^2");
  axes("gyro", r.gyro, "rad/s");
  o << "c0 (the bias at T_ref left by the polynomials) is reported, not written.\n";
  return o.str();
}

}  // namespace navd::cal
