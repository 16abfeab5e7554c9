// PNG of `navtool allan --plot`: the Allan deviation of each gyro axis
// (deg/h) and accelerometer axis (mg) against the cluster time, log-log,
// with each axis's fitted curve and its -1/2, 0 and +1/2 lines, as imu_tk and
// allan_variance_ros draw them; gnuplot (tools/post/gnuplot.h).
#pragma once

#include <string>

#include "tools/allan/imu_allan.h"

namespace navd::allan {

/// Writes the plot; throws std::runtime_error as post::run_gnuplot does.
void plot_allan(const ImuAllan& a, const std::string& png_path);

}  // namespace navd::allan
