// navd's UDP output: the NAV, STATUS and NMEA streams (docs/status.md) sent
// to their configured IPv4 destinations, unicast, broadcast or multicast.
// One socket, opened at start-up, send only: navd never reads from the
// network. A send never blocks the caller: the socket is non-blocking, and a
// datagram the kernel does not take at once (would block, or any error) is
// counted and dropped, never retried, so a stalled network costs the filter
// thread nothing but the counter.
#pragma once

#include <netinet/in.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "config/udp_output.h"

namespace navd::daemon {

enum class UdpStream : int { Nav, Status, Nmea };
constexpr int kUdpStreamCount = 3;

struct UdpCounters {
  std::int64_t sent = 0;         // datagrams the kernel took (one per destination)
  std::int64_t would_block = 0;  // EAGAIN, EWOULDBLOCK or ENOBUFS: the socket buffer was full
  std::int64_t failed = 0;       // any other error (unreachable, too large, refused)
  int last_errno = 0;            // of the last would-block or failure, for the log
};

class UdpPublisher {
 public:
  /// Opens the socket with the multicast TTL, loop and interface of `c` and
  /// takes its destinations and rates. Throws std::runtime_error naming the
  /// setting that the system refused, std::invalid_argument for a bad
  /// destination.
  explicit UdpPublisher(const UdpOutputConfig& c);
  ~UdpPublisher();
  UdpPublisher(const UdpPublisher&) = delete;
  UdpPublisher& operator=(const UdpPublisher&) = delete;

  /// The destinations and rates of `c`, resolved: what take_streams()
  /// installs. Allocates; throws std::invalid_argument for a bad destination
  /// or rate.
  struct Targets {
    std::vector<sockaddr_in> to;
    std::int64_t period_ns = 0;
  };
  using StreamTargets = std::array<Targets, kUdpStreamCount>;
  static StreamTargets resolve(const UdpOutputConfig& c);

  /// Installs new destinations and rates (SIGHUP), swapping them with `t`,
  /// which then holds the old ones (to be freed by the caller's thread):
  /// does not allocate, so the filter thread can call it between ticks. A
  /// stream whose rate changed is due at once. The multicast settings stay
  /// the socket's from start-up.
  void take_streams(StreamTargets& t);
  /// resolve() and take_streams() in one; allocates.
  void set_streams(const UdpOutputConfig& c);

  /// Whether stream s is due at monotonic time t_ns by its rate; when it is,
  /// the next one is due at the next multiple of its period after t_ns.
  bool due(UdpStream s, std::int64_t t_ns);

  /// Sends one datagram to every destination of stream s; returns how many
  /// took it. Never blocks, never throws, does not allocate.
  int send(UdpStream s, const char* data, std::size_t n);

  const UdpCounters& counters(UdpStream s) const { return streams_[index(s)].counters; }
  std::size_t destination_count(UdpStream s) const { return streams_[index(s)].to.size(); }
  int fd() const { return fd_; }

 private:
  struct Stream {
    std::vector<sockaddr_in> to;
    std::int64_t period_ns = 0;
    std::int64_t next_ns = INT64_MIN;
    UdpCounters counters;
  };
  static int index(UdpStream s) { return static_cast<int>(s); }

  int fd_ = -1;
  std::array<Stream, kUdpStreamCount> streams_{};
};

/// The sockaddr of "a.b.c.d:port"; throws std::invalid_argument.
sockaddr_in udp_address(const std::string& destination);

}  // namespace navd::daemon
