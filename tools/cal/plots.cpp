#include "tools/cal/plots.h"

#include <algorithm>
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

namespace {

std::string plot_thermal_sensor(const ThermalResult& r, const std::array<ThermalAxis, 3>& fits,
                                const std::array<std::vector<double>, 3>& error, bool accel,
                                const std::string& dir) {
  const std::string png = in_dir(dir, accel ? "thermal_accel.png" : "thermal_gyro.png");
  std::ostringstream s;
  s.precision(9);
  // Blocks 0, 1, 2: heating, cooling, neither; columns T, error x y z, residual x y z.
  s << "$d << EOD\n";
  const std::size_t step = r.temp_C.size() > 4000 ? r.temp_C.size() / 4000 : 1;
  for (const int phase : {1, -1, 0}) {
    for (std::size_t k = 0; k < r.temp_C.size(); k += step) {
      if (r.phase[k] != phase) continue;
      s << r.temp_C[k];
      for (int i = 0; i < 3; ++i) s << ' ' << error[i][k];
      for (int i = 0; i < 3; ++i) s << ' ' << fits[i].all.residual(static_cast<Eigen::Index>(k));
      s << '\n';
    }
    s << "\n\n";
  }
  s << "EOD\n$f << EOD\n";  // the polynomials: T, then all, heating, cooling per axis
  for (int k = 0; k <= 100; ++k) {
    const double T = r.T_min_C + (r.T_max_C - r.T_min_C) * k / 100.0, dT = T - r.options.reference_C;
    s << T;
    for (int i = 0; i < 3; ++i)
      s << ' ' << thermal_poly(fits[i].all, dT) << ' ' << thermal_poly(fits[i].heating, dT) << ' '
        << thermal_poly(fits[i].cooling, dT);
    s << '\n';
  }
  s << "EOD\n"
    << begin(png, "2,3",
             accel ? "accelerometer error against temperature (m/s^2): before and after the thermal model"
                   : "gyro error against temperature (rad/s): before and after the thermal model")
    << "set xlabel 'temperature (degC)'\n";
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    s << "set title '" << axes[i] << ", before'\nplot $d index 0 using 1:" << 2 + i
      << " with dots title 'heating', $d index 1 using 1:" << 2 + i << " with dots title 'cooling', $f using 1:"
      << 2 + 3 * i << " with lines lw 2 title 'fit', $f using 1:" << 3 + 3 * i
      << " with lines dt 2 title 'heating fit', $f using 1:" << 4 + 3 * i << " with lines dt 3 title 'cooling fit'\n";
  const bool steady = std::count(r.phase.begin(), r.phase.end(), 0) > 0;
  for (int i = 0; i < 3; ++i) {
    s << "set title '" << axes[i] << ", after'\nplot $d index 0 using 1:" << 5 + i
      << " with dots title 'heating', $d index 1 using 1:" << 5 + i << " with dots title 'cooling'";
    if (steady) s << ", $d index 2 using 1:" << 5 + i << " with dots title 'steady'";
    s << '\n';
  }
  s << "unset multiplot\n";
  post::run_gnuplot(s.str(), png);
  return png;
}

}  // namespace

std::string plot_thermal(const ThermalResult& r, const std::string& dir) {
  return plot_thermal_sensor(r, r.accel, r.accel_error_mps2, true, dir) + ", " +
         plot_thermal_sensor(r, r.gyro, r.gyro_error_radps, false, dir);
}

}  // namespace navd::cal
