// navtool study: the paper's calibration study, four configurations on the
// static test and the van drive from raw ADC records (docs/study.md).
#include <iostream>
#include <memory>

#include "tools/navtool/commands.h"
#include "tools/study/study.h"

namespace navd::tool {
namespace {

int study_run(const study::StudyOptions& o) {
  const study::StudyResult r = study::run_study(o);
  std::cout << "off-line calibration (without it: the card's manufacturer scale and bias, the magnetometer "
               "uncalibrated):\n"
            << r.imu_summary << "\n" << r.mag_summary << "\n\n"
            << study::table_markdown(r.table) << "\nwrote " << o.out_dir << "/study_table.md\n";
  for (const std::string& p : r.plots) std::cout << "plot: " << p << "\n";
  return 0;
}

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "study", "The paper's calibration study: off-line, on-line, both and neither, on the static test and the "
               "van drive from raw ADC records (docs/study.md)");
  auto o = std::make_shared<study::StudyOptions>();
  sub->add_option("--out", o->out_dir, "directory for the recordings, the table and the figures")->required();
  sub->add_option("--seed", o->seed, "random seed of the simulations")->capture_default_str();
  sub->add_option("--static-scenario", o->static_scenario, "the static test (built-in name or scenario file)")
      ->capture_default_str();
  sub->add_option("--drive-scenario", o->drive_scenario, "the drive (built-in name or scenario file)")
      ->capture_default_str();
  sub->add_option("--static-duration", o->static_s, "simulated time of the static test in s (default: its own)");
  sub->add_option("--drive-duration", o->drive_s, "simulated time of the drive in s (default: its own)");
  sub->add_option("--rate", o->output_rate_hz, "solution rate of the study (Hz)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_flag("--true-imu-calibration", o->true_imu_calibration,
                "off-line IMU calibration: the simulator's true coefficients instead of navtool cal's fit");
  sub->add_flag("--no-plot", [o](std::int64_t) { o->plots = false; }, "no PNG figures (no gnuplot needed)");
  set_action(sub, [o] { return study_run(*o); });
});

}  // namespace
}  // namespace navd::tool
