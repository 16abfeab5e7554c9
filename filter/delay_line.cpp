#include "filter/delay_line.h"

#include <cmath>

namespace navd {

std::size_t delay_line_capacity(double horizon_s, double rate_hz) {
  return static_cast<std::size_t>(std::ceil(2.0 * horizon_s * rate_hz)) + 16;
}

DelayLine::DelayLine(const FilterConfig& cfg)
    : imu(delay_line_capacity(cfg.filter.delay_horizon_s, cfg.imu.rate_hz)),
      gps(delay_line_capacity(cfg.filter.delay_horizon_s, kMaxGpsRate_hz)),
      mag(delay_line_capacity(cfg.filter.delay_horizon_s, kMaxMagRate_hz)),
      horizon_ns_(s_to_ns(cfg.filter.delay_horizon_s)) {}

}  // namespace navd
