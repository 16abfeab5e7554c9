#include "tools/post/solution_csv.h"

#include <cmath>

#include "tools/io/nav_table.h"

namespace navd::post {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// Column names per sensor-state block, in the block's element order.
const std::vector<std::string>& block_columns(Block b) {
  static const std::vector<std::string> names[kBlockCount] = {
      {}, {}, {},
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
  };
  return names[static_cast<int>(b)];
}

template <typename F>
void for_each_sensor_block(const StateLayout& L, F&& f) {
  for (int b = static_cast<int>(Block::AccelBias); b < kBlockCount; ++b)
    if (L.has(static_cast<Block>(b))) f(static_cast<Block>(b));
}

}  // namespace

std::vector<std::string> parameter_columns(const StateLayout& L) {
  std::vector<std::string> c;
  for_each_sensor_block(L, [&](Block b) {
    for (const auto& n : block_columns(b)) c.push_back(n);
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
  row.insert(row.end(), {ns_to_s(s.t_ns), s.position.lat_rad * kDeg, s.position.lon_rad * kDeg, s.position.h_m,
                         s.v_n_mps.x(), s.v_n_mps.y(), s.v_n_mps.z(), s.rpy_rad.x() * kDeg, s.rpy_rad.y() * kDeg,
                         s.rpy_rad.z() * kDeg});
  for (int i = 0; i < 3; ++i) row.push_back(s.sigma_r_n_m(i));
  for (int i = 0; i < 3; ++i) row.push_back(s.sigma_v_n_mps(i));
  for (int i = 0; i < 3; ++i) row.push_back(s.sigma_rpy_rad(i) * kDeg);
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

}  // namespace navd::post
