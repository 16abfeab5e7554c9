// `navd --replay` runs the daemon's filter-thread code fed from a recording:
// the same bytes as `navtool run --log` (one feeding loop, one merge), and a
// run's solution file is a fixed function of its inputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/file_bytes.h"
#include "tests/support/process.h"
#include "tests/support/temp_dir.h"
#include "tests/support/van_drive.h"

namespace navd::test {
namespace {

TEST(NavdReplay, WritesTheSameSolutionFileAsNavtoolRunLog) {
  const std::string& van = van_drive_dir();
  TempDir out;
  const std::string cfg = van + "/navd.toml", log = van + "/raw.navlog";
  const CommandResult d = navd("--config " + cfg + " --replay " + log + " --output " + out.file("a.csv"));
  ASSERT_EQ(d.status, 0) << d.output;
  const CommandResult t = navtool("run --config " + cfg + " --log " + log + " --out " + out.file("b.csv"));
  ASSERT_EQ(t.status, 0) << t.output;
  const std::string a = read_file(out.file("a.csv")), b = read_file(out.file("b.csv"));
  ASSERT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "navd --replay and navtool run --log differ";
  EXPECT_NE(d.output.find("solutions: "), std::string::npos) << d.output;
}

TEST(NavdReplay, SolutionFileIsTheRecordedChecksum) {
  const std::string& van = van_drive_dir();
  TempDir out;
  // The config and its calibration beside each other in the working directory.
  for (const char* f : {"navd.toml", "calibration.toml"}) std::filesystem::copy_file(van + "/" + f, out.file(f));
  const CommandResult r = run_command("cd " + out.path() + " && " + NAVD_BINARY_DIR +
                                      "/daemon/navd --config navd.toml --replay " + van +
                                      "/raw.navlog --output a.csv 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  std::string s = read_file(out.file("a.csv"));
  s = s.substr(s.find('\n') + 1);  // the comment names the recording's temporary directory
  EXPECT_EQ(fnv1a(s), 2882474932510752900ull) << "checksum of the 120 s van drive's solution.csv changed: " << fnv1a(s);
}

TEST(NavdReplay, UnknownRecordingIsAnErrorNamingIt) {
  const CommandResult d = navd("--config " + van_drive_dir() + "/navd.toml --replay /nonexistent.navlog");
  EXPECT_EQ(d.status, 1);
  EXPECT_NE(d.output.find("/nonexistent.navlog"), std::string::npos) << d.output;
}

}  // namespace
}  // namespace navd::test
