// navtool study: the paper's calibration study (Lorga et al., sections 4.2
// and 4.3, Figs. 6 to 9) from raw ADC records through the drivers: the static
// three-attitude test and the van drive simulated as the devices deliver them,
// each run in four configurations (study_cases.h), measured against the
// truth and the GPS track angle (study_metrics.h), plotted (study_plot.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/study/study_metrics.h"

namespace navd::study {

struct StudyOptions {
  std::string out_dir;
  std::uint64_t seed = 1;
  std::string static_scenario = "static", drive_scenario = "van";
  double static_s = 0.0, drive_s = 0.0;  // <= 0: the scenarios' durations
  double output_rate_hz = 10.0;
  bool plots = true;
  // The IMU's off-line calibration: navtool cal on the card's simulated
  // tilt and turn tables, or (true) the simulator's own coefficients.
  bool true_imu_calibration = false;
};

struct StudyResult {
  ScenarioRun static_run, drive;
  StudyTable table;
  std::string imu_summary, mag_summary;
  std::vector<std::string> plots;
};

/// Writes out_dir/{static,van}/raw.navlog and counters_*.txt, out_dir/cal-mag/ (mag.csv,
/// mag_cal.toml), out_dir/study_table.md and, with plots, the figures.
StudyResult run_study(const StudyOptions& opt);

}  // namespace navd::study
