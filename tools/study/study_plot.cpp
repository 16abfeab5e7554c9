#include "tools/study/study_plot.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "core/units.h"
#include "tools/post/gnuplot.h"
#include "tools/study/study_metrics.h"

namespace navd::study {
namespace {

constexpr double kMps2ToMg = 1e3 / kG0_mps2;
constexpr double kRadpsToDegph = kRadToDeg * 3600.0;
constexpr int kRoll = 6, kPitch = 7;  // post::error_component_names()

struct Series {
  explicit Series(std::string title_, std::string style_ = "lines")
      : title(std::move(title_)), style(std::move(style_)) {}
  std::string title, style;
  std::vector<double> t, y;
  bool angle = false;  // a heading: no line across the wrap at +-180 deg
};
struct Panel {
  std::string ylabel;
  std::vector<Series> series;
};

// Panels stacked over a shared time axis, the data inline as datablocks.
std::string plot_panels(const std::string& png, const std::string& title, const std::vector<Panel>& panels) {
  std::ostringstream s;
  s.precision(7);
  s << post::png_terminal(1200, 330 * static_cast<int>(panels.size()) + 60, png);
  for (std::size_t p = 0; p < panels.size(); ++p)
    for (std::size_t k = 0; k < panels[p].series.size(); ++k) {
      const Series& x = panels[p].series[k];
      s << "$d" << p << "_" << k << " << EOD\n";
      for (std::size_t i = 0; i < x.t.size(); ++i) {
        if (x.angle && i && std::abs(x.y[i] - x.y[i - 1]) > 180.0) s << '\n';  // a new line segment
        s << x.t[i] << ' ' << x.y[i] << '\n';
      }
      s << "EOD\n";
    }
  s << "set grid\nset key outside right\nset multiplot layout " << panels.size() << ",1 title "
    << post::gp_quote(title) << " noenhanced\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    s << "set ylabel " << post::gp_quote(panels[p].ylabel) << " noenhanced\n"
      << (p + 1 == panels.size() ? "set xlabel 'time (s)'\n" : "unset xlabel\n") << "plot ";
    for (std::size_t k = 0; k < panels[p].series.size(); ++k)
      s << (k ? ", " : "") << "$d" << p << "_" << k << " using 1:2 with " << panels[p].series[k].style
        << " title " << post::gp_quote(panels[p].series[k].title) << " noenhanced";
    s << "\n";
  }
  s << "unset multiplot\n";
  post::run_gnuplot(s.str(), png);
  return png;
}

// One error component of every case against time.
Panel error_panel(const ScenarioRun& run, int component, const std::string& ylabel) {
  Panel p{ylabel, {}};
  for (const CaseRun& c : run.cases) {
    Series x(c.c.title);
    for (const post::EvalEpoch& e : c.eval.epochs) x.t.push_back(e.t_s), x.y.push_back(e.error(component));
    p.series.push_back(std::move(x));
  }
  return p;
}

// Roll (0) or pitch (1) estimates of every case and the truth.
Panel attitude_panel(const ScenarioRun& run, int axis, const std::string& ylabel) {
  Panel p{ylabel, {}};
  for (const CaseRun& c : run.cases) {
    Series x(c.c.title);
    for (std::size_t k = 0; k < c.solution.rows(); ++k)
      x.t.push_back(c.solution.t_s(k)), x.y.push_back(c.solution.rpy_rad(k)(axis) * kRadToDeg);
    p.series.push_back(std::move(x));
  }
  return p;
}

// The bias estimates of the cases that carry them, one axis per series.
Panel bias_panel(const ScenarioRun& run, const char* const names[3], double scale, const std::string& ylabel) {
  Panel p{ylabel, {}};
  for (const CaseRun& c : run.cases) {
    if (!c.c.online) continue;
    for (int i = 0; i < 3; ++i) {
      Series x(std::string(c.c.name) + " " + "xyz"[i]);
      x.style = std::string(c.c.offline ? "lines lw 2" : "lines dt 2") + " lc " + std::to_string(i + 1);
      const std::size_t col = c.solution.index(names[i]);
      for (std::size_t k = 0; k < c.solution.rows(); ++k)
        x.t.push_back(c.solution.t_s(k)), x.y.push_back(c.solution(k, col) * scale);
      p.series.push_back(std::move(x));
    }
  }
  return p;
}

}  // namespace

std::vector<std::string> plot_study(const ScenarioRun& st, const ScenarioRun& drive, const std::string& dir) {
  std::vector<std::string> out;
  out.push_back(plot_panels(dir + "/fig6_static_attitude.png",
                            "static test, three attitudes: roll and pitch error (solution - truth)",
                            {error_panel(st, kRoll, "roll error (deg)"), error_panel(st, kPitch, "pitch error (deg)")}));
  const char* const accel[3] = {"bias_ax_mps2", "bias_ay_mps2", "bias_az_mps2"};
  const char* const gyro[3] = {"bias_gx_radps", "bias_gy_radps", "bias_gz_radps"};
  out.push_back(plot_panels(dir + "/fig7_biases.png", "static test: estimated biases (dashed: on-line only)",
                            {bias_panel(st, accel, kMps2ToMg, "accelerometer bias (mg)"),
                             bias_panel(st, gyro, kRadpsToDegph, "gyro bias (deg/h)")}));
  Panel top{"heading (deg)", {}}, bottom{"heading - GPS track (deg), moving", {}};
  Series track("GPS track angle", "dots");
  for (const GpsSample& g : drive.gps)
    if (g.has_velocity)
      track.t.push_back(ns_to_s(g.t_ns)), track.y.push_back(std::atan2(g.v_n_mps.y(), g.v_n_mps.x()) * kRadToDeg);
  top.series.push_back(std::move(track));
  for (const CaseRun& c : drive.cases) {
    if (c.c.offline == c.c.online) {  // none and both, as the paper's two calibrations
      Series h(c.c.title);
      h.angle = true;
      for (std::size_t k = 0; k < c.solution.rows(); ++k)
        h.t.push_back(c.solution.t_s(k)), h.y.push_back(c.solution.rpy_rad(k).z() * kRadToDeg);
      top.series.push_back(std::move(h));
    }
    const HeadingResidual r = heading_residual(drive, c);
    Series res(c.c.title, "points pt 7 ps 0.3");
    res.t = r.t_s, res.y = r.residual_deg;
    bottom.series.push_back(std::move(res));
  }
  out.push_back(plot_panels(dir + "/fig8_heading.png", "van drive: heading and GPS track angle", {top, bottom}));
  out.push_back(plot_panels(dir + "/fig9_drive_attitude.png",
                            "van drive: roll and pitch (hard brake, parked on the ramp at the end)",
                            {attitude_panel(drive, 0, "roll (deg)"), attitude_panel(drive, 1, "pitch (deg)"),
                             error_panel(drive, kRoll, "roll error (deg)"),
                             error_panel(drive, kPitch, "pitch error (deg)")}));
  return out;
}

}  // namespace navd::study
