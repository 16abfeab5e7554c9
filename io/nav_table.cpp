#include "io/nav_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/units.h"

namespace navd::io {
namespace {
}  // namespace

const std::vector<std::string>& nav_columns() {
  static const std::vector<std::string> c = {"t_s",    "lat_deg", "lon_deg",  "h_m",
                                             "vn_mps", "ve_mps",  "vd_mps",   "roll_deg",
                                             "pitch_deg", "yaw_deg"};
  return c;
}

const std::vector<std::string>& nav_sigma_columns() {
  static const std::vector<std::string> c = {
      "sigma_n_m",    "sigma_e_m",    "sigma_d_m",      "sigma_vn_mps",  "sigma_ve_mps",
      "sigma_vd_mps", "sigma_roll_deg", "sigma_pitch_deg", "sigma_yaw_deg"};
  return c;
}

std::string covariance_column(int i, int j) {
  if (i > j) std::swap(i, j);
  return "P_" + std::to_string(i) + "_" + std::to_string(j);
}

std::vector<std::string> covariance_columns() {
  std::vector<std::string> c;
  for (int i = 0; i < 9; ++i) {
    for (int j = i; j < 9; ++j) c.push_back(covariance_column(i, j));
  }
  return c;
}

NavTable::NavTable(std::vector<std::string> columns) : names_(std::move(columns)) {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i].empty()) throw std::invalid_argument("NavTable: empty column name");
    if (std::find(names_.begin(), names_.begin() + i, names_[i]) != names_.begin() + i) {
      throw std::invalid_argument("NavTable: duplicate column " + names_[i]);
    }
  }
  has_nav_ = true;
  for (std::size_t k = 0; k < nav_.size(); ++k) {
    const auto i = find(nav_columns()[k]);
    has_nav_ = has_nav_ && i.has_value();
    nav_[k] = i.value_or(0);
  }
}

std::optional<std::size_t> NavTable::find(std::string_view name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names_.begin());
}

std::size_t NavTable::index(std::string_view name) const {
  const auto i = find(name);
  if (!i) throw std::out_of_range("NavTable: no column " + std::string(name));
  return *i;
}

std::vector<double> NavTable::column(std::string_view name) const {
  const std::size_t c = index(name);
  std::vector<double> v(rows());
  for (std::size_t r = 0; r < v.size(); ++r) v[r] = (*this)(r, c);
  return v;
}

void NavTable::add_row(const double* values) { data_.insert(data_.end(), values, values + cols()); }

void NavTable::add_row(const std::vector<double>& values) {
  if (values.size() != cols()) {
    throw std::invalid_argument("NavTable: row of " + std::to_string(values.size()) +
                                " values, expected " + std::to_string(cols()));
  }
  add_row(values.data());
}

double NavTable::nav(std::size_t row, std::size_t k) const {
  if (!has_nav_) throw std::logic_error("NavTable: the standard navigation columns are missing");
  return (*this)(row, nav_[k]);
}

double NavTable::t_s(std::size_t row) const { return nav(row, 0); }

Geodetic NavTable::position(std::size_t row) const {
  return {nav(row, 1) * kDegToRad, nav(row, 2) * kDegToRad, nav(row, 3)};
}

Eigen::Vector3d NavTable::v_n_mps(std::size_t row) const {
  return {nav(row, 4), nav(row, 5), nav(row, 6)};
}

Eigen::Vector3d NavTable::rpy_rad(std::size_t row) const {
  return kDegToRad * Eigen::Vector3d(nav(row, 7), nav(row, 8), nav(row, 9));
}

}  // namespace navd::io
