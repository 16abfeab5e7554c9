// navtool sim: simulate a drive (or a static test) and write the sensor
// files, the truth and a matching navd.toml (docs/simulator.md).
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include "drivers/gps/gps_epoch.h"
#include "tools/navtool/commands.h"
#include "tools/sim/cal_sim.h"
#include "tools/sim/scenario.h"
#include "tools/sim/sim_writer.h"
#include "tools/sim/simulator.h"

namespace {

struct Opts {
  std::string scenario;
  std::uint64_t seed = 1;
  std::string out;
  double duration_s = 0.0;
  bool perfect = false;
  std::string gps_protocol;
  std::string trajectory, imu_timing, imu_data;
};

int do_sim(const Opts& o) {
  if (navd::sim::is_calibration_scenario(o.scenario)) {
    std::cout << navd::sim::simulate_calibration(o.scenario, o.seed, o.out) << "\n";
    return 0;
  }
  navd::sim::Scenario sc = navd::sim::load_scenario(o.scenario);
  if (o.perfect) sc.perfect = true;
  if (!o.trajectory.empty()) navd::sim::use_trajectory(sc, o.trajectory);
  if (!o.imu_timing.empty()) sc.mems.timing = navd::sim::parse_sample_timing(o.imu_timing);
  if (!o.imu_data.empty()) sc.mems.increments = o.imu_data == "increment";
  if (!o.gps_protocol.empty()) sc.raw.gps_protocol = navd::drv::gps::parse_protocol(o.gps_protocol.c_str());
  const navd::sim::Simulation sim = navd::sim::simulate(sc, o.seed, o.duration_s);
  navd::sim::write_simulation(sim, o.out);
  std::cout << navd::sim::summary(sim) << " Files written to " << o.out << ".\n";
  return 0;
}

}  // namespace

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand("sim", "Simulate IMU, GPS and magnetometer data with truth");
  auto opts = std::make_shared<Opts>();
  std::string names;
  for (const auto& n : navd::sim::builtin_scenario_names())
    names += (names.empty() ? "" : ", ") + n;
  for (const auto& n : navd::sim::calibration_scenario_names()) names += ", " + n;
  sub->add_option("--scenario", opts->scenario,
                  "built-in scenario (" + names + ") or a scenario TOML file")
      ->required();
  sub->add_option("--seed", opts->seed, "random seed (same seed, same data)")
      ->capture_default_str();
  sub->add_option("--out", opts->out, "output directory")->required();
  sub->add_option("--duration", opts->duration_s, "simulated time in s (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--perfect", opts->perfect, "error-free sensors: no biases, noise or distortion");
  sub->add_option("--gps-protocol", opts->gps_protocol,
                  "the receiver's protocol in raw.navlog (default: the scenario's [raw])")
      ->check(CLI::IsMember({"nmea", "ubx", "novatel"}));
  sub->add_option("--trajectory", opts->trajectory,
                  "drive the scenario's sensors along the motion of this built-in scenario or "
                  "file (e.g. urban)");
  sub->add_option("--imu-timing", opts->imu_timing,
                  "what an IMU sample is: the value at its stamp, or the mean over the interval "
                  "before or after it (default: the scenario's [imu] sample_timing)")
      ->check(CLI::IsMember({"instant", "mean_before", "mean_after"}));
  sub->add_option("--imu-data", opts->imu_data,
                  "rates or increments in imu.csv (default: the scenario's [imu] data)")
      ->check(CLI::IsMember({"rate", "increment"}));
  navd::tool::set_action(sub, [opts] { return do_sim(*opts); });
});
