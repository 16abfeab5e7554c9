// Running gnuplot for the tools' PNG plots (navtool eval --plot, navtool
// allan --plot): temporary data files, quoting, the PNG terminal and the
// call itself.
#pragma once

#include <string>

namespace navd::post {

/// A temporary file (navtool-XXXXXX + suffix) removed when this goes out of scope.
class TempFile {
 public:
  explicit TempFile(const char* suffix);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// A string literal for gnuplot: single quotes, a quote doubled.
std::string gp_quote(const std::string& s);

/// The script's first lines: pngcairo (else png) of width x height pixels,
/// output to png_path.
std::string png_terminal(int width, int height, const std::string& png_path);

/// Runs gnuplot on the script. Throws std::runtime_error if gnuplot is not
/// installed (Debian package gnuplot-nox) or fails, with gnuplot's own message.
void run_gnuplot(const std::string& script, const std::string& png_path);

}  // namespace navd::post
