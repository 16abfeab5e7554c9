#include "tools/replay/pty_link.h"

#include <fcntl.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace navd::replay {

PtyLink::PtyLink(const std::string& symlink) {
  termios raw{};
  cfmakeraw(&raw);
  char name[256];
  if (openpty(&master_, &slave_, name, &raw, nullptr) != 0)
    throw std::runtime_error(std::string("openpty: ") + std::strerror(errno));
  slave_path_ = name;
  fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
  if (symlink.empty()) return;
  // Replaced atomically, so a navd polling the path never sees it missing.
  const std::string tmp = symlink + ".new";
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  std::filesystem::create_symlink(slave_path_, tmp, ec);
  if (!ec) std::filesystem::rename(tmp, symlink, ec);
  if (ec) {
    ::close(master_);
    ::close(slave_);
    throw std::runtime_error("symlink " + symlink + " -> " + slave_path_ + ": " + ec.message());
  }
  symlink_ = symlink;
}

std::size_t PtyLink::unread() const {
  int n = 0;
  return ioctl(slave_, FIONREAD, &n) == 0 && n > 0 ? static_cast<std::size_t>(n) : 0;
}

PtyLink::~PtyLink() {
  if (!symlink_.empty()) {
    std::error_code ec;
    std::filesystem::remove(symlink_, ec);
  }
  ::close(master_);
  ::close(slave_);
}

}  // namespace navd::replay
