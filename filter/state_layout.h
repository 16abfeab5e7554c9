// Which error states are active and where each block sits in the error-state
// vector. Active blocks are packed contiguously in a fixed order, so every
// matrix operation can work on the leading n x n corner of fixed-capacity
// storage and its cost grows with the states in use, not the capacity.
#pragma once

#include <Eigen/Dense>
#include <array>

#include "filter/filter_config.h"

namespace navd {

constexpr int kMaxStates = 42;
constexpr int kMaxMeasurements = 24;

using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStates, 1>;
using StateMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxStates, kMaxStates>;
using MeasVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxMeasurements, 1>;
using MeasMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                 kMaxMeasurements, kMaxMeasurements>;
using JacobianMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                     kMaxMeasurements, kMaxStates>;
using GainMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                 kMaxStates, kMaxMeasurements>;

/// Error-state blocks in their packing order. Pos, Vel, Att are always on.
enum class Block : int {
  Pos, Vel, Att,             // ECEF position (m), velocity (m/s), attitude error psi (rad)
  AccelBias, GyroBias,       // m/s^2, rad/s
  AccelScale, AccelNonorth,  // dimensionless (equation 1)
  GyroScale, GyroMisalign,
  AccelTemp,                 // degC
  MagBias,                   // nT, body axes
  LeverArm,                  // m, body axes
  GpsTimeOffset,             // s
  Mount,                     // rad: pitch and yaw of the vehicle axes about body_to_vehicle_rpy_deg (NHC)
  Count
};

constexpr int kBlockCount = static_cast<int>(Block::Count);

/// Size of a block.
constexpr int block_size(Block b) {
  switch (b) {
    case Block::GyroMisalign: return 6;
    case Block::GpsTimeOffset: return 1;
    case Block::Mount: return 2;
    default: return 3;
  }
}

class StateLayout {
 public:
  explicit StateLayout(const StateSelection& sel);

  /// Number of active error states.
  int n() const { return n_; }
  bool has(Block b) const { return offset_[static_cast<int>(b)] >= 0; }
  /// Offset of an active block in the error-state vector; -1 when inactive.
  int at(Block b) const { return offset_[static_cast<int>(b)]; }
  /// Name of state i with its unit (e.g. "bias_ax_mps2"): the column name
  /// of the sensor states in solution.csv; the ECEF error states are
  /// named dr_*, dv_*, psi_*.
  const char* state_name(int i) const;

 private:
  std::array<int, kBlockCount> offset_{};
  std::array<Block, kMaxStates> block_of_{};
  int n_ = 0;
};

}  // namespace navd
