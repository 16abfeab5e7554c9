#include "tools/cal/plots.h"

#include <filesystem>
#include <sstream>

#include "tools/post/gnuplot.h"

namespace navd::cal {
namespace {

std::string begin(const std::string& png, const char* layout, const char* title) {
  std::ostringstream s;
  s << "set terminal "
    << "png size 1500,1000\n"
    << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) { set terminal pngcairo size 1500,1000 font ',10' }\n"
    << "set output " << post::gp_quote(png) << "\nset grid\nset multiplot layout " << layout << " title '"
    << title << "'\n";
  return s.str();
}

std::string in_dir(const std::string& dir, const char* name) {
  std::filesystem::create_directories(dir);
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

std::string plot_inertial(const InertialResult& r, const std::string& dir) {
  const bool accel = r.sensor == Sensor::Accel;
  const std::string png = in_dir(dir, accel ? "accel_residuals.png" : "gyro_residuals.png");
  std::ostringstream s;
  s.precision(9);
  s << "$d << EOD\n";
  for (std::size_t k = 0; k < r.positions.size(); ++k) {
    const auto e = static_cast<Eigen::Index>(k);
    s << k + 1;
    for (int i = 0; i < 3; ++i) s << ' ' << r.axes[i].paper.residual(e) << ' ' << r.axes[i].mfr.residual(e);
    s << '\n';
  }
  s << "EOD\n"
    << begin(png, "3,1",
             accel ? "accelerometer residuals per position (m/s^2)" : "gyro residuals per position (rad/s)")
    << "set xlabel 'position'\n";
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    s << "set title '" << axes[i] << "'\nplot $d using 1:" << 3 + 2 * i
      << " with linespoints title 'manufacturer', $d using 1:" << 2 + 2 * i
      << " with linespoints title 'equation " << (accel ? 2 : 3) << "'\n";
  s << "unset multiplot\n";
  post::run_gnuplot(s.str(), png);
  return png;
}

std::string plot_mag(const std::vector<Eigen::Vector3d>& m, const MagFit& f, const std::string& dir) {
  const std::string png = in_dir(dir, "mag_calibration.png");
  std::ostringstream s;
  s.precision(9);
  s << "$d << EOD\n";
  const std::size_t step = m.size() > 4000 ? m.size() / 4000 : 1;  // a panel is ~1500 pixels wide
  for (std::size_t k = 0; k < m.size(); k += step) {
    const Eigen::Vector3d c = f.apply(m[k]);
    s << k << ' ' << m[k].x() << ' ' << m[k].y() << ' ' << m[k].norm() << ' ' << c.x() << ' ' << c.y() << ' '
      << c.norm() << '\n';
  }
  s << "EOD\n" << begin(png, "3,1", "magnetometer, raw and calibrated (nT)") << "set xlabel 'sample'\n";
  const char* titles[3] = {"X", "Y", "norm"};
  for (int i = 0; i < 3; ++i) {
    s << "set title '" << titles[i] << "'\nplot $d using 1:" << 2 + i
      << " with lines title 'raw', $d using 1:" << 5 + i << " with lines title 'calibrated'";
    if (i == 2) s << ", " << f.field_nT << " with lines dt 2 title 'reference'";
    s << '\n';
  }
  s << "unset multiplot\n";
  post::run_gnuplot(s.str(), png);
  return png;
}

}  // namespace navd::cal
