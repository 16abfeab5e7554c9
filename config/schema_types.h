// The value types of the config schema: key ranges, enum choices and file
// units. Internal to navconfig.
#pragma once

#include <cmath>

#include "core/units.h"
#include "config/config_loader.h"

namespace navd::config_detail {

enum class Range { Any, NonNegative, Positive, Probability };

template <class E>
struct Choice {
  const char* name;
  E value;
};

// A file unit: si = file * mul / div. Mostly one operation (mul or div is 1,
// which is exact): each rounding leaves some doubles unreachable from any file
// value, which to_toml then cannot write back exactly. Degrees are
// file * pi / 180, the way filter_config.h writes its defaults; micro-units
// divide so that 100 ppm is exactly 1e-4.
struct Unit {
  double mul = 1.0, div = 1.0;
  double to_si(double file_value) const { return file_value * mul / div; }
};

constexpr Unit kSI{};
constexpr Unit kDeg{M_PI, 180.0};                         // deg -> rad
constexpr Unit kDegPerSqrtH{kDegToRad / 60.0}; // deg/sqrt(h) -> rad/sqrt(s)
constexpr Unit kDegPerH{kDegToRad / 3600.0}; // deg/h -> rad/s
constexpr Unit kDegPerHPerSqrtH{kDegToRad / 3600.0 / 60.0};  // deg/h/sqrt(h) -> rad/s/sqrt(s)
constexpr Unit kPerSqrtH{1.0, 60.0};                      // x/sqrt(h) -> x/sqrt(s)
constexpr Unit kMilliG{kMilliG_mps2};                 // mg -> m/s^2
constexpr Unit kMilliGPerSqrtH{kMilliG_mps2 / 60.0};  // mg/sqrt(h) -> m/s^2/sqrt(s)
constexpr Unit kMicro{1.0, 1e6};                          // ppm, urad -> 1, rad
constexpr Unit kMicroPerSqrtH{1.0, 6e7};                  // ppm/sqrt(h) -> 1/sqrt(s)

}  // namespace navd::config_detail
