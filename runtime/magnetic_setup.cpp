#include "runtime/magnetic_setup.h"

#include <GeographicLib/MagneticModel.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace navd::runtime {
namespace {

std::string beside_executable() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path().parent_path() / "share" / "navd" / "magnetic").string();
}

}  // namespace

std::vector<std::string> magnetic_model_dirs(const std::string& dir) {
  if (!dir.empty()) return {dir};
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("NAVD_DATA_DIR"); env && *env)
    candidates.push_back(std::string(env) + "/magnetic");
  candidates.push_back(beside_executable());
  candidates.push_back(NAVD_MAGNETIC_DIR_INSTALL);
  candidates.push_back(GeographicLib::MagneticModel::DefaultMagneticPath());
  std::vector<std::string> dirs;
  for (std::string& d : candidates)
    if (!d.empty() && std::find(dirs.begin(), dirs.end(), d) == dirs.end()) dirs.push_back(std::move(d));
  return dirs;
}

MagneticReference load_magnetic_model(const std::string& name, const std::string& dir) {
  std::string tried;
  for (const std::string& d : magnetic_model_dirs(dir)) {
    try {
      return MagneticReference(std::make_shared<const GeographicLib::MagneticModel>(name, d));
    } catch (const GeographicLib::GeographicErr& e) {
      // Keep GeographicLib's reason: it tells a missing file from a corrupt one.
      tried += "\n  " + d + " (" + e.what() + ")";
    }
  }
  throw std::runtime_error("magnetic model \"" + name + "\" (files " + name + ".wmm and " + name +
                           ".wmm.cof) not found in any of the directories tried:" + tried +
                           "\nset [mag.reference] model_dir or NAVD_DATA_DIR, or install the model there");
}

MagneticReference magnetic_reference(const FilterConfig& cfg) {
  if (cfg.mag_fixed_field) return MagneticReference(cfg.mag_fixed_field_n_nT);
  MagneticReference ref = load_magnetic_model(cfg.mag_model_name, cfg.mag_model_dir);
  if (!(cfg.decimal_year >= ref.min_year() && cfg.decimal_year <= ref.max_year())) {
    std::ostringstream msg;
    msg << "decimal_year " << cfg.decimal_year << " is outside the validity range " << ref.min_year() << " to "
        << ref.max_year() << " of magnetic model " << ref.model_file();
    throw std::runtime_error(msg.str());
  }
  return ref;
}

}  // namespace navd::runtime
