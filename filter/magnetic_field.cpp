#include "filter/magnetic_field.h"

#include <GeographicLib/MagneticModel.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace navd {
namespace {
constexpr double kRadToDeg = 180.0 / M_PI;

std::shared_ptr<const GeographicLib::MagneticModel> load_model(const std::string& name,
                                                               const std::string& dir) {
  std::string tried;
  for (const std::string& d : MagneticReference::search_dirs(dir)) {
    try {
      return std::make_shared<const GeographicLib::MagneticModel>(name, d);
    } catch (const GeographicLib::GeographicErr& e) {
      // Keep GeographicLib's reason: it tells a missing file from a corrupt one.
      tried += "\n  " + d + " (" + e.what() + ")";
    }
  }
  throw std::runtime_error("magnetic model \"" + name + "\" (files " + name + ".wmm and " + name +
                           ".wmm.cof) not found in any of the directories tried:" + tried +
                           "\nset [mag.reference] model_dir, or install the model there");
}
}  // namespace

double declination_rad(const Eigen::Vector3d& B_n_nT) { return std::atan2(B_n_nT.y(), B_n_nT.x()); }

double dip_rad(const Eigen::Vector3d& B_n_nT) {
  return std::atan2(B_n_nT.z(), B_n_nT.head<2>().norm());
}

MagneticReference::MagneticReference(const std::string& model_name, const std::string& dir)
    : model_(load_model(model_name, dir)) {}

MagneticReference::MagneticReference(const Eigen::Vector3d& field_n_nT) : fixed_n_nT_(field_n_nT) {
  if (!field_n_nT.allFinite() || field_n_nT.isZero(0.0))
    throw std::runtime_error("fixed magnetic reference field must be finite and non-zero");
}

MagneticReference MagneticReference::from_config(const FilterConfig& cfg) {
  if (cfg.mag_fixed_field) return MagneticReference(cfg.mag_fixed_field_n_nT);
  MagneticReference ref(cfg.mag_model_name, cfg.mag_model_dir);
  if (!(cfg.decimal_year >= ref.min_year() && cfg.decimal_year <= ref.max_year())) {
    std::ostringstream msg;
    msg << "decimal_year " << cfg.decimal_year << " is outside the validity range "
        << ref.min_year() << " to " << ref.max_year() << " of magnetic model " << ref.model_file();
    throw std::runtime_error(msg.str());
  }
  return ref;
}

std::vector<std::string> MagneticReference::search_dirs(const std::string& dir) {
  if (!dir.empty()) return {dir};
  std::vector<std::string> dirs;
  for (std::string d : {std::string(NAVD_MAGNETIC_DIR_INSTALL),
                        std::string(NAVD_MAGNETIC_DIR_BUILD),
                        GeographicLib::MagneticModel::DefaultMagneticPath()})
    if (std::find(dirs.begin(), dirs.end(), d) == dirs.end()) dirs.push_back(std::move(d));
  return dirs;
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
