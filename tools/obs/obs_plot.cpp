#include "tools/obs/obs_plot.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tools/post/gnuplot.h"

namespace navd::obs {

void plot_singular_values(const ObsResult& r, const std::string& dir) {
  const std::string png = dir + "/obs_singular_values.png";
  const post::TempFile data(".dat");
  {
    std::ofstream out(data.path());
    out.precision(6);
    const int n = static_cast<int>(r.names.size());
    for (int i = 0; i < n; ++i) {
      out << i + 1;
      // Zero (exactly unobservable) drawn at the floor of the axis.
      for (const WindowResult& w : r.windows) out << ' ' << std::max(w.info.sv(i), 1e-12);
      out << '\n';
    }
    if (!out) throw std::runtime_error("cannot write the plot data to " + data.path());
  }
  std::ostringstream s;
  s << post::png_terminal(1200, 700, png)
    << "set title 'observability Gramian (info form, states scaled by their prior sigmas)'\n"
    << "set logscale y\nset grid\nset key outside right\nset format y '10^{%L}'\n"
    << "set xlabel 'singular value index (largest first)'\nset ylabel 'information relative to the prior'\n"
    << "set yrange [1e-12:*]\nplot ";
  for (std::size_t k = 0; k < r.windows.size(); ++k) {
    const WindowResult& w = r.windows[k];
    std::ostringstream title;
    title.precision(4);
    title << w.label << " " << w.t0_s << "-" << w.t1_s << " s";
    s << (k ? ", " : "") << post::gp_quote(data.path()) << " using 1:" << k + 2 << " with linespoints title "
      << post::gp_quote(title.str()) << " noenhanced";
  }
  s << ", 1 with lines dt 2 lc rgb 'black' title 'prior'\n";
  post::run_gnuplot(s.str(), png);
}

}  // namespace navd::obs
