// navd live: a driver thread per configured sensor pushing into the sensor
// queues, the filter thread ticking the FilterLoop at a fixed rate (the IMU's
// rate) on a timerfd and publishing NAV, NMEA and STATUS over UDP, systemd
// notification (READY once the threads run, WATCHDOG from the filter
// thread's loop, STOPPING), and SIGTERM / SIGINT for a clean stop: the
// threads are joined and a last STATUS is sent (docs/daemon.md).
#pragma once

#include <string>

#include "config/config_loader.h"

namespace navd::daemon {

/// Runs until SIGTERM or SIGINT; returns the exit code (0). Throws for a
/// config the Navigator rejects or a calibration that cannot be read.
int run_live(const NavdConfig& cfg, const std::string& config_path);

}  // namespace navd::daemon
