// The simulation as the vehicle's transports would have delivered it:
// DIR/raw.navlog (docs/navlog.md), from the same samples as the CSV files,
// through each device's encoder (drivers/): the ADC card's register blocks or
// CAN frames with its data-ready edges, the receiver's bytes in the
// scenario's protocol with its PPS edges, the fluxgate's frames. The
// monotonic clock of the recording is the simulation time; GPS time starts
// at the scenario's date.
#pragma once

#include <string>

#include "tools/sim/simulator.h"

namespace navd::sim {

/// GPS time (ns since 1980-01-06, GPS scale) at simulation time 0: the
/// scenario's decimal year in UTC, rounded down to a whole second, plus the
/// leap seconds.
std::int64_t gps_start_ns(const Simulation& sim);

/// Writes the recording; the header carries navd.toml and calibration.toml.
/// Throws std::runtime_error naming the file when it cannot be written.
void write_raw_navlog(const Simulation& sim, const std::string& path);

}  // namespace navd::sim
