#include "drivers/transport/can_socket.h"

#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "drivers/transport/clock.h"

namespace navd::drv {
namespace {

// The error classes worth seeing: a bus error flood (CAN_ERR_BUSERROR) is
// left out on purpose.
constexpr can_err_mask_t kErrorMask = CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_PROT |
                                      CAN_ERR_TRX | CAN_ERR_ACK | CAN_ERR_BUSOFF |
                                      CAN_ERR_RESTARTED;

}  // namespace

CanSocket::CanSocket(const CanConfig& cfg, RecordSink& sink)
    : cfg_(cfg),
      health_(cfg.stale_after_ns),
      reconnector_(cfg.reconnect, health_),
      receiver_(cfg.stream, sink, health_) {
  if (cfg.interface.empty() || cfg.interface.size() >= IFNAMSIZ)
    throw std::invalid_argument("CAN interface '" + cfg.interface + "': the name must be 1 .. " +
                                std::to_string(IFNAMSIZ - 1) + " characters");
}

CanSocket::~CanSocket() { close(); }

void CanSocket::open() {
  close();
  if (!try_open()) throw std::runtime_error(last_error_);
  wanted_open_ = true;
}

void CanSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  wanted_open_ = false;
  reconnector_.clear();
}

bool CanSocket::try_open() {
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    last_error_ = "CAN interface " + cfg_.interface +
                  ": socket(PF_CAN, SOCK_RAW, CAN_RAW): " + std::strerror(errno);
    return false;
  }
  if (setup()) return true;
  ::close(fd_);
  fd_ = -1;
  return false;
}

bool CanSocket::setup() {
  const std::string where = "CAN interface " + cfg_.interface + ": ";
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, cfg_.interface.c_str(), cfg_.interface.size() + 1);
  if (ioctl(fd_, SIOCGIFINDEX, &ifr) != 0) {
    last_error_ = where + "SIOCGIFINDEX: " + std::strerror(errno);
    return false;
  }
  std::vector<can_filter> filters;
  for (const CanFilter& f : cfg_.filters) filters.push_back(can_filter{f.id, f.mask});
  const can_err_mask_t err_mask = cfg_.error_frames ? kErrorMask : 0;
  if ((!filters.empty() &&
       setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                  static_cast<socklen_t>(filters.size() * sizeof(can_filter))) != 0) ||
      setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) != 0) {
    last_error_ = where + "setsockopt (filters): " + std::strerror(errno);
    return false;
  }
  const int on = 1;
  kernel_timestamps_ = setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) == 0;
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    last_error_ = where + "bind: " + std::strerror(errno);
    return false;
  }
  return true;
}

IoStatus CanSocket::lose(const std::string& why) {
  last_error_ = "CAN interface " + cfg_.interface + ": " + why;
  ::close(fd_);
  fd_ = -1;
  reconnector_.lost(monotonic_ns());
  return IoStatus::Disconnected;
}

IoStatus CanSocket::poll(std::int64_t timeout_ns) {
  if (!wanted_open_) return IoStatus::Closed;
  const std::int64_t deadline = monotonic_ns() + timeout_ns;
  if (!reconnector_.ensure_up(timeout_ns, [this] { return try_open(); })) return IoStatus::Down;
  const std::int64_t left = deadline - monotonic_ns();
  pollfd p{fd_, POLLIN, 0};
  const timespec ts = ns_to_timespec(left > 0 ? left : 0);
  const int rc = ppoll(&p, 1, &ts, nullptr);
  if (rc < 0 && errno != EINTR) return lose(std::string("poll: ") + std::strerror(errno));
  if (rc <= 0) return IoStatus::Timeout;

  can_frame frame{};
  iovec iov{&frame, sizeof frame};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = recvmsg(fd_, &msg, 0);
  std::int64_t t_ns = monotonic_ns();
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return IoStatus::Timeout;
    return lose(std::string("read: ") + std::strerror(errno));
  }
  if (static_cast<std::size_t>(n) != sizeof frame) {  // not a classic frame: counted, skipped
    health_.bad_reply();
    return IoStatus::Timeout;
  }
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec stamp{};
      std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
      t_ns = timespec_to_ns(stamp) - realtime_minus_monotonic_ns();
    }
  }
  if (receiver_.receive(frame, t_ns) == CanFrameStatus::BusOff) return lose("bus-off");
  if (classify_can_frame(frame.can_id) == CanFrameStatus::Data) reconnector_.delivered();
  return IoStatus::Ok;
}

void CanSocket::visit_counters(const CounterVisitor& v) const {
  health_.visit_counters(v);
  receiver_.visit_counters(v);
}

}  // namespace navd::drv
