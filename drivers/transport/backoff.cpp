#include "drivers/transport/backoff.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace navd::drv {

Backoff::Backoff(const BackoffConfig& cfg) : cfg_(cfg), delay_ns_(cfg.initial_ns) {
  if (cfg.initial_ns <= 0 || cfg.cap_ns < cfg.initial_ns || !(cfg.factor >= 1.0))
    throw std::invalid_argument("reconnect backoff: need 0 < initial (" +
                                std::to_string(cfg.initial_ns) + " ns) <= cap (" +
                                std::to_string(cfg.cap_ns) + " ns) and factor (" +
                                std::to_string(cfg.factor) + ") >= 1");
}

std::int64_t Backoff::next() {
  const std::int64_t now = delay_ns_;
  const double grown = static_cast<double>(delay_ns_) * cfg_.factor;
  delay_ns_ = grown >= static_cast<double>(cfg_.cap_ns) ? cfg_.cap_ns
                                                        : static_cast<std::int64_t>(std::llround(grown));
  return now;
}

}  // namespace navd::drv
