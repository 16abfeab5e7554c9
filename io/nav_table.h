// NavTable: the contents of truth.csv and solution.csv (docs/formats.md), a
// row per epoch of named numeric columns, with accessors for the standard
// navigation columns in SI units and radians.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geodetic.h"

namespace navd::io {

/// The standard columns every truth.csv and solution.csv begins with:
/// t_s, lat_deg, lon_deg, h_m, vn_mps, ve_mps, vd_mps, roll_deg, pitch_deg, yaw_deg.
const std::vector<std::string>& nav_columns();

/// The one-sigma columns of solution.csv: sigma_n_m, sigma_e_m, sigma_d_m,
/// sigma_vn_mps, sigma_ve_mps, sigma_vd_mps, sigma_roll_deg, sigma_pitch_deg,
/// sigma_yaw_deg.
const std::vector<std::string>& nav_sigma_columns();

/// Name of the covariance column of states i and j (0..8 = n, e, d, vn, ve,
/// vd, roll, pitch, yaw): "P_i_j" with the smaller index first.
std::string covariance_column(int i, int j);

/// All 45 covariance columns, P_0_0, P_0_1, ..., P_8_8 (i <= j, row by row).
std::vector<std::string> covariance_columns();

class NavTable {
 public:
  NavTable() = default;
  /// Throws std::invalid_argument for an empty or duplicate column name.
  explicit NavTable(std::vector<std::string> columns);

  const std::vector<std::string>& columns() const { return names_; }
  std::size_t cols() const { return names_.size(); }
  std::size_t rows() const { return names_.empty() ? 0 : data_.size() / names_.size(); }
  bool empty() const { return data_.empty(); }

  std::optional<std::size_t> find(std::string_view name) const;
  bool has(std::string_view name) const { return find(name).has_value(); }
  /// Index of a column; throws std::out_of_range naming it if absent.
  std::size_t index(std::string_view name) const;

  double operator()(std::size_t row, std::size_t col) const { return data_[row * cols() + col]; }
  double value(std::size_t row, std::string_view name) const { return (*this)(row, index(name)); }
  /// The cols() values of a row.
  const double* row(std::size_t r) const { return data_.data() + r * cols(); }
  std::vector<double> column(std::string_view name) const;

  void reserve(std::size_t rows) { data_.reserve(rows * cols()); }
  /// Appends a row of cols() values.
  void add_row(const double* values);
  /// As above; throws std::invalid_argument unless values.size() == cols().
  void add_row(const std::vector<double>& values);

  /// Whether all nav_columns() are present; the accessors below need them and
  /// throw std::logic_error otherwise.
  bool has_nav_columns() const { return has_nav_; }
  double t_s(std::size_t row) const;
  /// Latitude, longitude (rad) and ellipsoidal height (m).
  Geodetic position(std::size_t row) const;
  /// Velocity in local NED (m/s).
  Eigen::Vector3d v_n_mps(std::size_t row) const;
  /// Roll, pitch, yaw (rad).
  Eigen::Vector3d rpy_rad(std::size_t row) const;

 private:
  double nav(std::size_t row, std::size_t k) const;

  std::vector<std::string> names_;
  std::vector<double> data_;  // row-major
  std::array<std::size_t, 10> nav_{};
  bool has_nav_ = false;
};

}  // namespace navd::io
