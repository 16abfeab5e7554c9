// Set-up files that are unreadable, too large or hostile (issue 14, section
// 5): the config, the calibration and the navlog header each get an error
// that names the file and says why, and reading them stays inside a capped
// address space (tests/support/memory_limit.h), so memory is bounded.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "config/config_loader.h"
#include "drivers/imu/calibration_file.h"
#include "drivers/navlog/navlog_reader.h"
#include "io/imu_csv.h"
#include "io/read_report.h"
#include "tests/support/memory_limit.h"
#include "tests/support/temp_file.h"

namespace navd::test {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

// Whether load(path) throws Error whose what() contains `want`, run under
// the address-space cap: 0 yes, 1 another message (printed), 2 no error.
template <class Error, class Load>
int refuses(const std::string& path, const std::string& want, std::size_t cap, Load load) {
  return run_capped(cap, [&] {
    try {
      load(path);
    } catch (const Error& e) {
      if (std::string(e.what()).find(want) != std::string::npos) return 0;
      std::fprintf(stderr, "message: %s\n", e.what());
      return 1;
    }
    return 2;
  });
}

std::string big_text(std::size_t bytes) {
  const std::string line = "# a comment line that a hostile file repeats to grow it\n";
  std::string s;
  while (s.size() < bytes) s += line;
  return s;
}

void load_config_file(const std::string& p) { load_config(p); }
void load_calibration_file(const std::string& p) { drv::read_calibration(p); }

class HostileFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!kCanCapAddressSpace) GTEST_SKIP() << "AddressSanitizer build: the address space cannot be capped";
  }
};

TEST_F(HostileFiles, ConfigTooLargeIsRefusedBeforeParsing) {
  const std::string path = write_text("big.toml", big_text(3 * kMiB));
  EXPECT_EQ(refuses<ConfigError>(path, path + ": larger than the 1048576-byte limit of a config file",
                                 16 * kMiB, load_config_file), 0);
}

TEST_F(HostileFiles, EndlessConfigIsRefused) {
  EXPECT_EQ(refuses<ConfigError>("/dev/zero", "/dev/zero: larger than the 1048576-byte limit", 16 * kMiB,
                                 load_config_file), 0);
}

TEST_F(HostileFiles, UnreadableConfigSaysWhy) {
  EXPECT_EQ(refuses<ConfigError>(temp_path("missing.toml"), "missing.toml: cannot open: No such file",
                                 16 * kMiB, load_config_file), 0);
  const std::string dir = temp_path("a_directory.toml");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(refuses<ConfigError>(dir, "a_directory.toml: cannot read: Is a directory", 16 * kMiB,
                                 load_config_file), 0);
}

TEST_F(HostileFiles, DeeplyNestedConfigIsRefusedWithItsLine) {
  const std::string path = write_text("deep.toml", "\n[imu]\nrate_hz = " + std::string(200000, '[') + "\n");
  EXPECT_EQ(refuses<ConfigError>(path, path + ":3: ", 64 * kMiB, load_config_file), 0);
}

TEST_F(HostileFiles, HugeConfigArrayStaysBounded) {
  std::string text = "[imu]\nrate_hz = [0";
  while (text.size() < kMiB - 16) text += ",0";
  const std::string path = write_text("array.toml", text + "]\n");
  EXPECT_EQ(refuses<ConfigError>(path, path + ":2: imu.rate_hz: ", 256 * kMiB, load_config_file), 0);
}

TEST_F(HostileFiles, CalibrationTooLargeOrEndlessIsRefused) {
  const std::string path = write_text("big.cal.toml", big_text(3 * kMiB));
  EXPECT_EQ(refuses<drv::CalibrationFileError>(
                path, path + ": larger than the 1048576-byte limit of a calibration file", 16 * kMiB,
                load_calibration_file), 0);
  EXPECT_EQ(refuses<drv::CalibrationFileError>("/dev/zero", "/dev/zero: larger than the 1048576-byte",
                                               16 * kMiB, load_calibration_file), 0);
}

TEST_F(HostileFiles, DeeplyNestedCalibrationIsRefused) {
  const std::string path = write_text("deep.cal.toml", "serial = " + std::string(200000, '{') + "\n");
  EXPECT_EQ(refuses<drv::CalibrationFileError>(path, path + ":1", 64 * kMiB, load_calibration_file), 0);
}

// A navlog whose header's config block claims `claimed` bytes.
std::string navlog_claiming(std::uint32_t claimed) {
  drv::navlog::Header h;
  h.creator = "test";
  std::vector<std::uint8_t> b;
  drv::navlog::encode_header(h, b);
  std::memcpy(b.data() + b.size() - 16, &claimed, 4);  // the config block's length (LE)
  const std::string path = temp_path("claims_" + std::to_string(claimed) + ".navlog");
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()),
                                              static_cast<std::streamsize>(b.size()));
  return path;
}

void open_navlog(const std::string& p) { drv::navlog::NavlogReader::open(p); }

TEST_F(HostileFiles, NavlogHeaderClaimingGigabytesIsRefused) {
  const std::string path = navlog_claiming(0xFFFFFFF0u);
  EXPECT_EQ(refuses<drv::navlog::NavlogError>(
                path, ": config block length 4294967280 exceeds 16777216 bytes (damaged header)",
                16 * kMiB, open_navlog), 0);
}

TEST_F(HostileFiles, NavlogHeaderClaimingMoreThanTheFileIsTruncated) {
  const std::string path = navlog_claiming(16 * kMiB);
  EXPECT_EQ(refuses<drv::navlog::NavlogError>(path, ": truncated header: the file ends after ", 16 * kMiB,
                                              open_navlog), 0);
}

// 16 MiB of newlines after an imu.csv header: the reader reserved one
// sample per line (16 Mi samples, about 2 GiB); it now reserves what rows
// of the file's size could hold, and the file is refused as holding no data
// rows within a 256 MiB cap.
TEST_F(HostileFiles, CsvOfEmptyLinesReservesNoMoreThanItsSizeHolds) {
  const std::string path = write_text("newlines.csv", "t_s,gyro_x_radps,gyro_y_radps,gyro_z_radps,accel_x_mps2,accel_y_mps2,accel_z_mps2\n" + std::string(16 * kMiB, '\n'));
  EXPECT_EQ(refuses<io::FormatError>(path, "no data rows", 256 * kMiB,
                                     [](const std::string& p) { io::read_imu_csv(p); }), 0);
}

}  // namespace
}  // namespace navd::test
