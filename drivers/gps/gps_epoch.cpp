#include "drivers/gps/gps_epoch.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace navd::drv::gps {

const char* protocol_name(GpsProtocol p) {
  switch (p) {
    case GpsProtocol::Auto: return "auto";
    case GpsProtocol::Nmea: return "nmea";
    case GpsProtocol::Ubx: return "ubx";
    case GpsProtocol::Novatel: return "novatel";
  }
  return "?";
}

GpsProtocol parse_protocol(const char* name) {
  for (GpsProtocol p : {GpsProtocol::Auto, GpsProtocol::Nmea, GpsProtocol::Ubx,
                        GpsProtocol::Novatel}) {
    if (std::strcmp(name, protocol_name(p)) == 0) return p;
  }
  throw std::invalid_argument(std::string("unknown GPS protocol '") + name +
                              "' (expected auto, nmea, ubx or novatel)");
}

int fix_rank(GpsFix f) {
  switch (f) {
    case GpsFix::None: return 0;
    case GpsFix::Single: return 1;
    case GpsFix::Differential: return 2;
    case GpsFix::RtkFloat: return 3;
    case GpsFix::RtkFixed: return 4;
  }
  return 0;
}

const char* fix_name(GpsFix f) {
  switch (f) {
    case GpsFix::None: return "none";
    case GpsFix::Single: return "single";
    case GpsFix::Differential: return "differential";
    case GpsFix::RtkFixed: return "rtk_fixed";
    case GpsFix::RtkFloat: return "rtk_float";
  }
  return "?";
}

Eigen::Vector3d GpsEpoch::v_n_mps() const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (v_ne_mps) v.head<2>() = *v_ne_mps;
  if (v_d_mps) v.z() = *v_d_mps;
  return v;
}

}  // namespace navd::drv::gps
