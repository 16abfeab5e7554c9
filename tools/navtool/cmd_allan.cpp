// navtool allan: Allan deviation of a static IMU recording, its noise terms
// and the [imu] keys they suggest (docs/allan.md).
#include <iostream>
#include <memory>
#include <string>

#include "io/imu_csv.h"
#include "tools/allan/allan_plot.h"
#include "tools/allan/imu_allan.h"
#include "tools/navtool/commands.h"

namespace {

struct Opts {
  std::string imu, plot;
  double window_s = 0.0, window_start_s = 0.0;
};

int do_allan(const Opts& o) {
  const auto imu = navd::io::read_imu_csv(o.imu);
  std::cerr << imu.report.summary() << "\n";
  const navd::allan::ImuAllan a =
      navd::allan::analyse_imu(imu.data, {o.window_start_s, o.window_s});
  std::cout << navd::allan::report_text(a) << "\n" << navd::allan::imu_keys_toml(a);
  if (!o.plot.empty()) navd::allan::plot_allan(a, o.plot);
  return 0;
}

}  // namespace

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "allan", "Allan deviation of a static IMU recording: ARW, VRW, bias instability, RRW");
  auto opts = std::make_shared<Opts>();
  sub->add_option("imu", opts->imu, "imu.csv of the IMU at rest (rates or increments)")->required();
  sub->add_option("--plot", opts->plot, "write the log-log Allan plot with the fitted lines to this PNG");
  sub->add_option("--window-s", opts->window_s,
                  "also the white noise of a short static window of this length (s), e.g. with "
                  "the engine running; its level goes into the suggested keys")
      ->check(CLI::PositiveNumber);
  sub->add_option("--window-start", opts->window_start_s,
                  "start of that window after the first sample (s)")
      ->default_val(0.0)
      ->check(CLI::NonNegativeNumber);
  navd::tool::set_action(sub, [opts] { return do_allan(*opts); });
});
