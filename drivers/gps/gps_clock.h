// GPS time to CLOCK_MONOTONIC (both in ns).
//
// With PPS: each edge of the PPS line (its kernel timestamp, monotonic) is
// the top of a GPS second. The edge is paired with its second through the
// coarse offset below: second = round((t_edge - offset) / 1 s); an edge
// within 0.1 s of the half-second, where that rounding is ambiguous, is not
// used (counted). After pairing, t_mono = t_edge + (t_gps - second) * rate,
// with the monotonic clock's rate measured between the last two paired edges
// (1 until there are two): exact to the edge timestamp's jitter. PPS is used
// while the last paired edge is at most pps_timeout_s older than the epoch's
// arrival.
//
// Without PPS: offset = min over the last N epochs of (t_arrival - t_gps)
// minus latency_s, t_mono = t_gps + offset. The minimum is the epoch that
// waited least in the receiver and the serial line; latency_s is that
// shortest delay (receiver computation plus transmission of the epoch's
// packets), which the min filter cannot see and the config must give.
#pragma once

#include <array>
#include <cstdint>

namespace navd::drv::gps {

struct GpsClockCounters {
  std::uint64_t pps_edges = 0, pps_paired = 0, pps_ambiguous = 0;
  std::uint64_t epochs_pps = 0, epochs_coarse = 0;  // epochs mapped by each method
};

class GpsClock {
 public:
  static constexpr int kMaxWindow = 256;
  static constexpr double kPpsTimeout_s = 2.5;

  /// Throws std::invalid_argument unless 1 <= window <= kMaxWindow and latency_s >= 0.
  GpsClock(double latency_s, int window);

  /// A PPS edge at t_mono_ns (the kernel's event time).
  void pps_edge(std::int64_t t_mono_ns);
  /// Records an epoch's arrival and returns its time of validity on the
  /// monotonic clock.
  std::int64_t epoch(std::int64_t gps_ns, std::int64_t t_arrival_ns);

  /// Whether the last epoch was mapped through a PPS edge.
  bool pps_in_use() const { return pps_in_use_; }
  const GpsClockCounters& counters() const { return counters_; }

 private:
  void pair_edge();
  std::int64_t coarse_offset_ns() const;

  std::int64_t latency_ns_;
  int window_;
  std::array<std::int64_t, kMaxWindow> offsets_{};
  int n_offsets_ = 0, next_offset_ = 0;

  bool edge_pending_ = false, has_pair_ = false, has_prev_pair_ = false, pps_in_use_ = false;
  std::int64_t pending_edge_ns_ = 0;
  std::int64_t edge_ns_ = 0, edge_second_ = 0;  // the last paired edge
  std::int64_t prev_edge_ns_ = 0, prev_edge_second_ = 0;
  double rate_ = 1.0;  // monotonic ns per GPS ns
  GpsClockCounters counters_;
};

}  // namespace navd::drv::gps
