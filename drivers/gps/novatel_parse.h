// NovAtel OEM binary logs (OEM7 Commands and Logs Reference Manual,
// "Binary" message structure and the BESTXYZ log, message id 241): the
// 28-byte header's GPS week, milliseconds and time status, and BESTXYZB's
// ECEF position and velocity with their sigmas. Input: a whole log as the
// lexer found it (CRC verified).
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>

#include "core/samples.h"

namespace navd::drv::gps {

constexpr std::uint16_t kNovatelBestxyzId = 241;
constexpr std::size_t kNovatelHeaderLen = 28, kNovatelBestxyzLen = 112;
constexpr std::uint8_t kNovatelFinesteering = 180;  // time status

struct NovatelHeader {
  std::uint16_t message_id = 0;
  std::uint8_t time_status = 0;  // 20 UNKNOWN, 60 APPROXIMATE, ... 180 FINESTEERING
  int week = 0;
  std::uint32_t ms = 0;  // GPS milliseconds of the week
  bool time_valid() const { return time_status >= 100; }  // COARSE and better
};

struct NovatelBestxyz {
  NovatelHeader header;
  std::uint32_t p_sol_status = 0, pos_type = 0, v_sol_status = 0, vel_type = 0;
  GpsFix fix = GpsFix::None;  // from solution status and position type
  bool velocity_valid = false;
  Eigen::Vector3d r_e_m = Eigen::Vector3d::Zero(), sigma_r_e_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_e_mps = Eigen::Vector3d::Zero(), sigma_v_e_mps = Eigen::Vector3d::Zero();
  double v_latency_s = 0.0;  // velocity is valid this much before the log's time
  int num_sv_tracked = 0, num_sv_used = 0;
};

/// The fix of a NovAtel position type (OEM7 table "Position or Velocity Type").
GpsFix novatel_fix(std::uint32_t sol_status, std::uint32_t pos_type);

bool parse_novatel_header(const std::uint8_t* packet, std::size_t size, NovatelHeader& out);
/// False when the log is not BESTXYZB or its length is wrong.
bool parse_bestxyzb(const std::uint8_t* packet, std::size_t size, NovatelBestxyz& out);

}  // namespace navd::drv::gps
