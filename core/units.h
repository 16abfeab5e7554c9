// The unit constants every layer shares: radians and SI inside navd, degrees
// and g only at the edges (config files, CSV columns, printed summaries).
#pragma once

#include <cmath>

namespace navd {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kRadToDeg = 180.0 / M_PI;
/// Standard gravity (m/s^2), the g of "mg" in datasheets and config keys
/// (CGPM 1901); not the local gravity, which earth::gravity_e gives.
constexpr double kG0_mps2 = 9.80665;
/// One milli-g (m/s^2), as written in datasheets and config keys.
constexpr double kMilliG_mps2 = 9.80665e-3;

}  // namespace navd
