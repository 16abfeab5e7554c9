#include "tools/post/gnuplot.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace navd::post {
namespace {
// A word for /bin/sh: single quotes, a quote closed, escaped and reopened.
std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

TempFile::TempFile(const char* suffix) {
  std::string templ = (std::filesystem::temp_directory_path() / "navtool-XXXXXX").string();
  templ += suffix;
  const int fd = mkstemps(templ.data(), static_cast<int>(std::char_traits<char>::length(suffix)));
  if (fd < 0) throw std::runtime_error("cannot create a temporary file in " + templ);
  ::close(fd);
  path_ = templ;
}

TempFile::~TempFile() { std::remove(path_.c_str()); }

std::string gp_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string png_terminal(int width, int height, const std::string& png_path) {
  std::ostringstream s;
  s << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
    << "  set terminal pngcairo size " << width << "," << height << " font ',10'\n"
    << "} else {\n"
    << "  set terminal png size " << width << "," << height << "\n"
    << "}\n"
    << "set output " << gp_quote(png_path) << "\n";
  return s.str();
}

void run_gnuplot(const std::string& script, const std::string& png_path) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    throw std::runtime_error("--plot needs gnuplot, which is not installed (Debian: gnuplot-nox)");
  }
  const TempFile gp(".gp"), log(".log");
  std::ofstream(gp.path()) << script;
  const std::string cmd = "gnuplot " + sh_quote(gp.path()) + " >" + sh_quote(log.path()) + " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::ifstream in(log.path());
    const std::string msg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    throw std::runtime_error("gnuplot failed writing " + png_path + ":\n" + msg);
  }
}

}  // namespace navd::post
