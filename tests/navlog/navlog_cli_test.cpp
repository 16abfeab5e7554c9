// `navtool log info|dump|cut` end to end through the binary, on a recording
// with the shared stream ids (docs/streams): 0 IMU Modbus blocks at 200 Hz,
// 1 GPS serial at 10 Hz, 2 magnetometer CAN frames at 50 Hz, 3 data-ready
// edges at 200 Hz.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "drivers/navlog/navlog_writer.h"
#include "tests/navlog/navlog_test_util.h"
#include "tests/support/process.h"

namespace navd::test {
namespace {

namespace nl = drv::navlog;
using ::testing::HasSubstr;
using ::testing::Not;

using Result = CommandResult;

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

constexpr std::int64_t kT0 = 5'000'000'000;  // first record, monotonic ns
constexpr std::int64_t kMs = 1'000'000;
const char* const kNmea =
    "$GPGGA,123519,4807.0380000,N,01131.0000000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n";

// Two seconds, in time order.
std::vector<OwnedRecord> drive() {
  std::vector<OwnedRecord> v;
  for (std::int64_t ms = 0; ms < 2000; ms += 5) {
    const std::int64_t t = kT0 + ms * kMs;
    v.push_back(gpio(3, t, 17, true));
    v.push_back(modbus(0, t + kMs, 120, static_cast<std::uint16_t>(ms)));
    if (ms % 20 == 0) v.push_back(can(2, t + 2 * kMs, 0x321, 8));
    if (ms % 100 == 0) v.push_back(serial(1, t + 3 * kMs, kNmea));
  }
  return v;
}

class NavlogCli : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = dir_.file("raw.navlog");
    write_bytes(path_, encode_file(test_header(), records_));
  }
  TempDir dir_;
  std::string path_;
  const std::vector<OwnedRecord> records_ = drive();
};

TEST_F(NavlogCli, InfoPrintsHeaderStreamsAndTail) {
  const Result r = navtool("log info " + path_);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("navlog version 1"));
  EXPECT_THAT(r.output, HasSubstr("by \"navlog test\""));
  EXPECT_THAT(r.output,
              HasSubstr("config: " + std::to_string(test_header().config_toml.size()) +
                        " bytes, calibration: " +
                        std::to_string(test_header().calibration_toml.size()) + " bytes"));
  // stream kind records bytes first_s last_s rate_Hz
  const std::regex imu(
      R"(\n\s+0\s+modbus\s+400\s+97600\s+5\.001000000\s+6\.996000000\s+200\.000\n)");
  const std::regex gps("\\n\\s+1\\s+serial\\s+20\\s+" + std::to_string(20 * std::strlen(kNmea)) +
                       R"(\s+5\.003000000\s+6\.903000000\s+10\.000\n)");
  const std::regex mag(R"(\n\s+2\s+can\s+100\s+1400\s+5\.002000000\s+6\.982000000\s+50\.000\n)");
  const std::regex drdy(R"(\n\s+3\s+gpio\s+400\s+2000\s+5\.000000000\s+6\.995000000\s+200\.000\n)");
  for (const auto* re : {&imu, &gps, &mag, &drdy})
    EXPECT_TRUE(std::regex_search(r.output, *re)) << r.output;
  EXPECT_THAT(r.output, HasSubstr("records: 920, damaged: 0 stretches (0 bytes)"));
  EXPECT_THAT(r.output, HasSubstr("tail: clean (" +
                                  std::to_string(std::filesystem::file_size(path_)) + " bytes)"));
}

TEST_F(NavlogCli, InfoSaysWhereTheTailWasTorn) {
  std::vector<std::size_t> ends;
  auto bytes = encode_file(test_header(), records_, &ends);
  bytes.resize(bytes.size() - 3);
  write_bytes(path_, bytes);
  const Result r = navtool("log info " + path_);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("records: 919,"));
  EXPECT_THAT(r.output,
              HasSubstr("tail: torn at offset " + std::to_string(ends[ends.size() - 2]) + ", " +
                        std::to_string(bytes.size() - ends[ends.size() - 2]) + " bytes lost"));
}

TEST_F(NavlogCli, DumpDecodesEveryKind) {
  const Result r = navtool("log dump " + path_ + " --limit 5");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto l = lines(r.output);
  ASSERT_EQ(l.size(), 5u) << r.output;
  EXPECT_EQ(l[0], "5.000000000 +0.000000 stream=3 gpio len=5 line=17 rising");
  EXPECT_THAT(
      l[1],
      HasSubstr(
          "5.001000000 +0.001000 stream=0 modbus len=244 fn=4 unit=1 addr=2 n=120: 0 257 514 "));
  EXPECT_EQ(l[2],
            "5.002000000 +0.002000 stream=2 can len=14 id=0x321 std dlc=8 flags=0x00: a0 a1 a2 a3 "
            "a4 a5 a6 a7");
  EXPECT_EQ(
      l[3],
      "5.003000000 +0.003000 stream=1 serial len=" + std::to_string(std::strlen(kNmea)) + " \"" +
          "$GPGGA,123519,4807.0380000,N,01131.0000000,E,1,08,0.9,545.4,M,46.9,M,,*47\\r\\n\"");
}

TEST_F(NavlogCli, DumpOneStreamInHex) {
  const Result r = navtool("log dump " + path_ + " --stream 2 --hex");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto l = lines(r.output);
  ASSERT_EQ(l.size(), 100u);
  for (const auto& line : l)
    EXPECT_THAT(line, HasSubstr("stream=2 can len=14 21 03 00 00 08 00 a0 a1"));
}

TEST_F(NavlogCli, DumpPrintsTheHeaderTexts) {
  const Result config = navtool("log dump " + path_ + " --config");
  ASSERT_EQ(config.status, 0);
  EXPECT_EQ(config.output, test_header().config_toml);
  const Result cal = navtool("log dump " + path_ + " --calibration");
  ASSERT_EQ(cal.status, 0);
  EXPECT_EQ(cal.output, test_header().calibration_toml);
}

TEST_F(NavlogCli, DumpReportsDamageWithItsOffset) {
  std::vector<std::size_t> ends;
  auto bytes = encode_file(test_header(), records_, &ends);
  bytes[ends[10] + 20] ^= 0x04;
  write_bytes(path_, bytes);
  const Result r = navtool("log dump " + path_);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(lines(r.output).size(), records_.size());  // one lost, one line of report
  EXPECT_THAT(r.output, HasSubstr(path_ + ": offset " + std::to_string(ends[10]) + ": " +
                                  std::to_string(ends[11] - ends[10]) + " damaged bytes skipped"));
}

// Selected by time after the first record, [from, to), and by stream; the
// data-ready edges fall exactly on both bounds.
TEST_F(NavlogCli, CutByTimeAndStream) {
  const std::string out = dir_.file("cut.navlog");
  const Result r =
      navtool("log cut " + path_ + " --out " + out + " --from-s 0.5 --to-s 1.25 --stream 0,1,3");
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<OwnedRecord> expected;
  for (const OwnedRecord& rec : records_) {
    const std::int64_t rel = rec.t_ns - kT0;
    if (rel >= 500 * kMs && rel < 1250 * kMs && rec.stream != 2) expected.push_back(rec);
  }
  EXPECT_THAT(r.output,
              HasSubstr(out + ": " + std::to_string(expected.size()) + " of 920 records"));
  nl::NavlogReader rd = nl::NavlogReader::open(out);
  EXPECT_EQ(read_all(rd), expected);
  EXPECT_EQ(rd.header().config_toml, test_header().config_toml);
  EXPECT_EQ(rd.header().calibration_toml, test_header().calibration_toml);
  EXPECT_EQ(rd.header().created_unix_ns, test_header().created_unix_ns);
  EXPECT_FALSE(rd.tail().torn);

  std::set<int> streams;
  for (const auto& rec : expected) streams.insert(rec.stream);
  EXPECT_EQ(streams, (std::set<int>{0, 1, 3}));
  EXPECT_EQ(expected.front().t_ns, kT0 + 500 * kMs);
  const Result info = navtool("log info " + out);
  EXPECT_THAT(info.output, HasSubstr("records: " + std::to_string(expected.size()) + ","));
}

TEST_F(NavlogCli, CutWithoutSelectionCopiesEveryRecord) {
  const std::string out = dir_.file("all.navlog");
  ASSERT_EQ(navtool("log cut " + path_ + " --out " + out).status, 0);
  EXPECT_EQ(read_bytes(out), read_bytes(path_));
}

TEST_F(NavlogCli, CutRefusesToOverwriteItsInput) {
  const Result r = navtool("log cut " + path_ + " --out " + path_);
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("would overwrite the input"));
  EXPECT_EQ(read_bytes(path_), encode_file(test_header(), records_));
}

TEST_F(NavlogCli, ErrorsNameTheFileAndOffset) {
  const std::string csv = dir_.file("gps.csv");
  write_bytes(csv, {'t', '_', 's', '\n'});
  const Result bad = navtool("log info " + csv);
  EXPECT_EQ(bad.status, 1);
  EXPECT_THAT(bad.output, HasSubstr(csv + ": offset 0: not a navlog file"));
  const Result missing = navtool("log dump " + dir_.file("missing.navlog"));
  EXPECT_EQ(missing.status, 1);
  EXPECT_THAT(missing.output, HasSubstr(dir_.file("missing.navlog") + ": offset 0: cannot open"));
  EXPECT_THAT(missing.output, Not(HasSubstr("terminate")));
}

}  // namespace
}  // namespace navd::test
