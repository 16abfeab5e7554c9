// navd's systemd unit as installed: `systemd-analyze verify` accepts it, its
// exposure (`systemd-analyze security --offline=true`) is at most 2.5, and
// the sysusers and tmpfiles entries create the user and the recording
// directory in a scratch root. systemd is not PID 1 here: nothing is started.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "tests/systemd/staged_install.h"

namespace navd::test {
namespace {

TEST(SystemdUnit, SystemdAnalyzeVerifyAcceptsTheInstalledUnit) {
  StagedInstall s;
  const std::string unit = read_text(s.path(kUnit));
  EXPECT_NE(unit.find("ExecStart=/usr/sbin/navd --config /etc/navd/navd.toml"), std::string::npos) << unit;
  EXPECT_NE(unit.find("Type=notify"), std::string::npos);
  const CommandResult r = run_command("systemd-analyze verify " + s.unit_for_verify() + " 2>&1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "") << "verify warned";
}

TEST(SystemdUnit, ExposureIsAtMostTwoPointFive) {
  StagedInstall s;
  const CommandResult r =
      run_command("systemd-analyze security --offline=true --no-pager " + s.unit_for_verify() + " 2>&1");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("Overall exposure level for navd\\.service: ([0-9.]+)")))
      << r.output;
  const double exposure = std::stod(m[1]);
  std::cout << "systemd-analyze security --offline=true: exposure " << exposure << "\n";
  EXPECT_LE(exposure, 2.5) << r.output;
}

TEST(SystemdUnit, SysusersAndTmpfilesCreateTheUserAndTheRecordingDirectory) {
  StagedInstall s;
  const std::string root = s.root();
  std::filesystem::create_directories(root + "/etc");
  write_text(root + "/etc/passwd", "root:x:0:0:root:/root:/bin/sh\n");
  write_text(root + "/etc/group", "root:x:0:\ndialout:x:20:\n");
  CommandResult r = run_command("systemd-sysusers --root=" + root + " " + root +
                                "/usr/lib/sysusers.d/navd.conf 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::regex_search(read_text(root + "/etc/passwd"), std::regex("^navd:x:[0-9]+:[0-9]+:.*:/usr/sbin/nologin$",
                                                                            std::regex::multiline)));
  EXPECT_TRUE(std::regex_search(read_text(root + "/etc/group"), std::regex("^dialout:x:20:navd$", std::regex::multiline)));
  r = run_command("systemd-tmpfiles --root=" + root + " --create " + root + "/usr/lib/tmpfiles.d/navd.conf 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::is_directory(root + "/var/log/navd/recordings"));
}

}  // namespace
}  // namespace navd::test
