#include "daemon/udp_publisher.h"

#include <arpa/inet.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/time.h"

namespace navd::daemon {
namespace {

void set_option(int fd, int level, int name, const void* value, socklen_t size, const char* what) {
  if (setsockopt(fd, level, name, value, size) != 0)
    throw std::runtime_error(std::string("UDP output: cannot set ") + what + ": " +
                             std::strerror(errno));
}

}  // namespace

sockaddr_in udp_address(const std::string& destination) {
  const UdpEndpoint e = parse_udp_endpoint(destination);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(e.port));
  inet_pton(AF_INET, e.host.c_str(), &a.sin_addr);
  return a;
}

UdpPublisher::UdpPublisher(const UdpOutputConfig& c) {
  set_streams(c);
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("UDP output: socket: ") + std::strerror(errno));
  try {
    const int ttl = c.multicast_ttl;
    set_option(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl, "multicast_ttl");
    const unsigned char loop = c.multicast_loop ? 1 : 0;
    set_option(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop, "multicast_loop");
    if (!c.multicast_interface.empty()) {
      in_addr itf{};
      if (inet_pton(AF_INET, c.multicast_interface.c_str(), &itf) != 1)
        throw std::invalid_argument("UDP output: multicast_interface \"" + c.multicast_interface +
                                    "\" is not an IPv4 address");
      set_option(fd_, IPPROTO_IP, IP_MULTICAST_IF, &itf, sizeof itf, "multicast_interface");
    }
    // A destination may be a broadcast address, which the kernel refuses
    // (EACCES) unless the socket says it means it.
    const int on = 1;
    set_option(fd_, SOL_SOCKET, SO_BROADCAST, &on, sizeof on, "SO_BROADCAST");
  } catch (...) {
    close(fd_);
    throw;
  }
}

UdpPublisher::~UdpPublisher() {
  if (fd_ >= 0) close(fd_);
}

UdpPublisher::StreamTargets UdpPublisher::resolve(const UdpOutputConfig& c) {
  const UdpStreamConfig* cfg[kUdpStreamCount] = {&c.nav, &c.status, &c.nmea};
  StreamTargets t;
  for (int i = 0; i < kUdpStreamCount; ++i) {
    if (!(cfg[i]->rate_hz > 0.0))
      throw std::invalid_argument("UDP output: rate_hz must be > 0");
    for (const std::string& d : cfg[i]->destinations) t[i].to.push_back(udp_address(d));
    t[i].period_ns = s_to_ns(1.0 / cfg[i]->rate_hz);
  }
  return t;
}

void UdpPublisher::take_streams(StreamTargets& t) {
  for (int i = 0; i < kUdpStreamCount; ++i) {
    Stream& s = streams_[i];
    s.to.swap(t[i].to);
    if (t[i].period_ns != s.period_ns) s.next_ns = INT64_MIN;
    std::swap(s.period_ns, t[i].period_ns);
  }
}

void UdpPublisher::set_streams(const UdpOutputConfig& c) {
  StreamTargets t = resolve(c);
  take_streams(t);
}

bool UdpPublisher::due(UdpStream stream, std::int64_t t_ns) {
  Stream& s = streams_[index(stream)];
  if (s.to.empty() || t_ns < s.next_ns) return false;
  s.next_ns = (t_ns / s.period_ns + 1) * s.period_ns;
  return true;
}

int UdpPublisher::send(UdpStream stream, const char* data, std::size_t n) {
  Stream& s = streams_[index(stream)];
  int took = 0;
  for (const sockaddr_in& a : s.to) {
    const ssize_t w = sendto(fd_, data, n, MSG_DONTWAIT | MSG_NOSIGNAL,
                             reinterpret_cast<const sockaddr*>(&a), sizeof a);
    if (w >= 0) {
      ++s.counters.sent;
      ++took;
      continue;
    }
    s.counters.last_errno = errno;
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)
      ++s.counters.would_block;
    else
      ++s.counters.failed;
  }
  return took;
}

}  // namespace navd::daemon
