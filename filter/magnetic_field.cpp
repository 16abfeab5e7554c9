#include "filter/magnetic_field.h"

#include <GeographicLib/MagneticModel.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/units.h"

namespace navd {

double declination_rad(const Eigen::Vector3d& B_n_nT) { return std::atan2(B_n_nT.y(), B_n_nT.x()); }

double dip_rad(const Eigen::Vector3d& B_n_nT) {
  return std::atan2(B_n_nT.z(), B_n_nT.head<2>().norm());
}

MagneticReference::MagneticReference(std::shared_ptr<const GeographicLib::MagneticModel> model)
    : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("magnetic reference: no model given");
}

MagneticReference::MagneticReference(const Eigen::Vector3d& field_n_nT) : fixed_n_nT_(field_n_nT) {
  if (!field_n_nT.allFinite() || field_n_nT.isZero(0.0))
    throw std::runtime_error("fixed magnetic reference field must be finite and non-zero");
}

Eigen::Vector3d MagneticReference::field_n_nT(const Geodetic& g, double decimal_year) const {
  if (!model_) return fixed_n_nT_;
  double east, north, up;
  (*model_)(decimal_year, g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg, g.h_m, east, north, up);
  return {north, east, -up};
}

Eigen::Vector3d MagneticReference::field_e_nT(const Geodetic& g, double decimal_year) const {
  return earth::C_n_e(g.lat_rad, g.lon_rad) * field_n_nT(g, decimal_year);
}

double MagneticReference::declination_rad(const Geodetic& g, double decimal_year) const {
  return navd::declination_rad(field_n_nT(g, decimal_year));
}

double MagneticReference::dip_rad(const Geodetic& g, double decimal_year) const {
  return navd::dip_rad(field_n_nT(g, decimal_year));
}

bool MagneticReference::in_range(const Geodetic& g, double decimal_year) const {
  if (!model_) return true;
  return decimal_year >= model_->MinTime() && decimal_year <= model_->MaxTime() &&
         g.h_m >= model_->MinHeight() && g.h_m <= model_->MaxHeight();
}

std::string MagneticReference::model_file() const {
  return model_ ? model_->MagneticFile() : std::string();
}

double MagneticReference::min_year() const {
  return model_ ? model_->MinTime() : -std::numeric_limits<double>::infinity();
}

double MagneticReference::max_year() const {
  return model_ ? model_->MaxTime() : std::numeric_limits<double>::infinity();
}

}  // namespace navd
