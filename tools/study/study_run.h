// One scenario of the calibration study: simulated, written as the devices
// deliver it (raw.navlog: the ADC card's scans, the receiver's bytes, the
// fluxgate's frames), and decoded and filtered once per case through the
// runtime that navtool run and navd share (read_log_inputs, run_inputs).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/nav_table.h"
#include "tools/post/eval.h"
#include "tools/sim/simulator.h"
#include "tools/study/study_cases.h"

namespace navd::study {

/// A stretch of the run named after the scenario's segments.
struct Window {
  std::string label;
  double t0_s = 0.0, t1_s = 0.0;
};

struct CaseRun {
  StudyCase c;
  io::NavTable solution;  // solution.csv's columns at the study's output rate
  post::EvalResult eval;  // against the truth, every epoch
  std::string counters;   // the filter's update counters (runtime::run_summary)
  std::string calibration_source;  // the IMU calibration it was decoded with (file, or the navlog's header)
};

struct ScenarioRun {
  std::string scenario;
  double duration_s = 0.0;
  std::vector<GpsSample> gps;                  // as decoded from the recording
  std::vector<sim::SensorTruth> truth_errors;  // the simulated sensor errors
  std::vector<Window> holds;                   // at rest in one attitude (the static test's three)
  std::vector<Window> events;                  // the hard brake and the parking on the ramp, where present
  std::vector<CaseRun> cases;                  // in study_cases() order
};

/// The simulation's recording goes to dir/raw.navlog (dir created); each
/// case decodes it with the recorded config changed by case_config (imu_file
/// and mag: the off-line calibrations), its
/// filter's counters to dir/counters_CASE.txt. Throws
/// what the navlog writer and reader or the filter's set-up throw.
ScenarioRun run_scenario(const sim::Simulation& sim, const std::string& imu_file, const MagCorrection& mag,
                         const std::string& dir, double output_rate_hz);

}  // namespace navd::study
