// A simulated drive through the filter and its evaluation against the truth,
// in-process: the accuracy tests' common ground.
#pragma once

#include <limits>
#include <string>

#include "tests/accuracy/van_targets.h"
#include "tools/post/eval.h"
#include "runtime/run_inputs.h"
#include "tools/sim/simulator.h"

namespace navd::test {

struct DriveInputs {
  bool gps = true;
  bool mag = true;
  double until_s = std::numeric_limits<double>::infinity();
};

struct Drive {
  runtime::FeedResult run;
  io::NavTable solution;
  post::EvalResult eval;
};

/// Runs the filter configured by cfg over the simulation's samples and
/// evaluates the solution from from_s on.
Drive run_drive(const sim::Simulation& sim, const NavdConfig& cfg, double from_s, const DriveInputs& in = {});

/// The same over given inputs (e.g. decoded from a navlog), against `truth`.
Drive run_inputs(const runtime::RunInputs& inputs, const NavdConfig& cfg, const io::NavTable& truth,
                 double from_s, double until_s = std::numeric_limits<double>::infinity());

/// The true sensor errors closest to t_s.
const sim::SensorTruth& sensor_truth_at(const sim::Simulation& sim, double t_s);

}  // namespace navd::test
