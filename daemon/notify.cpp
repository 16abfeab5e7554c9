#include "daemon/notify.h"

#include <sys/socket.h>
#include <sys/un.h>
#include <systemd/sd-daemon.h>
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace navd::daemon {

namespace {

// A datagram socket connected to NOTIFY_SOCKET: a path, or an abstract
// address written with a leading '@' (sd_notify(3)). -1 when it cannot be.
int connect_notify_socket(const char* path) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  const std::size_t n = std::strlen(path);
  if (n < 2 || n >= sizeof a.sun_path || (path[0] != '/' && path[0] != '@')) return -1;
  std::memcpy(a.sun_path, path, n);
  if (path[0] == '@') a.sun_path[0] = '\0';
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + n);
  if (connect(fd, reinterpret_cast<const sockaddr*>(&a), len) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

Notifier::Notifier() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  enabled_ = socket != nullptr && *socket != '\0';
  if (enabled_) fd_ = connect_notify_socket(socket);
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_ns_ = static_cast<std::int64_t>(usec) * 1000;
}

Notifier::~Notifier() {
  if (fd_ >= 0) close(fd_);
}

bool Notifier::send(const char* state) const {
  return fd_ >= 0 && ::send(fd_, state, std::strlen(state), MSG_DONTWAIT | MSG_NOSIGNAL) >= 0;
}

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
