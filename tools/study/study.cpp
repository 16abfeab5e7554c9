#include "tools/study/study.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tools/study/study_plot.h"

namespace navd::study {

StudyResult run_study(const StudyOptions& opt) {
  std::filesystem::create_directories(opt.out_dir);
  StudyResult r;
  const sim::Simulation st = sim::simulate(sim::load_scenario(opt.static_scenario), opt.seed, opt.static_s);
  const MagCorrection mag = offline_mag_calibration(st.config, opt.seed, opt.out_dir + "/cal-mag", r.mag_summary);
  // One card on both runs (the simulator's, the same for every scenario at constant temperature).
  std::string imu_file;
  if (opt.true_imu_calibration)
    r.imu_summary = "IMU: the simulator's true equation 2 and 3 coefficients (the recording's calibration file)";
  else
    imu_file = offline_imu_calibration(st.imu_calibration, opt.seed, opt.out_dir + "/cal-imu", r.imu_summary);
  r.static_run = run_scenario(st, imu_file, mag, opt.out_dir + "/" + opt.static_scenario, opt.output_rate_hz);
  const sim::Simulation dr = sim::simulate(sim::load_scenario(opt.drive_scenario), opt.seed, opt.drive_s);
  if (dr.imu_calibration.serial != st.imu_calibration.serial)
    throw std::invalid_argument("the static test and the drive simulate different ADC cards");
  r.drive = run_scenario(dr, imu_file, mag, opt.out_dir + "/" + opt.drive_scenario, opt.output_rate_hz);
  r.table = measure(r.static_run, r.drive);
  const std::string table = opt.out_dir + "/study_table.md";
  std::ofstream out(table);
  out << table_markdown(r.table);
  if (!out) throw std::runtime_error(table + ": cannot write the file");
  if (opt.plots) r.plots = plot_study(r.static_run, r.drive, opt.out_dir);
  return r;
}

}  // namespace navd::study
