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

#include "core/geodetic.h"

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
  /// A spherical-harmonic model loaded by the caller (runtime/magnetic_setup.h
  /// finds and reads its files: the filter reads none). Throws
  /// std::invalid_argument when model is null.
  explicit MagneticReference(std::shared_ptr<const GeographicLib::MagneticModel> model);

  /// A fixed local field (NED, nT), the same everywhere and at all times: for
  /// a small operating area whose field has been measured.
  explicit MagneticReference(const Eigen::Vector3d& field_n_nT);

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
