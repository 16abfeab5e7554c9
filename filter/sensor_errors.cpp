#include "filter/sensor_errors.h"

#include <cmath>

namespace navd {

bool usable(const SensorErrors& e, const StateLayout& L) {
  const int n = L.n() - kNavErrorStates;
  if (e.n != n || e.x.size() != n || e.P.rows() != n || e.P.cols() != n) return false;
  if (!e.x.allFinite() || !e.P.allFinite()) return false;
  for (int i = 0; i < n; ++i) {
    if (!(e.P(i, i) > 0.0)) return false;
    for (int j = 0; j < i; ++j)
      if (std::abs(e.P(i, j) - e.P(j, i)) > 1e-9 * std::sqrt(e.P(i, i) * e.P(j, j))) return false;
  }
  return true;
}

}  // namespace navd
