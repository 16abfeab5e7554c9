#include "config/udp_output.h"

#include <arpa/inet.h>

#include <cctype>
#include <stdexcept>

namespace navd {

bool is_nmea_talker(const std::string& t) {
  return t.size() == 2 && std::isupper(static_cast<unsigned char>(t[0])) &&
         std::isupper(static_cast<unsigned char>(t[1]));
}

UdpEndpoint parse_udp_endpoint(const std::string& text, bool allow_any_port) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos)
    throw std::invalid_argument("\"" + text + "\" is not ADDRESS:PORT");
  UdpEndpoint e{text.substr(0, colon), 0};
  in_addr a{};
  if (inet_pton(AF_INET, e.host.c_str(), &a) != 1)
    throw std::invalid_argument("\"" + e.host + "\" is not an IPv4 address (a.b.c.d)");
  const std::string port = text.substr(colon + 1);
  std::size_t used = 0;
  int p = 0;
  try {
    p = std::stoi(port, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const int lowest = allow_any_port ? 0 : 1;
  if (port.empty() || used != port.size() || p < lowest || p > 65535)
    throw std::invalid_argument("port \"" + port + "\" is not between " + std::to_string(lowest) +
                                " and 65535");
  e.port = p;
  return e;
}

}  // namespace navd
