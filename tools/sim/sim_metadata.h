// DIR/truth_params.json of `navtool sim` (docs/simulator.md, "truth_params.json").
#pragma once

#include <string>

#include "tools/sim/simulator.h"

namespace navd::sim {

/// The run's drawn parameters and settings as one JSON object (text).
std::string truth_params_json(const Simulation& sim);

}  // namespace navd::sim
