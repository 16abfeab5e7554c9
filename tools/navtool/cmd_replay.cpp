// navtool replay: a navlog recording played onto real interfaces at its
// recorded pace, for navd in live mode (hardware in the loop; tools/replay/).
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "core/time.h"
#include "runtime/log_inputs.h"
#include "tools/navtool/commands.h"
#include "tools/replay/player.h"

namespace navd::tool {
namespace {

struct ReplayArgs {
  std::string log, config;
  replay::ReplayOptions o;
  std::string imu_rtu, mag_rtu;
  int imu_tcp = 0, mag_tcp = 0;
};

// SIGINT and SIGTERM become readable on a signalfd that the replay loop polls,
// so that the report is printed on a stop as at the end.
int stop_signals_fd() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigprocmask(SIG_BLOCK, &set, nullptr);
  return signalfd(-1, &set, SFD_CLOEXEC);
}

replay::RegisterTarget register_target(int port, const std::string& rtu) {
  replay::RegisterTarget t;
  t.tcp = rtu.empty();
  t.port = port;
  t.symlink = rtu;
  return t;
}

// "clock: recording time 0.015500000 s plays at monotonic 8123.456789012 s,
// speed 1": a solution of navd live at monotonic m is of recording time
// 0.0155 + (m - 8123.456789012) * speed.
std::string clock_line(std::int64_t t_first_ns, std::int64_t due_ns, double speed) {
  char line[160];
  std::snprintf(line, sizeof line, "clock: recording time %.9f s plays at monotonic %.9f s, speed %g\n",
                ns_to_s(t_first_ns), ns_to_s(due_ns), speed);
  return line;
}

int do_replay(ReplayArgs a) {
  const NavdConfig cfg = a.config.empty() ? runtime::config_from_log(a.log) : load_config(a.config);
  auto reader = drv::navlog::NavlogReader::open(a.log);
  a.o.imu_modbus = register_target(a.imu_tcp, a.imu_rtu);
  a.o.mag_modbus = register_target(a.mag_tcp, a.mag_rtu);
  const int stop_fd = stop_signals_fd();
  a.o.on_start = [speed = a.o.speed](std::int64_t t_first_ns, std::int64_t due_ns) {
    std::cout << clock_line(t_first_ns, due_ns, speed) << std::flush;
  };
  replay::Player player(cfg, reader.header().calibration_toml, a.o);
  std::cerr << player.warnings();
  std::cout << player.endpoints() << std::flush;
  const replay::ReplayReport rep = player.run(reader, stop_fd);
  std::cout << rep.text << std::flush;
  ::close(stop_fd);
  return 0;
}

}  // namespace

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "replay", "Play a navlog's raw streams onto ptys, Modbus servers and CAN at the recorded pace");
  auto a = std::make_shared<ReplayArgs>();
  sub->add_option("log", a->log, "the navlog recording")->required()->check(CLI::ExistingFile);
  sub->add_option("--speed", a->o.speed, "pace factor (2: twice as fast as recorded)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--config", a->config, "the navd config naming the streams (default: the recording's)");
  sub->add_option("--delay", a->o.delay_s, "seconds from the endpoints' creation to the first record")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  auto* gps_pty = sub->add_option("--gps-pty", a->o.gps.symlink, "a symlink to the GPS pty");
  sub->add_option("--gps-device", a->o.gps.device, "write the GPS bytes to this tty instead")
      ->excludes(gps_pty);
  auto* mag_pty = sub->add_option("--mag-pty", a->o.mag_serial.symlink,
                                  "a symlink to the serial fluxgate's pty");
  sub->add_option("--mag-device", a->o.mag_serial.device, "write the fluxgate's bytes to this tty")
      ->excludes(mag_pty);
  auto* imu_tcp = sub->add_option("--imu-tcp", a->imu_tcp,
                                  "the ADC card's Modbus TCP port on 127.0.0.1 (0: a free one)")
                      ->check(CLI::Range(0, 65535));
  sub->add_option("--imu-rtu", a->imu_rtu, "serve the ADC card as Modbus RTU on a pty linked here")
      ->excludes(imu_tcp);
  auto* mag_tcp = sub->add_option("--mag-tcp", a->mag_tcp,
                                  "the fluxgate module's Modbus TCP port (0: a free one)")
                      ->check(CLI::Range(0, 65535));
  sub->add_option("--mag-rtu", a->mag_rtu, "serve the fluxgate module as Modbus RTU on a pty linked here")
      ->excludes(mag_tcp);
  sub->add_option("--can", a->o.can_interface, "SocketCAN interface (default: the config's)");
  navd::tool::set_action(sub, [a] { return do_replay(*a); });
});

}  // namespace navd::tool
