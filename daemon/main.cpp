// navd: the navigation daemon. Live on the vehicle's devices, or replaying a
// navlog recording (docs/daemon.md).
#include <exception>
#include <iostream>

#include "config/config_loader.h"
#include "daemon/options.h"

int main(int argc, char** argv) {
  navd::daemon::DaemonOptions opt;
  int code = 0;
  if (!navd::daemon::parse_options(argc, argv, opt, code)) return code;
  try {
    if (!opt.check_config.empty()) {
      navd::load_config(opt.check_config);
      std::cout << opt.check_config << ": ok\n";
      return 0;
    }
    std::cerr << "navd: live mode and --replay are not built yet\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "navd: " << e.what() << "\n";
    return 1;
  }
}
