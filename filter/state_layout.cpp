#include "filter/state_layout.h"

namespace navd {
namespace {

bool selected(const StateSelection& s, Block b) {
  switch (b) {
    case Block::Pos:
    case Block::Vel:
    case Block::Att: return true;
    case Block::AccelBias: return s.accel_bias;
    case Block::GyroBias: return s.gyro_bias;
    case Block::AccelScale: return s.accel_scale;
    case Block::AccelNonorth: return s.accel_nonorth;
    case Block::GyroScale: return s.gyro_scale;
    case Block::GyroMisalign: return s.gyro_misalign;
    case Block::AccelTemp: return s.accel_temp;
    case Block::MagBias: return s.mag_bias;
    case Block::LeverArm: return s.lever_arm;
    case Block::GpsTimeOffset: return s.gps_time_offset;
    case Block::Mount: return s.mount;
    case Block::Count: break;
  }
  return false;
}

// Names per block element, in the block's own order, with units: the
// column names of solution.csv and truth_sensors.csv for the sensor states.
const char* const kNames[kBlockCount][6] = {
    {"dr_x_m", "dr_y_m", "dr_z_m"},
    {"dv_x_mps", "dv_y_mps", "dv_z_mps"},
    {"psi_x_rad", "psi_y_rad", "psi_z_rad"},
    {"bias_ax_mps2", "bias_ay_mps2", "bias_az_mps2"},
    {"bias_gx_radps", "bias_gy_radps", "bias_gz_radps"},
    {"scale_ax", "scale_ay", "scale_az"},
    {"nonorth_a_yx", "nonorth_a_zx", "nonorth_a_zy"},
    {"scale_gx", "scale_gy", "scale_gz"},
    {"misalign_g_xy", "misalign_g_xz", "misalign_g_yx", "misalign_g_yz", "misalign_g_zx", "misalign_g_zy"},
    {"temp_ax_C", "temp_ay_C", "temp_az_C"},
    {"magbias_x_nT", "magbias_y_nT", "magbias_z_nT"},
    {"lever_x_m", "lever_y_m", "lever_z_m"},
    {"gps_dt_s"},
    {"mount_pitch_rad", "mount_yaw_rad"},
};

}  // namespace

StateLayout::StateLayout(const StateSelection& sel) {
  for (int b = 0; b < kBlockCount; ++b) {
    const Block blk = static_cast<Block>(b);
    if (!selected(sel, blk)) {
      offset_[b] = -1;
      continue;
    }
    offset_[b] = n_;
    for (int k = 0; k < block_size(blk); ++k) block_of_[n_ + k] = blk;
    n_ += block_size(blk);
  }
}

const char* StateLayout::state_name(int i) const {
  if (i < 0 || i >= n_) return "?";
  const Block b = block_of_[i];
  return kNames[static_cast<int>(b)][i - at(b)];
}

}  // namespace navd
