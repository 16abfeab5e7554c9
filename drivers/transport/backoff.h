// Reconnect delays that grow geometrically: initial, initial*factor, ...,
// capped; back to initial once the link delivers again. Pure (no clock):
// the transports ask it for the next delay and keep the time themselves.
#pragma once

#include <cstdint>

namespace navd::drv {

struct BackoffConfig {
  std::int64_t initial_ns = 100'000'000;  // first delay after a loss
  double factor = 2.0;                    // growth per failed attempt, >= 1
  std::int64_t cap_ns = 5'000'000'000;    // longest delay, >= initial_ns
};

class Backoff {
 public:
  /// Throws std::invalid_argument unless 0 < initial_ns <= cap_ns and factor >= 1.
  explicit Backoff(const BackoffConfig& cfg);
  /// The delay to wait now; the one after it grows by the factor up to the cap.
  std::int64_t next();
  /// The delay next() would return.
  std::int64_t peek() const { return delay_ns_; }
  /// After a success: the next loss waits initial_ns again.
  void reset() { delay_ns_ = cfg_.initial_ns; }

 private:
  BackoffConfig cfg_;
  std::int64_t delay_ns_;
};

}  // namespace navd::drv
