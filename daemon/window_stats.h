// Quantiles of the last N values of a figure (tick lateness, latency), for
// the STATUS datagram: a ring written by the filter thread and a scratch
// copy for the selection, both allocated at construction, so that add() and
// quantile() never allocate.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace navd::daemon {

class WindowStats {
 public:
  explicit WindowStats(std::size_t window) : ring_(window), scratch_(window) {}

  void add(double v) {
    ring_[next_] = v;
    next_ = (next_ + 1) % ring_.size();
    if (n_ < ring_.size()) ++n_;
  }
  /// The q-quantile (0..1, nearest rank) of the values in the window; NaN
  /// when it is empty.
  double quantile(double q) {
    if (n_ == 0) return std::nan("");
    std::copy(ring_.begin(), ring_.begin() + static_cast<std::ptrdiff_t>(n_), scratch_.begin());
    const std::size_t k = std::min(n_ - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(n_))) - (q > 0 ? 1 : 0));
    std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(k),
                     scratch_.begin() + static_cast<std::ptrdiff_t>(n_));
    return scratch_[k];
  }
  std::size_t size() const { return n_; }

 private:
  std::vector<double> ring_, scratch_;
  std::size_t next_ = 0, n_ = 0;
};

}  // namespace navd::daemon
