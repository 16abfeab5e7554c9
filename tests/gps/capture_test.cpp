// `navtool decode` on the captures of tests/data/gps: each prints exactly
// the JSON lines beside it (written by tests/data/gps/make_captures.py,
// which computes them independently of navd), and an unreadable file is a
// clear error.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/process.h"

namespace navd::test {
namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Result decode(const std::string& args) {
  // One file per process and call: ctest runs the cases in parallel.
  static int calls = 0;
  const std::string err = ::testing::TempDir() + "navtool_decode_stderr_" +
                          std::to_string(::getpid()) + "_" + std::to_string(calls++) + ".txt";
  const std::string cmd =
      std::string(NAVD_BINARY_DIR) + "/tools/navtool decode " + args + " 2>" + err;
  const CommandResult c = run_command(cmd);
  Result r{c.status, c.output, slurp(err)};
  std::remove(err.c_str());
  return r;
}

std::string data(const std::string& name) {
  return std::string(NAVD_TEST_DATA_DIR) + "/gps/" + name;
}

class Capture : public ::testing::TestWithParam<const char*> {};

TEST_P(Capture, PrintsTheExpectedEpochs) {
  const Result r = decode(data(GetParam()));
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string expected = slurp(data(std::string(GetParam()) + ".json"));
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(r.out, expected);
  EXPECT_NE(r.err.find("garbage bytes"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Gps, Capture,
                         ::testing::Values("nmea_survey.nmea", "ubx_navpvt.ubx",
                                           "novatel_bestxyzb.gps", "mixed.bin"),
                         [](const auto& p) {
                           std::string n = p.param;
                           for (char& c : n) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

TEST(CaptureCounters, NmeaSurveyCountsTheCorruptedSentenceAndTheCutOne) {
  const Result r = decode(data("nmea_survey.nmea"));
  EXPECT_NE(r.err.find("3 epochs; packets: nmea 14,"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("checksum errors 1,"), std::string::npos) << r.err;
}

TEST(CaptureProtocol, RestrictingToNmeaKeepsOnlyTheNmeaEpochs) {
  const Result r = decode("--protocol nmea " + data("mixed.bin"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, slurp(data("mixed.bin.nmea.json")));
}

TEST(CaptureErrors, UnreadableFileIsAClearError) {
  const Result r = decode(data("no_such_capture.bin"));
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("cannot read"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no_such_capture.bin"), std::string::npos) << r.err;
}

TEST(CaptureErrors, LogThatIsNotANavlogIsAClearError) {
  const Result r = decode("--log " + data("mixed.bin"));
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("not a navlog"), std::string::npos) << r.err;
}

TEST(CaptureSummary, CountsEachTypeAndWhatWasNotUsed) {
  const Result r = decode(data("ubx_navpvt.ubx"));
  EXPECT_NE(r.err.find("by type (used/not used): NAV-PVT 4/0 UBX 0A-04 0/1"), std::string::npos)
      << r.err;
}

TEST(CaptureErrors, UnknownProtocolIsRefused) {
  const Result r = decode("--protocol sirf " + data("mixed.bin"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("protocol"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace navd::test
