// `cmake --install` of navd's runtime component into a private root
// (DESTDIR), as the tests of the unit and the package look at it.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "tests/support/process.h"
#include "tests/support/temp_dir.h"

namespace navd::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

/// The install prefix and config path the build's unit names.
constexpr const char* kUnit = "/usr/lib/systemd/system/navd.service";
constexpr const char* kDaemon = "/usr/sbin/navd";

class StagedInstall {
 public:
  StagedInstall() {
    const CommandResult r = run_command("DESTDIR=" + root() + " cmake --install " NAVD_BINARY_DIR
                                        " --component runtime 2>&1");
    if (r.status != 0) ADD_FAILURE() << r.output;
  }
  std::string root() const { return dir_.file("root"); }
  std::string path(const std::string& abs) const { return root() + abs; }
  std::string file(const std::string& name) const { return dir_.file(name); }

  /// The installed unit with its ExecStart pointed at the staged navd
  /// (systemd-analyze verify checks that the binary exists, and the real
  /// /usr/sbin/navd does not on a build machine).
  std::string unit_for_verify() const {
    const std::string unit = read_text(path(kUnit));
    const std::string out = file("navd.service");
    write_text(out, std::regex_replace(unit, std::regex(std::string("ExecStart=") + kDaemon),
                                       "ExecStart=" + path(kDaemon)));
    return out;
  }

 private:
  TempDir dir_;
};

}  // namespace navd::test
