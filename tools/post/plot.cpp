#include "tools/post/plot.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace navd::post {
namespace {
// A temporary file removed when this goes out of scope.
class TempFile {
 public:
  explicit TempFile(const char* suffix) {
    std::string templ = (std::filesystem::temp_directory_path() / "navtool-eval-XXXXXX").string();
    templ += suffix;
    const int fd = mkstemps(templ.data(), static_cast<int>(std::char_traits<char>::length(suffix)));
    if (fd < 0) throw std::runtime_error("cannot create a temporary file in " + templ);
    ::close(fd);
    path_ = templ;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A word for /bin/sh: single quotes, a quote closed, escaped and reopened.
std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// At most this many buckets of epochs are drawn: a panel is ~600 pixels wide,
// and gnuplot's cairo terminal takes seconds per 10^5 points.
constexpr std::size_t kMaxBuckets = 2000;

// Writes the epochs in buckets as two rows each, the minimum and the maximum
// of every error over the bucket, so that the plot keeps every spike; the
// sigma is the bucket's largest.
void write_data(const EvalResult& r, const std::string& path) {
  std::ofstream out(path);
  out.precision(9);
  const std::size_t n = r.epochs.size();
  const std::size_t per_bucket = (n + kMaxBuckets - 1) / kMaxBuckets;
  for (std::size_t b = 0; b < n; b += per_bucket) {
    const std::size_t end = std::min(n, b + per_bucket);
    Vector9d lo = r.epochs[b].error, hi = lo, sigma = Vector9d::Zero();
    for (std::size_t k = b; k < end; ++k) {
      const EvalEpoch& ep = r.epochs[k];
      lo = lo.cwiseMin(ep.error);
      hi = hi.cwiseMax(ep.error);
      for (int c = 0; c < 9; ++c) {
        if (std::isfinite(ep.sigma[c])) sigma[c] = std::max(sigma[c], ep.sigma[c]);
      }
    }
    for (const Vector9d* e : {&lo, &hi}) {
      out << r.epochs[e == &lo ? b : end - 1].t_s;
      for (int c = 0; c < 9; ++c) out << ' ' << (*e)[c];
      for (int c = 0; c < 9; ++c) out << ' ' << sigma[c];
      out << '\n';
    }
  }
  if (!out) throw std::runtime_error("cannot write the plot data to " + path);
}

std::string script(const EvalResult& r, const std::string& data, const std::string& png) {
  static const char* kTitles[9] = {"north (m)",    "east (m)",      "down (m)",
                                   "v north (m/s)", "v east (m/s)", "v down (m/s)",
                                   "roll (deg)",   "pitch (deg)",   "heading (deg)"};
  std::ostringstream s;
  s << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
       "  set terminal pngcairo size 1800,1200 font ',10'\n"
       "} else {\n"
       "  set terminal png size 1800,1200\n"
       "}\n"
    << "set output " << gp_quote(png) << "\n"
    << "set multiplot layout 3,3 title 'solution - truth"
    << (r.has_sigma ? " with +-3 sigma" : "") << "'\n"
    << "set grid\nset key top right\nset xlabel 't (s)'\n";
  for (int c = 0; c < 9; ++c) {
    const int e = 2 + c, sg = 11 + c;
    s << "set title '" << kTitles[c] << "'\n"
      << "plot " << gp_quote(data) << " using 1:" << e << " with lines lc rgb '#1f77b4' title 'error'";
    if (r.has_sigma) {
      s << ", '' using 1:(3*$" << sg << ") with lines lc rgb '#d62728' dt 2 title '+-3 sigma'"
        << ", '' using 1:(-3*$" << sg << ") with lines lc rgb '#d62728' dt 2 notitle";
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}
}  // namespace

std::string gp_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

void plot_errors(const EvalResult& result, const std::string& png_path) {
  const TempFile data(".dat");
  write_data(result, data.path());
  run_gnuplot(script(result, data.path(), png_path), png_path);
}

void run_gnuplot(const std::string& text, const std::string& png_path) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    throw std::runtime_error("--plot needs gnuplot, which is not installed (Debian: gnuplot-nox)");
  }
  const TempFile gp(".gp"), log(".log");
  std::ofstream(gp.path()) << text;
  const std::string cmd = "gnuplot " + sh_quote(gp.path()) + " >" + sh_quote(log.path()) + " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::ifstream in(log.path());
    const std::string msg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    throw std::runtime_error("gnuplot failed writing " + png_path + ":\n" + msg);
  }
}

}  // namespace navd::post
