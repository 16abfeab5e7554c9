#include "tools/obs/obs_report.h"

#include <cstdio>
#include <sstream>

namespace navd::obs {
namespace {

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

void gramian_lines(std::ostringstream& o, const char* form, const GramianAnalysis& a, const std::string& tol) {
  o << "  " << form << ": rank " << a.rank << " of " << a.sv.size() << " (singular values above " << tol
    << "), condition " << fmt("%.3g", a.condition) << "\n    sv:";
  for (int i = 0; i < a.sv.size(); ++i) o << fmt(" %.3g", a.sv(i));
  o << "\n";
}

void window_text(std::ostringstream& o, const ObsResult& r, const WindowResult& w, const ObsOptions& opt) {
  o << "window " << w.label << fmt(": %.2f to %.2f s, ", w.t0_s, w.t1_s) << w.measurement_epochs
    << " measurement epochs\n";
  gramian_lines(o, "info  G = sum Phi^T H^T R^-1 H Phi (prior = 1)", w.info,
                fmt("%g, the prior's information x %g", opt.info_tol, opt.info_tol));
  gramian_lines(o, "plain G = sum Phi^T H^T H Phi (eq. 4, rows in SI units)", w.plain,
                fmt("%.0e x the trace", opt.rel_tol));
  o << "  weakest directions (info form, below " << opt.info_tol << "):\n";
  const int n = static_cast<int>(w.info.sv.size());
  int shown = 0;
  for (int i = n - 1; i >= 0 && w.info.sv(i) < opt.info_tol && shown < 6; --i, ++shown)
    o << fmt("    %9.3g  ", w.info.sv(i)) << direction_text(w.info.directions.col(i), r.names) << "\n";
  if (shown == 0) o << "    none: every direction has more information than the prior\n";
  o << "  per state: Gramian posterior/prior (noise-free) | filter posterior/prior | over the window\n";
  for (int i = 0; i < n; ++i)
    o << "    " << r.names[i] << std::string(r.names[i].size() < 16 ? 16 - r.names[i].size() : 1, ' ')
      << fmt("%8.3f  %8.3f  %8.3f\n", w.info.variance_ratio(i), w.prior_ratio(i), w.window_ratio(i));
}

}  // namespace

std::string report_text(const ObsResult& r, const ObsOptions& opt) {
  std::ostringstream o;
  o << "states scaled by their prior sigmas (NED navigation errors at the first fix):\n ";
  for (std::size_t i = 0; i < r.names.size(); ++i) o << " " << r.names[i] << fmt("=%.3g", r.prior_sigma(i));
  o << "\nreferred to the state at each window's end (information form over chunks of " << opt.chunk_s << " s)\n";
  for (const WindowResult& w : r.windows) window_text(o, r, w, opt);
  return o.str();
}

}  // namespace navd::obs
