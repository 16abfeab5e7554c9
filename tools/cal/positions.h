// The positions of a tilt- or turn-table recording: consecutive rows with the
// same key (attitude; axis and rate) form one position, whose volts are the
// mean of its samples after samples far from the position's median are
// rejected (spikes, a bumped table: > kOutlierMads scaled MADs on any channel).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "tools/cal/cal_csv.h"

namespace navd::cal {

constexpr double kOutlierMads = 8.0;

struct Position {
  std::size_t first_row = 0;                  // in the CalCsv
  std::size_t first_line = 0, last_line = 0;  // in the file
  int samples = 0, rejected = 0;
  std::vector<std::string> key;  // the key fields as written in the first row
  Eigen::Vector3d v_V = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_sigma_V = Eigen::Vector3d::Zero();  // standard error of v_V (0: one sample)
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();      // filled by the procedure
  std::string label() const;
};

/// Groups the rows by `key_columns` (numeric ones compared as numbers, `axis`
/// as text) and averages `volt_columns`.
std::vector<Position> group_positions(const CalCsv& in, const std::vector<std::string>& key_columns,
                                      const std::array<std::string, 3>& volt_columns);

}  // namespace navd::cal
