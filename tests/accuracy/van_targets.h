// The RMS accuracy targets for the van drive, shared by the
// in-process accuracy tests and the end-to-end test of navd live.
#pragma once

#include <array>

namespace navd::test {

/// The RMS targets for the van drive judged from 120 s, in the order
/// of post::error_component_names(): position N/E/D (m), velocity (m/s),
/// roll, pitch, heading (deg).
constexpr std::array<double, 9> kVanTargets = {0.008, 0.008, 0.012, 0.005, 0.005, 0.005, 0.01, 0.01, 0.04};

}  // namespace navd::test
