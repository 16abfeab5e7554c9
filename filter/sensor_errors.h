// The estimated sensor errors (every active state after position, velocity
// and attitude: biases, scale factors, misalignments, temperatures, the
// magnetometer bias, lever arm, GPS time offset) with their covariance, as
// the Navigator exports them at the end of a run and takes them at the
// start of the next (a warm start, docs/filter.md). Values in the state
// layout's units (StateLayout::state_name); the covariance among them only,
// since the navigation errors of one run say nothing about the next.
#pragma once

#include "filter/state_layout.h"

namespace navd {

/// Position, velocity and attitude: the states before the sensor errors.
constexpr int kNavErrorStates = 9;

struct SensorErrors {
  int n = 0;    // L.n() - kNavErrorStates of the layout they were taken with
  StateVector x;  // n values, in layout order
  StateMatrix P;  // n x n covariance
};

/// Whether e fits layout L and is usable: finite, P symmetric (to 1e-9
/// relative) with a positive diagonal.
bool usable(const SensorErrors& e, const StateLayout& L);

}  // namespace navd
