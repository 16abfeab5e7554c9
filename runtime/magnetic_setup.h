// Finds and loads the reference magnetic field the config asks for
// ([mag.reference], docs/magnetic.md), for the filter, which reads no files.
//
// A model (NAME.wmm and NAME.wmm.cof, GeographicLib's format) is looked for,
// in this order, in:
//   1. [mag.reference] model_dir, when set (then only there);
//   2. $NAVD_DATA_DIR/magnetic;
//   3. ../share/navd/magnetic beside the running executable (an installed
//      navd, wherever its prefix, and the build tree, which keeps a copy);
//   4. the data directory of the install prefix navd was built for;
//   5. GeographicLib's DefaultMagneticPath().
// Never the source tree: an installed binary must not depend on it.
#pragma once

#include <string>
#include <vector>

#include "filter/filter_config.h"
#include "filter/magnetic_field.h"

namespace navd::runtime {

/// The directories above, duplicates removed: `dir` alone when not empty.
std::vector<std::string> magnetic_model_dirs(const std::string& dir);

/// Loads model `name` from the first of magnetic_model_dirs(dir) that has
/// it. Throws std::runtime_error naming the model and every directory tried,
/// with GeographicLib's reason for each.
MagneticReference load_magnetic_model(const std::string& name, const std::string& dir = "");

/// The reference cfg asks for (mag_fixed_field, mag_fixed_field_n_nT,
/// mag_model_name, mag_model_dir). Throws std::runtime_error when
/// cfg.decimal_year lies outside the model's validity range.
MagneticReference magnetic_reference(const FilterConfig& cfg);

}  // namespace navd::runtime
