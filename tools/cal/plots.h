// `navtool cal --plot DIR`: PNG plots of the residuals before and after, like
// the paper's Figs. 2 to 5, drawn by gnuplot through tools/post/plot.h.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "tools/cal/inertial_fit.h"
#include "tools/cal/mag_fit.h"
#include "tools/cal/thermal_fit.h"

namespace navd::cal {

/// DIR/accel_residuals.png or DIR/gyro_residuals.png: per axis the residual
/// of every position, equation 2 or 3 against the manufacturer's model.
/// Returns the file written.
std::string plot_inertial(const InertialResult& r, const std::string& dir);

/// DIR/mag_calibration.png: the X and Y components and the norm of the field
/// against sample, raw and calibrated, with the reference magnitude.
std::string plot_mag(const std::vector<Eigen::Vector3d>& m_nT, const MagFit& f, const std::string& dir);

/// DIR/thermal_accel.png and DIR/thermal_gyro.png (the paper's Fig. 2): per
/// axis the output error against temperature, heating and cooling apart, with
/// the fitted polynomials (top), and the residual after the fit to all
/// samples (bottom). Returns the files written, comma-separated.
std::string plot_thermal(const ThermalResult& r, const std::string& dir);

}  // namespace navd::cal
