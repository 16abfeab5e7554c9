#include "drivers/gps/gps_config.h"

#include <stdexcept>
#include <string>

namespace navd::drv::gps {
namespace {
void require(bool ok, const char* key, const std::string& why) {
  if (!ok) throw std::invalid_argument(std::string("gps.") + key + ": " + why);
}
}  // namespace

void validate(const GpsDecoderConfig& c) {
  require(c.leap_seconds >= 0 && c.leap_seconds <= 100, "leap_seconds",
          "must be in 0..100 (18 since 2017)");
  require(c.latency_s >= 0.0 && c.latency_s < 2.0, "latency_s", "must be in [0, 2) s");
  require(c.clock_window >= 1 && c.clock_window <= 256, "clock_window", "must be in 1..256");
  require(c.default_sigma_h_m > 0.0, "default_sigma_h_m", "must be > 0");
  require(c.default_sigma_up_m > 0.0, "default_sigma_up_m", "must be > 0");
  require(c.default_sigma_v_mps > 0.0, "default_sigma_v_mps", "must be > 0");
  require(c.gps_stream != c.pps_stream, "pps_stream", "must differ from gps_stream");
  require(!c.hunt_bauds.empty(), "hunt_bauds", "must list at least one baud rate");
  for (int b : c.hunt_bauds) require(b > 0, "hunt_bauds", "baud rates must be > 0");
  require(c.rate_hz > 0.0 && c.rate_hz <= 100.0, "rate_hz", "must be in (0, 100] Hz");
  require(c.ubx_port >= 0 && c.ubx_port <= 4, "ubx_port", "must be a u-blox port id 0..4");
  require(!c.novatel_port.empty(), "novatel_port", "must name a port such as COM1");
}

}  // namespace navd::drv::gps
