// u-blox UBX navigation messages (u-blox 8 / M8 Receiver Description,
// UBX-13003221, sections 32.17.14 NAV-PVT, 32.17.30 NAV-SOL, 32.17.15
// NAV-POSLLH, 32.17.26 NAV-TIMEGPS, 32.17.29 NAV-TIMEUTC; 32.9.1 HNR-PVT).
// Input: a whole packet as the lexer found it (B5 62 .. ck_b,
// checksum verified). Units converted to SI: rad, m, m/s, ns.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>

#include "core/samples.h"

namespace navd::drv::gps {

constexpr std::uint8_t kUbxClassNav = 0x01;
constexpr std::uint8_t kUbxNavPosllh = 0x02, kUbxNavSol = 0x06, kUbxNavPvt = 0x07;
constexpr std::uint8_t kUbxNavTimegps = 0x20, kUbxNavTimeutc = 0x21;
constexpr std::uint8_t kUbxClassHnr = 0x28, kUbxHnrPvt = 0x00;
constexpr std::size_t kUbxNavPvtLen = 92, kUbxNavSolLen = 52, kUbxNavPosllhLen = 28;
constexpr std::size_t kUbxNavTimegpsLen = 16, kUbxNavTimeutcLen = 20, kUbxHnrPvtLen = 72;

/// The u-blox fix of fixType/gpsFix and the flags byte (gnssFixOK, diffSoln,
/// carrSoln): 0 None, 1 DeadReckoning, 5 TimeOnly; 2-D, 3-D and GNSS + DR
/// without gnssFixOK are Unverified.
GpsFix ubx_fix(std::uint8_t fix_type, std::uint8_t flags, bool has_carr_soln);

/// A UTC date and time as u-blox gives it beside iTOW (NAV-PVT, HNR-PVT, NAV-TIMEUTC).
struct UbxUtc {
  int year = 0, month = 0, day = 0, hour = 0, min = 0, sec = 0;
  std::int32_t nano = 0;  // fraction of the second (ns), may be negative
  bool valid_date = false, valid_time = false;
  bool fully_resolved = false;  // the leap seconds are known: iTOW - UTC is GPS - UTC
};

struct UbxNavPvt {
  std::uint32_t itow_ms = 0;
  UbxUtc utc;
  std::uint32_t t_acc_ns = 0;
  GpsFix fix = GpsFix::None;
  int num_sv = 0;
  double lat_rad = 0.0, lon_rad = 0.0, h_m = 0.0, h_msl_m = 0.0;
  double h_acc_m = 0.0, v_acc_m = 0.0;  // horizontal and vertical accuracy estimates
  Eigen::Vector3d v_n_mps = Eigen::Vector3d::Zero();
  double s_acc_mps = 0.0;  // speed accuracy estimate
  double pdop = 0.0;
};

struct UbxNavSol {
  std::uint32_t itow_ms = 0;
  std::int32_t ftow_ns = 0;  // fraction: time of validity = iTOW * 1e-3 + fTOW * 1e-9
  int week = 0;
  bool week_valid = false, tow_valid = false;
  GpsFix fix = GpsFix::None;
  Eigen::Vector3d r_e_m = Eigen::Vector3d::Zero(), v_e_mps = Eigen::Vector3d::Zero();
  double p_acc_m = 0.0, s_acc_mps = 0.0, pdop = 0.0;
  int num_sv = 0;
};

struct UbxNavPosllh {
  std::uint32_t itow_ms = 0;
  double lat_rad = 0.0, lon_rad = 0.0, h_m = 0.0, h_msl_m = 0.0;
  double h_acc_m = 0.0, v_acc_m = 0.0;
};

/// The high-rate fix of u-blox ADR/UDR receivers: no NED velocity, only the
/// ground speed and the heading of motion.
struct UbxHnrPvt {
  std::uint32_t itow_ms = 0;
  UbxUtc utc;
  GpsFix fix = GpsFix::None;
  double lat_rad = 0.0, lon_rad = 0.0, h_m = 0.0, h_msl_m = 0.0;
  double ground_speed_mps = 0.0, head_mot_rad = 0.0;
  double h_acc_m = 0.0, v_acc_m = 0.0, s_acc_mps = 0.0;
};

struct UbxNavTimegps {
  std::uint32_t itow_ms = 0;
  std::int32_t ftow_ns = 0;
  int week = 0, leap_s = 0;
  bool tow_valid = false, week_valid = false, leap_valid = false;
};

struct UbxNavTimeutc {
  std::uint32_t itow_ms = 0;
  UbxUtc utc;  // valid_date/valid_time: validTOW and validWKN; fully_resolved: validUTC
};

/// Each: false when the packet is not that message or its length is wrong.
bool parse_nav_pvt(const std::uint8_t* packet, std::size_t size, UbxNavPvt& out);
bool parse_nav_sol(const std::uint8_t* packet, std::size_t size, UbxNavSol& out);
bool parse_nav_posllh(const std::uint8_t* packet, std::size_t size, UbxNavPosllh& out);
bool parse_hnr_pvt(const std::uint8_t* packet, std::size_t size, UbxHnrPvt& out);
bool parse_nav_timegps(const std::uint8_t* packet, std::size_t size, UbxNavTimegps& out);
bool parse_nav_timeutc(const std::uint8_t* packet, std::size_t size, UbxNavTimeutc& out);

}  // namespace navd::drv::gps
