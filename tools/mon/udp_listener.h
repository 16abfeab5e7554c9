// The receiving side of navd's UDP streams, for `navtool mon` and tests:
// datagram sockets bound to IPv4 addresses and ports (joining the group when
// the address is multicast), read with poll and a timeout.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace navd::mon {

class UdpListener {
 public:
  /// Binds one socket per "a.b.c.d:port" (port 0: any free port). Throws
  /// std::runtime_error naming the address that could not be bound.
  explicit UdpListener(const std::vector<std::string>& addresses);
  ~UdpListener();
  UdpListener(const UdpListener&) = delete;
  UdpListener& operator=(const UdpListener&) = delete;

  /// Waits at most timeout_ms for a datagram on any socket; its bytes into
  /// `out`. False on timeout.
  bool receive(std::string& out, int timeout_ms);

  /// The port socket i is bound to.
  int port(std::size_t i) const;

 private:
  std::vector<int> fds_;
};

}  // namespace navd::mon
