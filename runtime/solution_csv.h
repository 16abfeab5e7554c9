// solution.csv (docs/formats.md) from the navigator's solutions: the
// navigation columns, their sigmas, the status, every estimated sensor
// parameter with its sigma, and on request the NED covariance of position,
// velocity and attitude.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "filter/solution.h"
#include "io/csv_writer.h"
#include "io/nav_table.h"

namespace navd::runtime {

/// Calls f(block) for each active sensor block of L (all but position,
/// velocity and attitude), in packing order: solution.csv's column order.
template <typename F>
void for_each_sensor_block(const StateLayout& L, F&& f) {
  for (int b = static_cast<int>(Block::AccelBias); b < kBlockCount; ++b)
    if (L.has(static_cast<Block>(b))) f(static_cast<Block>(b));
}

/// Column names of the estimated sensor parameters of a layout (sensor
/// states only), named as in truth_sensors.csv.
std::vector<std::string> parameter_columns(const StateLayout& L);

/// The columns of solution.csv for a layout.
std::vector<std::string> solution_columns(const StateLayout& L, bool covariance);

/// The row of solution_columns() for one solution (degrees at this edge).
void solution_row(const Solution& s, const StateLayout& L, bool covariance, std::vector<double>& row);

/// Collects solutions as a table of solution_columns(), for evaluation in-process.
class SolutionTable {
 public:
  SolutionTable(const StateLayout& L, bool covariance);
  void add(const Solution& s);
  const io::NavTable& table() const { return table_; }

 private:
  StateLayout L_;
  bool covariance_;
  io::NavTable table_;
  std::vector<double> row_;
};

/// The comment line of solution.csv: where the solution came from, the same
/// for every program that computes it from the same inputs ("navlog LOG,
/// config CONFIG" or "config CONFIG").
std::string solution_comment(const std::string& config_path, const std::string& navlog_path = "");

class SolutionCsvWriter {
 public:
  SolutionCsvWriter(const std::string& path, const StateLayout& L, bool covariance, const std::string& comment);
  void write(const Solution& s);
  void close() { out_.close(); }

 private:
  StateLayout L_;
  bool covariance_;
  io::CsvWriter out_;
  std::vector<double> row_;
};

}  // namespace navd::runtime
