// Drives longer than the van's ten minutes, for the outage and soak tests
// (issue 14, section 3): the van scenario's initial rest, then its moving
// part (move-off to parked on the ramp, 540 s) driven lap after lap.
#pragma once

#include "tools/sim/scenario.h"

namespace navd::test {

/// The van scenario over duration_s: the rest, then as many laps as fit
/// (the last one cut at duration_s).
sim::Scenario long_van(double duration_s);

}  // namespace navd::test
