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
    case Block::Count: break;
  }
  return false;
}

// Names per block element, in the block's own order.
const char* const kNames[kBlockCount][6] = {
    {"pos_x", "pos_y", "pos_z"},
    {"vel_x", "vel_y", "vel_z"},
    {"att_x", "att_y", "att_z"},
    {"bias_ax", "bias_ay", "bias_az"},
    {"bias_gx", "bias_gy", "bias_gz"},
    {"scale_ax", "scale_ay", "scale_az"},
    {"nonorth_yx", "nonorth_zx", "nonorth_zy"},
    {"scale_gx", "scale_gy", "scale_gz"},
    {"mis_gxy", "mis_gxz", "mis_gyx", "mis_gyz", "mis_gzx", "mis_gzy"},
    {"temp_ax", "temp_ay", "temp_az"},
    {"magbias_x", "magbias_y", "magbias_z"},
    {"lever_x", "lever_y", "lever_z"},
    {"gps_dt"},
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
