#include "drivers/gps/ubx_parse.h"

#include <cmath>

#include "drivers/byte_order.h"

namespace navd::drv::gps {
namespace {

constexpr double kDeg7ToRad = 1e-7 * M_PI / 180.0;

// The payload of message (cls, id) with exactly `len` bytes, else nullptr.
const std::uint8_t* payload(const std::uint8_t* packet, std::size_t size, std::uint8_t id,
                            std::size_t len, std::uint8_t cls = kUbxClassNav) {
  if (size != len + 8 || packet[2] != cls || packet[3] != id) return nullptr;
  return packet + 6;
}

double mm(const std::uint8_t* p) { return 1e-3 * get_le<std::int32_t>(p); }
double umm(const std::uint8_t* p) { return 1e-3 * get_le<std::uint32_t>(p); }
double deg7(const std::uint8_t* p) { return kDeg7ToRad * get_le<std::int32_t>(p); }

// year U2, month, day, hour, min, sec U1 at p; the validity flags are the caller's.
void utc_fields(const std::uint8_t* p, UbxUtc& u) {
  u.year = get_le<std::uint16_t>(p);
  u.month = p[2];
  u.day = p[3];
  u.hour = p[4];
  u.min = p[5];
  u.sec = p[6];
}

// NAV-PVT's and HNR-PVT's valid byte: validDate, validTime, fullyResolved.
void utc_valid(std::uint8_t valid, UbxUtc& u) {
  u.valid_date = valid & 0x01;
  u.valid_time = valid & 0x02;
  u.fully_resolved = valid & 0x04;
}

}  // namespace

GpsFix ubx_fix(std::uint8_t fix_type, std::uint8_t flags, bool has_carr_soln) {
  switch (fix_type) {
    case 0: return GpsFix::None;
    case 1: return GpsFix::DeadReckoning;
    case 5: return GpsFix::TimeOnly;
    case 2: case 3: case 4: break;  // 2-D, 3-D, GNSS + dead reckoning
    default: return GpsFix::None;
  }
  // Outside the receiver's DOP and accuracy masks: a position, but not one it vouches for.
  if (!(flags & 0x01)) return GpsFix::Unverified;
  if (has_carr_soln) {
    const int carr = (flags >> 6) & 0x03;
    if (carr == 2) return GpsFix::RtkFixed;
    if (carr == 1) return GpsFix::RtkFloat;
  }
  return (flags & 0x02) ? GpsFix::Differential : GpsFix::Single;
}

bool parse_nav_pvt(const std::uint8_t* packet, std::size_t size, UbxNavPvt& o) {
  const std::uint8_t* p = payload(packet, size, kUbxNavPvt, kUbxNavPvtLen);
  if (!p) return false;
  o.itow_ms = get_le<std::uint32_t>(p);
  utc_fields(p + 4, o.utc);
  utc_valid(p[11], o.utc);
  o.t_acc_ns = get_le<std::uint32_t>(p + 12);
  o.utc.nano = get_le<std::int32_t>(p + 16);
  o.fix = ubx_fix(p[20], p[21], true);
  o.num_sv = p[23];
  o.lon_rad = deg7(p + 24);
  o.lat_rad = deg7(p + 28);
  o.h_m = mm(p + 32);
  o.h_msl_m = mm(p + 36);
  o.h_acc_m = umm(p + 40);
  o.v_acc_m = umm(p + 44);
  o.v_n_mps = {mm(p + 48), mm(p + 52), mm(p + 56)};
  o.s_acc_mps = umm(p + 68);
  o.pdop = 0.01 * get_le<std::uint16_t>(p + 76);
  return true;
}

bool parse_nav_sol(const std::uint8_t* packet, std::size_t size, UbxNavSol& o) {
  const std::uint8_t* p = payload(packet, size, kUbxNavSol, kUbxNavSolLen);
  if (!p) return false;
  o.itow_ms = get_le<std::uint32_t>(p);
  o.ftow_ns = get_le<std::int32_t>(p + 4);
  o.week = get_le<std::int16_t>(p + 8);
  o.fix = ubx_fix(p[10], p[11], false);
  o.week_valid = p[11] & 0x04;
  o.tow_valid = p[11] & 0x08;
  for (int i = 0; i < 3; ++i) {
    o.r_e_m[i] = 0.01 * get_le<std::int32_t>(p + 12 + 4 * i);
    o.v_e_mps[i] = 0.01 * get_le<std::int32_t>(p + 28 + 4 * i);
  }
  o.p_acc_m = 0.01 * get_le<std::uint32_t>(p + 24);
  o.s_acc_mps = 0.01 * get_le<std::uint32_t>(p + 40);
  o.pdop = 0.01 * get_le<std::uint16_t>(p + 44);
  o.num_sv = p[47];
  return true;
}

bool parse_nav_posllh(const std::uint8_t* packet, std::size_t size, UbxNavPosllh& o) {
  const std::uint8_t* p = payload(packet, size, kUbxNavPosllh, kUbxNavPosllhLen);
  if (!p) return false;
  o.itow_ms = get_le<std::uint32_t>(p);
  o.lon_rad = deg7(p + 4);
  o.lat_rad = deg7(p + 8);
  o.h_m = mm(p + 12);
  o.h_msl_m = mm(p + 16);
  o.h_acc_m = umm(p + 20);
  o.v_acc_m = umm(p + 24);
  return true;
}

bool parse_hnr_pvt(const std::uint8_t* packet, std::size_t size, UbxHnrPvt& o) {
  const std::uint8_t* p = payload(packet, size, kUbxHnrPvt, kUbxHnrPvtLen, kUbxClassHnr);
  if (!p) return false;
  o.itow_ms = get_le<std::uint32_t>(p);
  utc_fields(p + 4, o.utc);
  utc_valid(p[11], o.utc);
  o.utc.nano = get_le<std::int32_t>(p + 12);
  o.fix = ubx_fix(p[16], p[17], false);
  o.lon_rad = deg7(p + 20);
  o.lat_rad = deg7(p + 24);
  o.h_m = mm(p + 28);
  o.h_msl_m = mm(p + 32);
  o.ground_speed_mps = mm(p + 36);
  o.head_mot_rad = 1e-5 * M_PI / 180.0 * get_le<std::int32_t>(p + 44);
  o.h_acc_m = umm(p + 52);
  o.v_acc_m = umm(p + 56);
  o.s_acc_mps = umm(p + 60);
  return true;
}

bool parse_nav_timegps(const std::uint8_t* packet, std::size_t size, UbxNavTimegps& o) {
  const std::uint8_t* p = payload(packet, size, kUbxNavTimegps, kUbxNavTimegpsLen);
  if (!p) return false;
  o.itow_ms = get_le<std::uint32_t>(p);
  o.ftow_ns = get_le<std::int32_t>(p + 4);
  o.week = get_le<std::int16_t>(p + 8);
  o.leap_s = static_cast<std::int8_t>(p[10]);
  o.tow_valid = p[11] & 0x01;
  o.week_valid = p[11] & 0x02;
  o.leap_valid = p[11] & 0x04;
  return true;
}

bool parse_nav_timeutc(const std::uint8_t* packet, std::size_t size, UbxNavTimeutc& o) {
  const std::uint8_t* p = payload(packet, size, kUbxNavTimeutc, kUbxNavTimeutcLen);
  if (!p) return false;
  o.itow_ms = get_le<std::uint32_t>(p);
  o.utc.nano = get_le<std::int32_t>(p + 8);
  utc_fields(p + 12, o.utc);
  o.utc.valid_date = p[19] & 0x02;  // validWKN: the date is known
  o.utc.valid_time = p[19] & 0x01;  // validTOW
  o.utc.fully_resolved = p[19] & 0x04;  // validUTC: leap seconds applied
  return true;
}

}  // namespace navd::drv::gps
