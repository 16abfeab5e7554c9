// Temperature dependence of the accelerometer bias (Lorga et al., sec. 3.1:
// a third-order polynomial for accelerometers).
//
//   b_T,i(T_i) = sum_{k=1..order} c_{i,k} (T_i - T_ref)^k      (m/s^2)
//
// per accelerometer axis i, with T_i that axis' temperature (deg C). The
// constant term belongs to the bias itself. This is applied in exactly one
// place: by the filter when its temperature states are on, otherwise to the
// samples before they reach the filter (tools/run, drivers).
#pragma once

#include <Eigen/Dense>
#include <array>

#include "core/plausibility.h"
#include "core/samples.h"

namespace navd {

struct ThermalModel {
  static constexpr int kMaxOrder = 3;
  double T_ref_C = 20.0;
  int order = 0;  // 0: no thermal model
  /// c(i, k-1) is c_{i,k} in m/s^2 / degC^k.
  Eigen::Matrix<double, 3, kMaxOrder> c = Eigen::Matrix<double, 3, kMaxOrder>::Zero();

  /// b_T (m/s^2) at the three axis temperatures T_C.
  Eigen::Vector3d bias(const Eigen::Vector3d& T_C) const {
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      const double d = T_C(i) - T_ref_C;
      double p = d;
      for (int k = 0; k < order; ++k, p *= d) b(i) += c(i, k) * p;
    }
    return b;
  }

  /// d b_T,i / d T_i (m/s^2/degC): diagonal, each axis depends on its own temperature.
  Eigen::Vector3d slope(const Eigen::Vector3d& T_C) const {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      const double d = T_C(i) - T_ref_C;
      double p = 1.0;
      for (int k = 0; k < order; ++k, p *= d) s(i) += (k + 1) * c(i, k) * p;
    }
    return s;
  }
};

/// Removes the thermal bias from a sample by its own temperature readings:
/// the compensation used when the filter does not carry temperature states.
/// Samples without temperatures, or with a reading that cannot be one
/// (core/plausibility.h: the filter counts it), are left as they are.
inline void compensate_thermal(ImuSample& s, const ThermalModel& m, double dt_s) {
  if (!s.has_temperature || m.order == 0 || !plausible_temperature(s.temp_a_C)) return;
  s.f_b_mps2 -= (s.increments ? dt_s : 1.0) * m.bias(s.temp_a_C);
}

}  // namespace navd
