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
  r.static_run = run_scenario(st, mag, opt.out_dir + "/" + opt.static_scenario, opt.output_rate_hz);
  const sim::Simulation dr = sim::simulate(sim::load_scenario(opt.drive_scenario), opt.seed, opt.drive_s);
  r.drive = run_scenario(dr, mag, opt.out_dir + "/" + opt.drive_scenario, opt.output_rate_hz);
  r.table = measure(r.static_run, r.drive);
  const std::string table = opt.out_dir + "/study_table.md";
  std::ofstream out(table);
  out << table_markdown(r.table);
  if (!out) throw std::runtime_error(table + ": cannot write the file");
  if (opt.plots) r.plots = plot_study(r.static_run, r.drive, opt.out_dir);
  return r;
}

}  // namespace navd::study
