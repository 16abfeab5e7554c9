#include "config/output_checks.h"

#include <arpa/inet.h>

#include <stdexcept>

namespace navd::config_detail {
namespace {

void check_stream(const UdpStreamConfig& s, const std::string& section, const std::string& file,
                  const std::function<int(const std::string&)>& line_of) {
  const std::string key = section + ".destinations";
  for (const std::string& d : s.destinations) {
    try {
      parse_udp_endpoint(d);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(file, line_of(key), key, e.what());
    }
  }
}

}  // namespace

void finish_outputs(const NavdConfig& c, const std::string& file,
                    const std::function<int(const std::string&)>& line_of) {
  const UdpOutputConfig& u = c.output.udp;
  check_stream(u.nav, "output.udp.nav", file, line_of);
  check_stream(u.status, "output.udp.status", file, line_of);
  check_stream(u.nmea, "output.udp.nmea", file, line_of);
  const std::string& t = u.nmea_talker;
  if (!is_nmea_talker(t))
    throw ConfigError(file, line_of("output.udp.nmea_talker"), "output.udp.nmea_talker",
                      "\"" + t + "\" is not two upper-case letters");
  in_addr a{};
  if (!u.multicast_interface.empty() && inet_pton(AF_INET, u.multicast_interface.c_str(), &a) != 1)
    throw ConfigError(file, line_of("output.udp.multicast_interface"),
                      "output.udp.multicast_interface",
                      "\"" + u.multicast_interface + "\" is not an IPv4 address (a.b.c.d)");
  // An inflation below 1 would make the warm start more certain than the
  // run that saved it.
  if (!(c.daemon.state.covariance_inflation >= 1.0))
    throw ConfigError(file, line_of("state.covariance_inflation"), "state.covariance_inflation",
                      "must be >= 1, got " + std::to_string(c.daemon.state.covariance_inflation));
}

}  // namespace navd::config_detail
