#include "tests/support/van_drive.h"

#include <map>
#include <stdexcept>

#include "tests/support/process.h"
#include "tests/support/temp_dir.h"

namespace navd::test {

const std::string& van_drive_dir(double duration_s) {
  static std::map<double, TempDir> dirs;
  static std::map<double, std::string> paths;
  if (const auto it = paths.find(duration_s); it != paths.end()) return it->second;
  const std::string& dir = dirs[duration_s].path();
  const CommandResult r =
      navtool("sim --scenario van --seed 1 --duration " + std::to_string(duration_s) + " --out " + dir);
  if (r.status != 0) throw std::runtime_error("navtool sim failed: " + r.output);
  return paths[duration_s] = dir;
}

}  // namespace navd::test
