#include "drivers/gps/gps_clock.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "drivers/gps/gps_time.h"

namespace navd::drv::gps {
namespace {
constexpr std::int64_t kAmbiguity_ns = 400000000;  // |residual| beyond 0.4 s: too near 0.5 s
constexpr double kMaxRateError = 1e-3;             // crystals are off by ppm, not per mille
constexpr std::int64_t kMaxRateSpan_s = 10;
}  // namespace

GpsClock::GpsClock(double latency_s, int window)
    : latency_ns_(static_cast<std::int64_t>(std::llround(latency_s * 1e9))), window_(window) {
  if (window < 1 || window > kMaxWindow) {
    throw std::invalid_argument("GpsClock: window must be in 1.." + std::to_string(kMaxWindow));
  }
  if (!(latency_s >= 0.0)) throw std::invalid_argument("GpsClock: latency_s must be >= 0");
}

std::int64_t GpsClock::coarse_offset_ns() const {
  return *std::min_element(offsets_.begin(), offsets_.begin() + n_offsets_) - latency_ns_;
}

void GpsClock::pps_edge(std::int64_t t_mono_ns) {
  ++counters_.pps_edges;
  pending_edge_ns_ = t_mono_ns;
  edge_pending_ = true;
  if (n_offsets_ > 0) pair_edge();
}

void GpsClock::pair_edge() {
  edge_pending_ = false;
  const std::int64_t gps_est = pending_edge_ns_ - coarse_offset_ns();
  const std::int64_t second = (gps_est + kNsPerS / 2) / kNsPerS;
  if (std::abs(gps_est - second * kNsPerS) > kAmbiguity_ns) {
    ++counters_.pps_ambiguous;
    return;
  }
  ++counters_.pps_paired;
  if (has_pair_ && second > edge_second_) {
    prev_edge_ns_ = edge_ns_;
    prev_edge_second_ = edge_second_;
    has_prev_pair_ = true;
  }
  has_pair_ = true;
  edge_ns_ = pending_edge_ns_;
  edge_second_ = second;
  rate_ = 1.0;
  const std::int64_t span_s = edge_second_ - prev_edge_second_;
  if (has_prev_pair_ && span_s > 0 && span_s <= kMaxRateSpan_s) {
    const double r = static_cast<double>(edge_ns_ - prev_edge_ns_) / (span_s * 1e9);
    if (std::abs(r - 1.0) < kMaxRateError) rate_ = r;
  }
}

std::int64_t GpsClock::epoch(std::int64_t gps_ns, std::int64_t t_arrival_ns) {
  offsets_[next_offset_] = t_arrival_ns - gps_ns;
  next_offset_ = (next_offset_ + 1) % window_;
  n_offsets_ = std::min(n_offsets_ + 1, window_);
  if (edge_pending_) pair_edge();
  pps_in_use_ = has_pair_ && t_arrival_ns - edge_ns_ <= std::llround(kPpsTimeout_s * 1e9) &&
                t_arrival_ns >= edge_ns_;
  if (pps_in_use_) {
    ++counters_.epochs_pps;
    const double dt = static_cast<double>(gps_ns - edge_second_ * kNsPerS) * rate_;
    return edge_ns_ + std::llround(dt);
  }
  ++counters_.epochs_coarse;
  return gps_ns + coarse_offset_ns();
}

}  // namespace navd::drv::gps
