// navd's log: one line per message on stderr, prefixed "<N>" with its syslog
// priority (sd-daemon(3)), which journald reads as the line's priority when
// navd runs under systemd. Set-up and the driver threads log; the filter
// thread never does (it must not allocate or block).
#pragma once

#include <string>

namespace navd::daemon {

enum class Priority { Error = 3, Warning = 4, Notice = 5, Info = 6, Debug = 7 };

void log(Priority p, const std::string& message);

}  // namespace navd::daemon
