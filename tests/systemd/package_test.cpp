// The Debian package (`cpack -G DEB`): it builds, `dpkg-deb --contents` lists
// the runtime files and none of the dev component, /etc/navd/navd.toml is a
// conffile, and it installs into a scratch root: `dpkg-deb -x` (dpkg --root
// would run the postinst chrooted, which needs a whole system in the root),
// then the postinst's own steps (sysusers, tmpfiles) on that root and the
// unpacked navd checking the unpacked config.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "tests/systemd/staged_install.h"

namespace navd::test {
namespace {

class DebianPackage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const CommandResult r = run_command("cpack -G DEB --config " NAVD_BINARY_DIR "/CPackConfig.cmake -B " +
                                        dir_->file("out") + " 2>&1");
    ASSERT_EQ(r.status, 0) << r.output;
    for (const auto& e : std::filesystem::directory_iterator(dir_->file("out")))
      if (e.path().extension() == ".deb") deb_ = e.path().string();
    ASSERT_FALSE(deb_.empty()) << r.output;
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;
  static std::string deb_;
};
TempDir* DebianPackage::dir_ = nullptr;
std::string DebianPackage::deb_;

TEST_F(DebianPackage, ListsTheRuntimeFilesAndNothingOfTheDevComponent) {
  const CommandResult r = run_command("dpkg-deb --contents " + deb_);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"./usr/sbin/navd", "./usr/bin/navtool", "./usr/lib/systemd/system/navd.service",
                        "./usr/lib/sysusers.d/navd.conf", "./usr/lib/tmpfiles.d/navd.conf",
                        "./etc/navd/navd.toml", "./usr/share/navd/magnetic/wmm2025.wmm",
                        "./usr/share/navd/magnetic/wmm2025.wmm.cof"})
    EXPECT_TRUE(std::regex_search(r.output, std::regex(std::string(" ") + f + "\n"))) << f << "\n" << r.output;
  EXPECT_EQ(r.output.find("/include/"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(".a\n"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("/cmake/"), std::string::npos) << r.output;
  const CommandResult conf = run_command("dpkg-deb --info " + deb_ + " conffiles");
  EXPECT_EQ(conf.output, "/etc/navd/navd.toml\n");
  const CommandResult name = run_command("dpkg-deb --field " + deb_ + " Package Version");
  EXPECT_EQ(name.output, "Package: navd\nVersion: 0.1.0\n");
}

TEST_F(DebianPackage, InstallsIntoAScratchRoot) {
  const std::string root = dir_->file("root");
  CommandResult r = run_command("dpkg-deb -x " + deb_ + " " + root + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  r = run_command(root + "/usr/sbin/navd --version 2>&1");
  EXPECT_EQ(r.status, 0) << r.output;
  r = run_command(root + "/usr/sbin/navd --check-config " + root + "/etc/navd/navd.toml 2>&1");
  EXPECT_EQ(r.status, 0) << r.output;
  r = run_command(root + "/usr/bin/navtool --help 2>&1");
  EXPECT_NE(r.output.find("replay"), std::string::npos) << r.output;

  std::filesystem::create_directories(root + "/etc");
  write_text(root + "/etc/passwd", "root:x:0:0:root:/root:/bin/sh\n");
  write_text(root + "/etc/group", "root:x:0:\ndialout:x:20:\n");
  r = run_command("systemd-sysusers --root=" + root + " " + root + "/usr/lib/sysusers.d/navd.conf 2>&1 && "
                  "systemd-tmpfiles --root=" + root + " --create " + root + "/usr/lib/tmpfiles.d/navd.conf 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(read_text(root + "/etc/passwd").find("\nnavd:x:"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_directory(root + "/var/log/navd/recordings"));
  const std::string unit = read_text(root + kUnit);
  write_text(root + "/navd.service", std::regex_replace(unit, std::regex(std::string("ExecStart=") + kDaemon),
                                                        "ExecStart=" + root + kDaemon));
  r = run_command("systemd-analyze verify " + root + "/navd.service 2>&1");
  EXPECT_EQ(r.status, 0) << r.output;
}

}  // namespace
}  // namespace navd::test
