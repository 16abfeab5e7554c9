// The reference Earth magnetic field that the magnetometer is compared with:
// a GeographicLib spherical-harmonic model (navd ships WMM2025, see
// docs/magnetic.md) or a fixed local field vector.
//
// GeographicLib returns the field east-north-up; everything here is NED (or
// ECEF), in nT. References: GeographicLib::MagneticModel (Karney); NOAA,
// "The US/UK World Magnetic Model for 2025-2030", technical report.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "filter/earth.h"
#include "filter/filter_config.h"

namespace GeographicLib {
class MagneticModel;
}

namespace navd {

/// Declination (rad, east of true north, in (-pi, pi]) of a field in NED.
double declination_rad(const Eigen::Vector3d& B_n_nT);

/// Dip (inclination, rad, positive when the field points down) of a field in NED.
double dip_rad(const Eigen::Vector3d& B_n_nT);

class MagneticReference {
 public:
  /// Loads GeographicLib model `model_name` (files NAME.wmm and NAME.wmm.cof)
  /// from `dir`, or when `dir` is empty from the first of search_dirs("")
  /// that has it. Reads files: set-up only. Throws std::runtime_error naming
  /// the model and every directory tried when none has it.
  explicit MagneticReference(const std::string& model_name, const std::string& dir = "");

  /// A fixed local field (NED, nT), the same everywhere and at all times: for
  /// a small operating area whose field has been measured.
  explicit MagneticReference(const Eigen::Vector3d& field_n_nT);

  /// The reference FilterConfig asks for (mag_fixed_field, mag_fixed_field_n_nT,
  /// mag_model_name, mag_model_dir). Throws when cfg.decimal_year lies outside
  /// the model's time range.
  static MagneticReference from_config(const FilterConfig& cfg);

  /// The directories a model is looked for in: `dir` alone when given, else
  /// navd's installed data dir, the source tree's data/magnetic, then
  /// GeographicLib's DefaultMagneticPath().
  static std::vector<std::string> search_dirs(const std::string& dir);

  /// Reference field at g (NED, nT) at time decimal_year. Never throws; outside
  /// the model's validity range (see in_range) the model is extrapolated.
  Eigen::Vector3d field_n_nT(const Geodetic& g, double decimal_year) const;

  /// The same field resolved in ECEF: C_n_e * field_n_nT.
  Eigen::Vector3d field_e_nT(const Geodetic& g, double decimal_year) const;

  double declination_rad(const Geodetic& g, double decimal_year) const;
  double dip_rad(const Geodetic& g, double decimal_year) const;

  /// Whether (g.h_m, decimal_year) lies within the model's validity range
  /// (MinTime..MaxTime, MinHeight..MaxHeight). Always true for a fixed field.
  bool in_range(const Geodetic& g, double decimal_year) const;

  bool is_fixed() const { return model_ == nullptr; }
  /// The model's data file; empty for a fixed field.
  std::string model_file() const;
  /// Validity range of the model (decimal years); +-infinity for a fixed field.
  double min_year() const;
  double max_year() const;

 private:
  // Shared and const: the model is immutable after loading, so copies of the
  // reference can share it and its queries are safe from several threads.
  std::shared_ptr<const GeographicLib::MagneticModel> model_;
  Eigen::Vector3d fixed_n_nT_ = Eigen::Vector3d::Zero();
};

}  // namespace navd
