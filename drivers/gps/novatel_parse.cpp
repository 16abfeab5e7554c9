#include "drivers/gps/novatel_parse.h"

#include "drivers/byte_order.h"

namespace navd::drv::gps {

GpsFix novatel_fix(std::uint32_t sol_status, std::uint32_t pos_type) {
  if (sol_status != 0) return GpsFix::None;  // 0 SOL_COMPUTED
  switch (pos_type) {
    case 16: case 53: return GpsFix::Single;  // SINGLE, INS_PSRSP
    case 19: return GpsFix::DeadReckoning;    // PROPAGATED: no new observations
    case 17: case 18: case 54: case 68: case 69: case 73: case 74: case 77: case 78:
      return GpsFix::Differential;  // PSRDIFF, WAAS, INS_PSRDIFF, PPP (converging) ...
    case 32: case 33: case 34: case 55: return GpsFix::RtkFloat;  // *_FLOAT, INS_RTKFLOAT
    case 48: case 49: case 50: case 56: return GpsFix::RtkFixed;  // *_INT, INS_RTKFIXED
    default: return GpsFix::None;  // NONE, FIXEDPOS, FIXEDHEIGHT, DOPPLER_VELOCITY, ...
  }
}

bool parse_novatel_header(const std::uint8_t* p, std::size_t size, NovatelHeader& h) {
  if (size < kNovatelHeaderLen + 4 || p[3] < kNovatelHeaderLen) return false;
  h.message_id = get_le<std::uint16_t>(p + 4);
  h.time_status = p[13];
  h.week = get_le<std::uint16_t>(p + 14);
  h.ms = get_le<std::uint32_t>(p + 16);
  return true;
}

bool parse_bestxyzb(const std::uint8_t* p, std::size_t size, NovatelBestxyz& o) {
  if (!parse_novatel_header(p, size, o.header) || o.header.message_id != kNovatelBestxyzId ||
      get_le<std::uint16_t>(p + 8) != kNovatelBestxyzLen ||
      size != p[3] + kNovatelBestxyzLen + 4) {
    return false;
  }
  const std::uint8_t* b = p + p[3];
  o.p_sol_status = get_le<std::uint32_t>(b);
  o.pos_type = get_le<std::uint32_t>(b + 4);
  o.v_sol_status = get_le<std::uint32_t>(b + 44);
  o.vel_type = get_le<std::uint32_t>(b + 48);
  for (int i = 0; i < 3; ++i) {
    o.r_e_m[i] = get_le<double>(b + 8 + 8 * i);
    o.sigma_r_e_m[i] = get_le<float>(b + 32 + 4 * i);
    o.v_e_mps[i] = get_le<double>(b + 52 + 8 * i);
    o.sigma_v_e_mps[i] = get_le<float>(b + 76 + 4 * i);
  }
  o.v_latency_s = get_le<float>(b + 92);
  o.num_sv_tracked = b[104];
  o.num_sv_used = b[105];
  o.fix = novatel_fix(o.p_sol_status, o.pos_type);
  o.velocity_valid = o.v_sol_status == 0 && o.vel_type != 0;  // 0: NONE
  return true;
}

}  // namespace navd::drv::gps
