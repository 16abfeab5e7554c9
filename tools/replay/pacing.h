// The pace of a replay: each record's deadline on CLOCK_MONOTONIC from its
// recorded time (the recording's first record plays at the start, the others
// at their recorded offsets divided by the speed factor), and the figures of
// how late the records actually went out against those deadlines.
#pragma once

#include <cstdint>
#include <vector>

namespace navd::replay {

class Pacer {
 public:
  /// t_first_ns: the recording's first record time; start_ns: the monotonic
  /// instant it plays at. Throws std::invalid_argument unless speed > 0.
  Pacer(double speed, std::int64_t t_first_ns, std::int64_t start_ns);
  /// The absolute CLOCK_MONOTONIC deadline of a record recorded at t_rec_ns.
  std::int64_t deadline_ns(std::int64_t t_rec_ns) const;

 private:
  double speed_;
  std::int64_t t_first_ns_, start_ns_;
};

/// Lateness quantiles (nearest rank), in ns: played time minus deadline.
struct PacingFigures {
  std::uint64_t count = 0;
  std::int64_t p50_ns = 0, p99_ns = 0, max_ns = 0;
};

class PacingLog {
 public:
  /// Keeps one value per played record (8 bytes: an hour of a typical
  /// recording, 940 k records, is 7.5 MB).
  void add(std::int64_t late_ns) { late_ns_.push_back(late_ns); }
  PacingFigures figures() const;

 private:
  std::vector<std::int64_t> late_ns_;
};

}  // namespace navd::replay
