#include "tools/replay/can_output.h"

#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace navd::replay {

std::optional<can_frame> to_can_frame(const drv::CanFrame& f) {
  if ((f.can_id & CAN_ERR_FLAG) || f.length > CAN_MAX_DLEN) return std::nullopt;
  can_frame out{};
  out.can_id = f.can_id;
  out.can_dlc = f.length;
  std::memcpy(out.data, f.data, f.length);
  return out;
}

CanOutput::CanOutput(const std::string& interface) : interface_(interface) {
  const std::string where = "CAN interface " + interface;
  if (interface.empty() || interface.size() >= IFNAMSIZ)
    throw std::runtime_error(where + ": not a valid interface name");
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0)
    throw std::runtime_error(where + ": socket(PF_CAN, SOCK_RAW, CAN_RAW): " + std::strerror(errno));
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  const char* failed = nullptr;
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) failed = "SIOCGIFINDEX";
  else if (addr.can_ifindex = ifr.ifr_ifindex;
           ::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0)
    failed = "bind";
  if (failed) {
    const int err = errno;
    ::close(fd_);
    throw std::runtime_error(where + ": " + failed + ": " + std::strerror(err));
  }
}

CanOutput::~CanOutput() { ::close(fd_); }

bool CanOutput::play(const drv::RawRecord& r) {
  const auto f = drv::as_can(r);
  if (!f) return false;
  const auto frame = to_can_frame(*f);
  if (!frame) {
    ++not_sent_;
    return true;
  }
  if (::write(fd_, &*frame, sizeof *frame) == static_cast<ssize_t>(sizeof *frame)) ++frames_;
  else ++dropped_;
  return true;
}

void CanOutput::visit_counters(const drv::CounterVisitor& v) const {
  v("frames", frames_);
  v("not_sent", not_sent_);
  v("dropped", dropped_);
}

}  // namespace navd::replay
