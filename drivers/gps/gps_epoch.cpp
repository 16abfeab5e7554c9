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
    case GpsFix::TimeOnly: return 1;
    case GpsFix::Manual: return 2;
    case GpsFix::Unverified: return 3;
    case GpsFix::DeadReckoning: return 4;
    case GpsFix::Simulator: return 5;
    case GpsFix::Single: return 6;
    case GpsFix::Differential: return 7;
    case GpsFix::RtkFloat: return 8;
    case GpsFix::RtkFixed: return 9;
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
    case GpsFix::DeadReckoning: return "dead_reckoning";
    case GpsFix::Manual: return "manual";
    case GpsFix::Simulator: return "simulator";
    case GpsFix::TimeOnly: return "time_only";
    case GpsFix::Unverified: return "unverified";
  }
  return "?";
}

Eigen::Vector3d GpsEpoch::v_n_mps() const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (v_ne_mps) v.head<2>() = *v_ne_mps;
  if (v_d_mps) v.z() = *v_d_mps;
  return v;
}

void GpsEpoch::set_velocity_ne(const Eigen::Vector2d& v_ne) {
  v_ne_mps = v_ne;
  speed_mps = v_ne.norm();
}

void GpsEpoch::set_velocity_n(const Eigen::Vector3d& v_n) {
  set_velocity_ne(v_n.head<2>());
  v_d_mps = v_n.z();
}

}  // namespace navd::drv::gps
