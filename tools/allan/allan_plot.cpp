#include "tools/allan/allan_plot.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/units.h"
#include "tools/post/gnuplot.h"

namespace navd::allan {
namespace {

// deg/h for the gyros, mg for the accelerometers.
double display(int axis, double v) { return axis < 3 ? v * kRadToDeg * 3600.0 : v / kMilliG_mps2; }

void write_data(const ImuAllan& a, const std::string& path) {
  std::ofstream out(path);
  out.precision(9);
  const AllanCurve& c0 = a.axes[0].curve;
  for (std::size_t i = 0; i < c0.tau_s.size(); ++i) {
    out << c0.tau_s[i];
    for (int axis = 0; axis < 6; ++axis) out << ' ' << display(axis, a.axes[axis].curve.adev[i]);
    out << '\n';
  }
  if (!out) throw std::runtime_error("cannot write the plot data to " + path);
}

std::string script(const ImuAllan& a, const std::string& data, const std::string& png) {
  static const char* kColours[3] = {"#1f77b4", "#2ca02c", "#d62728"};
  std::ostringstream s;
  s.precision(9);
  s << post::png_terminal(1600, 700, png) << "set multiplot layout 1,2 title 'Allan deviation, "
    << a.duration_s << " s at " << 1.0 / a.tau0_s << " Hz'\n"
    << "set logscale xy\nset grid xtics ytics mxtics mytics\nset key bottom left\n"
    << "set xlabel 'cluster time tau (s)'\nset format y '%g'\n"
    << "set xrange [" << a.axes[0].curve.tau_s.front() << ":" << a.axes[0].curve.tau_s.back() << "]\n";
  for (int sensor = 0; sensor < 2; ++sensor) {
    s << "set title '" << (sensor == 0 ? "gyros" : "accelerometers") << "'\n"
      << "set ylabel '" << (sensor == 0 ? "Allan deviation (deg/h)" : "Allan deviation (mg)") << "'\n";
    s << "plot ";
    for (int j = 0; j < 3; ++j) {
      const int axis = 3 * sensor + j;
      const AxisAllan& ax = a.axes[axis];
      const NoiseFit& f = ax.fit;
      const double N = display(axis, f.white), B = display(axis, f.bias_instability) * kFlickerFloor,
                   K = display(axis, f.rate_random_walk);
      const std::string lc = std::string(" lc rgb '") + kColours[j] + "'";
      if (j > 0) s << ", ";
      s << post::gp_quote(data) << " using 1:" << axis + 2 << " with linespoints pt 7 ps 0.6" << lc
        << " title '" << ax.name << "' noenhanced"
        << ", sqrt(" << N * N << "/x + " << B * B << " + " << K * K << "*x/3) with lines dt 2" << lc
        << " notitle";
      if (N > 0) s << ", " << N << "/sqrt(x) with lines dt 3" << lc << " notitle";
      if (B > 0) s << ", " << B << " with lines dt 3" << lc << " notitle";
      if (K > 0) s << ", " << K << "*sqrt(x/3) with lines dt 3" << lc << " notitle";
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

}  // namespace

void plot_allan(const ImuAllan& a, const std::string& png_path) {
  const post::TempFile data(".dat");
  write_data(a, data.path());
  post::run_gnuplot(script(a, data.path(), png_path), png_path);
}

}  // namespace navd::allan
