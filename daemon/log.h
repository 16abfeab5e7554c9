// navd's log: one line per message on stderr, prefixed "<N>" with its syslog
// priority (sd-daemon(3)), which journald reads as the line's priority when
// navd runs under systemd. Set-up and the driver threads log; the filter
// thread never does (it must not allocate or block). Messages below the
// level ([log] level, changed live by SIGHUP) are not written.
#pragma once

#include <string>

#include "config/daemon_config.h"

namespace navd::daemon {

enum class Priority { Error = 3, Warning = 4, Notice = 5, Info = 6, Debug = 7 };

void log(Priority p, const std::string& message);
/// Thread-safe; takes effect for the next message.
void set_log_level(LogLevel level);

}  // namespace navd::daemon
