#include "runtime/solution_csv.h"

#include <cmath>

#include "core/units.h"
#include "io/nav_table.h"

namespace navd::runtime {
std::vector<std::string> parameter_columns(const StateLayout& L) {
  std::vector<std::string> c;
  for_each_sensor_block(L, [&](Block b) {
    for (int k = 0; k < block_size(b); ++k) c.push_back(L.state_name(L.at(b) + k));
  });
  return c;
}

std::vector<std::string> solution_columns(const StateLayout& L, bool covariance) {
  std::vector<std::string> c = io::nav_columns();
  for (const auto& n : io::nav_sigma_columns()) c.push_back(n);
  c.push_back("status");
  for (const auto& n : parameter_columns(L)) c.push_back(n);
  for (const auto& n : parameter_columns(L)) c.push_back("sigma_" + n);
  if (covariance)
    for (const auto& n : io::covariance_columns()) c.push_back(n);
  return c;
}

void solution_row(const Solution& s, const StateLayout& L, bool covariance, std::vector<double>& row) {
  row.clear();
  row.insert(row.end(), {ns_to_s(s.t_ns), s.position.lat_rad * kRadToDeg, s.position.lon_rad * kRadToDeg, s.position.h_m,
                         s.v_n_mps.x(), s.v_n_mps.y(), s.v_n_mps.z(), s.rpy_rad.x() * kRadToDeg, s.rpy_rad.y() * kRadToDeg,
                         s.rpy_rad.z() * kRadToDeg});
  for (int i = 0; i < 3; ++i) row.push_back(s.sigma_r_n_m(i));
  for (int i = 0; i < 3; ++i) row.push_back(s.sigma_v_n_mps(i));
  for (int i = 0; i < 3; ++i) row.push_back(s.sigma_rpy_rad(i) * kRadToDeg);
  row.push_back(static_cast<double>(static_cast<int>(s.status)));
  double v[6];
  for_each_sensor_block(L, [&](Block b) {
    block_values(s.estimate, b, v);
    row.insert(row.end(), v, v + block_size(b));
  });
  for_each_sensor_block(L, [&](Block b) {
    for (int k = 0; k < block_size(b); ++k) row.push_back(s.sigma(L.at(b) + k));
  });
  if (covariance)
    for (int i = 0; i < 9; ++i)
      for (int j = i; j < 9; ++j) row.push_back(s.P_nav_n(i, j));
}

std::string solution_comment(const std::string& config_path, const std::string& navlog_path) {
  return (navlog_path.empty() ? std::string() : "navlog " + navlog_path + ", ") + "config " + config_path;
}

SolutionTable::SolutionTable(const StateLayout& L, bool covariance)
    : L_(L), covariance_(covariance), table_(solution_columns(L, covariance)) {}

void SolutionTable::add(const Solution& s) {
  solution_row(s, L_, covariance_, row_);
  table_.add_row(row_);
}

SolutionCsvWriter::SolutionCsvWriter(const std::string& path, const StateLayout& L, bool covariance,
                                     const std::string& comment)
    : L_(L), covariance_(covariance), out_(path, io::column_specs(solution_columns(L, covariance)), comment) {}

void SolutionCsvWriter::write(const Solution& s) {
  solution_row(s, L_, covariance_, row_);
  out_.write_row(row_);
}

}  // namespace navd::runtime
