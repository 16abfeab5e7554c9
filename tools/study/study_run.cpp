#include "tools/study/study_run.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <memory>

#include "runtime/log_inputs.h"
#include "runtime/magnetic_setup.h"
#include "runtime/solution_csv.h"
#include "tools/sim/raw_writer.h"
#include "tools/sim/sim_writer.h"

namespace navd::study {
namespace {

// Holds shorter than this are tilts or pauses, not test attitudes.
constexpr double kMinHold_s = 30.0;
// The filter settles after a tilt: a hold's first third is left out.
constexpr double kSettleFraction = 1.0 / 3.0;
// Around the hard brake: the dive, the settling and the rest after it.
constexpr double kBeforeBrake_s = 2.0, kAfterBrake_s = 8.0;

// The segments' windows, clipped to the simulated duration.
void find_windows(const sim::Scenario& sc, double duration_s, ScenarioRun& run) {
  double t = 0.0, speed = 0.0, roll = 0.0, pitch = 0.0, grade = 0.0;
  for (const sim::Segment& s : sc.motion.segments) {
    const double t1 = std::min(t + s.duration_s, duration_s);
    const bool still = speed == 0.0 && s.speed_mps == 0.0 && s.roll_rad == roll && s.pitch_rad == pitch &&
                       s.grade_rad == grade;
    if (t1 > t) {
      if (still && t1 - t >= kMinHold_s)
        run.holds.push_back({s.label.empty() ? "rest" : s.label, t + kSettleFraction * (t1 - t), t1});
      if (s.label == "hard brake")
        run.events.push_back({s.label, t - kBeforeBrake_s, std::min(t1 + kAfterBrake_s, duration_s)});
      if (still && grade != 0.0) run.events.push_back({"parked on the ramp", t, t1});
    }
    t += s.duration_s;
    speed = s.speed_mps, roll = s.roll_rad, pitch = s.pitch_rad, grade = s.grade_rad;
  }
}

CaseRun run_case(const StudyCase& c, const NavdConfig& recorded, const std::string& imu_file,
                 const MagCorrection& mag, const std::string& navlog, const io::NavTable& truth,
                 double output_rate_hz, std::vector<GpsSample>* gps_out) {
  const NavdConfig wanted = case_config(recorded, c, imu_file, mag, output_rate_hz);
  runtime::LogInputs log = runtime::read_log_inputs(wanted, navlog);
  const NavdConfig cfg = runtime::config_for_decoded(wanted, log.calibration);
  std::unique_ptr<MagneticReference> ref;
  if (cfg.filter.mag.mode != MagMode::Off)
    ref = std::make_unique<MagneticReference>(runtime::magnetic_reference(cfg.filter));
  runtime::SolutionTable table(StateLayout(cfg.filter.states), false);
  runtime::FeedSinks sinks;
  sinks.solution = [&table](const Solution& s) { table.add(s); };
  const runtime::FeedResult r = runtime::run_inputs(cfg, ref.get(), log.inputs, {}, sinks);
  if (gps_out) *gps_out = log.inputs.gps;
  return {c, table.table(), post::evaluate(truth, table.table(), 0.0), runtime::run_summary(r),
          log.calibration_source};
}

}  // namespace

ScenarioRun run_scenario(const sim::Simulation& sim, const std::string& imu_file, const MagCorrection& mag,
                         const std::string& dir, double output_rate_hz) {
  std::filesystem::create_directories(dir);
  const std::string navlog = dir + "/raw.navlog";
  sim::write_raw_navlog(sim, navlog);
  const NavdConfig recorded = runtime::config_from_log(navlog);
  const io::NavTable truth = sim::truth_table(sim.truth);
  ScenarioRun run;
  run.scenario = sim.scenario.name;
  run.duration_s = sim.duration_s;
  run.truth_errors = sim.sensor_truth;
  find_windows(sim.scenario, sim.duration_s, run);
  for (const StudyCase& c : study_cases()) {
    run.cases.push_back(
        run_case(c, recorded, imu_file, mag, navlog, truth, output_rate_hz, run.cases.empty() ? &run.gps : nullptr));
    const std::string path = dir + "/counters_" + c.name + ".txt";
    std::ofstream out(path);
    out << "IMU calibration: " << run.cases.back().calibration_source << "\n" << run.cases.back().counters;
    if (!out) throw std::runtime_error(path + ": cannot write the file");
  }
  return run;
}

}  // namespace navd::study
