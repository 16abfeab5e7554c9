// `navtool allan`: the Allan analysis of a static IMU recording, per gyro
// and accelerometer axis, and the [imu] keys of navd.toml it suggests
// (docs/allan.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/samples.h"
#include "tools/allan/allan.h"

namespace navd::allan {

/// One sensor axis: its Allan curve, the fit and (on request) the white
/// noise of the short window. Rates in rad/s (gyros) and m/s^2 (accelerometers).
struct AxisAllan {
  std::string name;  // gyro_x ... accel_z
  AllanCurve curve;
  NoiseFit fit;
  std::optional<double> window_white;  // unit*sqrt(s)
};

struct ImuAllan {
  double tau0_s = 0.0;       // the median sample interval
  double duration_s = 0.0;
  std::size_t samples = 0;
  std::array<AxisAllan, 6> axes;  // gyro x y z, accel x y z
  double window_start_s = 0.0, window_s = 0.0;  // window_s 0: no window
};

struct WindowSpec {
  double start_s = 0.0;  // from the recording's first sample
  double length_s = 0.0;  // 0: none
};

/// Analyses the samples (rates, or increments divided by their intervals).
/// Throws std::invalid_argument for fewer than 64 samples, or a window that
/// holds fewer than 2.
ImuAllan analyse_imu(const std::vector<ImuSample>& samples, const WindowSpec& window = {});

/// The fitted values and slopes per axis in the units of navd.toml (deg/sqrt(h),
/// deg/h, m/s/sqrt(h), mg), and the window's white noise.
std::string report_text(const ImuAllan& a);

/// The [imu] keys to paste into navd.toml: the largest axis of each sensor
/// (the filter has one level per sensor); the white noise of the window when
/// there is one (a vehicle's filter must use the level with the engine
/// running), the Allan fit otherwise; the bias instability as a Gauss-Markov
/// process of that steady-state sigma with the gyros' flat-part tau.
std::string imu_keys_toml(const ImuAllan& a);

}  // namespace navd::allan
