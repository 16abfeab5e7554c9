// What navd publishes over UDP, from [output.udp] (docs/config.md,
// docs/status.md): per stream (NAV JSON, STATUS JSON, NMEA) its destinations
// and rate, and the multicast settings they share. IPv4 only.
#pragma once

#include <string>
#include <vector>

namespace navd {

/// An IPv4 destination. Ports: NMEA 0183 on 10110 (its IANA port, OpenCPN's
/// default), navd's JSON datagrams on 10111.
struct UdpEndpoint {
  std::string host;  // dotted quad: unicast, broadcast or multicast (224.0.0.0/4)
  int port = 0;
};

/// Parses "a.b.c.d:port" (port 1..65535; 0 too with allow_any_port, for a
/// listener that takes any free port); throws std::invalid_argument saying why.
UdpEndpoint parse_udp_endpoint(const std::string& text, bool allow_any_port = false);

/// Whether `talker` is an NMEA talker id: two upper-case letters (GN, GP, IN, ...).
bool is_nmea_talker(const std::string& talker);

struct UdpStreamConfig {
  std::vector<std::string> destinations;  // "a.b.c.d:port"; empty: the stream is off
  double rate_hz = 1.0;
};

constexpr int kNmeaUdpPort = 10110;
constexpr int kJsonUdpPort = 10111;

struct UdpOutputConfig {
  UdpStreamConfig nav{{"127.0.0.1:10111"}, 10.0};
  UdpStreamConfig status{{"127.0.0.1:10111"}, 1.0};
  UdpStreamConfig nmea{{"127.0.0.1:10110"}, 1.0};
  int multicast_ttl = 1;        // hops; 1 keeps multicast on the local network
  bool multicast_loop = true;   // multicast also delivered to this host's listeners
  std::string multicast_interface;  // IPv4 address of the sending interface; empty: the route's
  std::string device = "navd";  // the datagrams' "device"
  std::string nmea_talker = "GN";
};

}  // namespace navd
