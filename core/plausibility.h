// Physical plausibility of a sample's values: what no vehicle's sensor can
// report, whatever its range, so that a corrupted value (a decoder fed
// garbage, a hand-edited file, a bit flip in a recording) is refused before
// it reaches the filter, as a non-finite one is (docs/filter.md, "Late,
// dropped and bad samples"). The limits are far outside every sensor's
// measuring range and every vehicle's motion: they never refuse a real
// reading, only a value that cannot be one. A reading near a range is the
// driver's saturation flag's business (SampleFlags::saturated).
#pragma once

#include <cmath>

#include "core/samples.h"

namespace navd {

/// Angular rate magnitude (rad/s): 10000 deg/s, five times the widest MEMS gyro range.
constexpr double kMaxPlausibleRate_radps = 175.0;
/// Specific force magnitude (m/s^2): about 200 g, beyond the ranges of navigation accelerometers.
constexpr double kMaxPlausibleForce_mps2 = 2000.0;
/// Temperature of a sensor in operation (deg C).
constexpr double kMinPlausibleTemp_C = -100.0, kMaxPlausibleTemp_C = 200.0;
/// Ellipsoidal height (m): from below the deepest depression to above the stratosphere.
constexpr double kMinPlausibleHeight_m = -1.0e4, kMaxPlausibleHeight_m = 1.0e5;
/// Ground speed (m/s): Mach 30.
constexpr double kMaxPlausibleSpeed_mps = 1.0e4;
/// Magnetic flux density magnitude (nT): 10 mT, 150 times the Earth's field at its strongest.
constexpr double kMaxPlausibleField_nT = 1.0e7;

/// Finite rates and forces within the limits; increments are judged as
/// rates over the nominal interval dt_s.
inline bool plausible_imu(const ImuSample& s, double dt_s) {
  const double k = s.increments ? 1.0 / dt_s : 1.0;
  return s.w_ib_b_radps.allFinite() && s.f_b_mps2.allFinite() &&
         k * s.w_ib_b_radps.norm() <= kMaxPlausibleRate_radps && k * s.f_b_mps2.norm() <= kMaxPlausibleForce_mps2;
}

/// All three accelerometer temperatures finite and within the limits.
inline bool plausible_temperature(const Eigen::Vector3d& T_C) {
  return T_C.allFinite() && (T_C.array() >= kMinPlausibleTemp_C).all() && (T_C.array() <= kMaxPlausibleTemp_C).all();
}

/// A position on the ellipsoid's coordinates (longitude up to +-2 pi: some
/// formats count it from 0 to 360 deg) at a plausible height, and a
/// plausible velocity when the fix has one. Sigmas are checked by the filter.
/// Non-finite coordinates fail the comparisons, so this refuses them too
/// (Navigator::push_gps relies on it).
inline bool plausible_gps(const GpsSample& g) {
  const bool pos = std::fabs(g.lat_rad) <= 0.5 * M_PI && std::fabs(g.lon_rad) <= 2.0 * M_PI &&
                   g.h_m >= kMinPlausibleHeight_m && g.h_m <= kMaxPlausibleHeight_m;
  return pos && (!g.has_velocity || (g.v_n_mps.allFinite() && g.v_n_mps.norm() <= kMaxPlausibleSpeed_mps));
}

/// A finite field within the limit.
inline bool plausible_mag(const MagSample& m) {
  return m.B_m_nT.allFinite() && m.B_m_nT.norm() <= kMaxPlausibleField_nT;
}

}  // namespace navd
