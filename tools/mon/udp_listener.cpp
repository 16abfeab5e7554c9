#include "tools/mon/udp_listener.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "config/udp_output.h"

namespace navd::mon {
namespace {

[[noreturn]] void fail(const std::string& address, const char* what) {
  throw std::runtime_error("cannot listen on " + address + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

UdpListener::UdpListener(const std::vector<std::string>& addresses) {
  for (const std::string& text : addresses) {
    const UdpEndpoint e = parse_udp_endpoint(text, true);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(e.port));
    inet_pton(AF_INET, e.host.c_str(), &a.sin_addr);
    const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd < 0) fail(text, "socket");
    fds_.push_back(fd);
    const int on = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
    if (bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) fail(text, "bind");
    if (IN_MULTICAST(ntohl(a.sin_addr.s_addr))) {
      ip_mreq m{};
      m.imr_multiaddr = a.sin_addr;
      m.imr_interface.s_addr = htonl(INADDR_ANY);
      if (setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0) fail(text, "join group");
    }
  }
}

UdpListener::~UdpListener() {
  for (int fd : fds_) close(fd);
}

bool UdpListener::receive(std::string& out, int timeout_ms) {
  std::vector<pollfd> p;
  for (int fd : fds_) p.push_back({fd, POLLIN, 0});
  if (poll(p.data(), p.size(), timeout_ms) <= 0) return false;
  for (const pollfd& q : p) {
    if (!(q.revents & POLLIN)) continue;
    char buf[65536];
    const ssize_t n = recv(q.fd, buf, sizeof buf, 0);
    if (n < 0) return false;
    out.assign(buf, static_cast<std::size_t>(n));
    return true;
  }
  return false;
}

int UdpListener::port(std::size_t i) const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  getsockname(fds_.at(i), reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

}  // namespace navd::mon
