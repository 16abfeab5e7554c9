#include "daemon/notify.h"

#include <systemd/sd-daemon.h>

#include <cstdio>
#include <cstdlib>

namespace navd::daemon {

Notifier::Notifier() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  enabled_ = socket != nullptr && *socket != '\0';
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_ns_ = static_cast<std::int64_t>(usec) * 1000;
}

bool Notifier::send(const char* state) const { return enabled_ && sd_notify(0, state) > 0; }

bool Notifier::ready() const { return send("READY=1"); }
bool Notifier::watchdog() const { return send("WATCHDOG=1"); }
bool Notifier::stopping() const { return send("STOPPING=1"); }

bool Notifier::status(const char* text) const {
  char line[208];
  std::snprintf(line, sizeof line, "STATUS=%.200s", text);
  return send(line);
}

bool Notifier::status(NavStatus mode, const char* detail) const {
  char text[200];
  std::snprintf(text, sizeof text, "navigation %s%s%s", nav_status_name(mode), *detail ? "; " : "",
                detail);
  return status(text);
}

}  // namespace navd::daemon
