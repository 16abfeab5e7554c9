// What `navtool mon` renders from real NAV and STATUS datagrams (encoded by
// navd's own encoders).
#include "tools/mon/mon_view.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "publish_fixture.h"
#include "runtime/status_report.h"

namespace navd::mon {
namespace {

using testing::HasSubstr;
using testing::Not;

std::string nav_datagram(NavStatus m = NavStatus::Aided) {
  char buf[1024];
  const std::size_t n =
      runtime::encode_nav(test::known_solution(m), test::known_time(), "navd", buf, sizeof buf);
  return std::string(buf, n);
}

std::string status_datagram() {
  runtime::StatusReport r;
  r.mode = NavStatus::Aided;
  r.sensors[0] = {"imu", 200.0, 0.004, 0, false, 0, runtime::kUnknown};
  r.sensors[1] = {"gps", 10.0, 0.08, 3, true, 2, runtime::kUnknown};
  r.n_sensors = 2;
  r.queues[0] = {"imu", 1024, 17, 5};
  r.n_queues = 1;
  r.filter.fused[0] = 120;
  r.filter.gps_late = 4;
  r.daemon = {1.5, 0.9, 5.25, 0.4};
  static char buf[8192];
  return std::string(buf, runtime::encode_status(r, "navd", buf, sizeof buf));
}

TEST(MonView, ScreenShowsModePositionAttitudeSigmasSensorsAndQueues) {
  MonView v;
  ASSERT_TRUE(v.take(nav_datagram().data(), nav_datagram().size()));
  const std::string st = status_datagram();
  ASSERT_TRUE(v.take(st.data(), st.size()));
  const std::string s = v.screen(120);
  EXPECT_THAT(s, HasSubstr("aided"));
  EXPECT_THAT(s, HasSubstr("2026-12-17T06:30:15.250Z"));
  EXPECT_THAT(s, HasSubstr("48.137154000"));
  EXPECT_THAT(s, HasSubstr("-11.575382000"));
  EXPECT_THAT(s, HasSubstr("519.250"));
  EXPECT_THAT(s, HasSubstr("270.000"));   // heading
  EXPECT_THAT(s, HasSubstr("sigma N     0.800 m"));
  EXPECT_THAT(s, HasSubstr("gps"));
  EXPECT_THAT(s, HasSubstr("10.0"));      // gps rate
  EXPECT_THAT(s, HasSubstr("yes"));       // gps stale
  EXPECT_THAT(s, HasSubstr("late 4"));
  EXPECT_THAT(s, HasSubstr("gps_pos 120"));
  EXPECT_THAT(s, HasSubstr("p99 5.250 ms"));
  // The queue line: name, capacity, high-water mark, drops.
  EXPECT_THAT(s, testing::ContainsRegex("imu +1024 +17 +5"));
  for (std::size_t b = 0, e; (e = s.find('\n', b)) != std::string::npos; b = e + 1)
    EXPECT_LE(e - b, 120u);
}

TEST(MonView, NarrowTerminalLinesAreCutAndCounterListsWrapped) {
  MonView v;
  const std::string st = status_datagram();
  v.take(st.data(), st.size());
  const std::string s = v.screen(40);
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) EXPECT_LE(l.size(), 40u) << l;
  // Every measurement type's count is shown, on continuation lines.
  for (const char* t : {"gps_pos 120", "gps_vel 0", "temperature 0", "zupt 0"})
    EXPECT_THAT(s, HasSubstr(t));
  EXPECT_THAT(s, HasSubstr("numerical 0"));
  EXPECT_THAT(s, HasSubstr("imu temp invalid 0"));
}

TEST(MonView, UnknownValuesShowAsDashes) {
  MonView v;
  const std::string n = nav_datagram(NavStatus::Aligning);
  v.take(n.data(), n.size());
  const std::string s = v.screen(100);
  EXPECT_THAT(s, HasSubstr("aligning"));
  EXPECT_THAT(s, testing::ContainsRegex("Latitude +- deg"));
  EXPECT_THAT(s, HasSubstr("(no STATUS datagram yet)"));
}

TEST(MonView, SummaryLineHasTheEssentials) {
  MonView v;
  const std::string n = nav_datagram(), st = status_datagram();
  v.take(n.data(), n.size());
  v.take(st.data(), st.size());
  const std::string s = v.summary();
  EXPECT_EQ(s.find('\n'), std::string::npos);
  EXPECT_THAT(s, HasSubstr("aided lat 48.1371540 lon -11.5753820 h 519.25"));
  EXPECT_THAT(s, HasSubstr("sigma_h 1.00"));
  EXPECT_THAT(s, HasSubstr("imu 200.0Hz gps 10.0Hz(stale)"));
  EXPECT_THAT(s, HasSubstr("drops 5 decode_errors 3"));
}

TEST(MonView, OtherDatagramsAreCountedNotShown) {
  MonView v;
  const std::string gga = "$GNGGA,,,,,,0,,,,M,,M,,*66\r\n";
  EXPECT_FALSE(v.take(gga.data(), gga.size()));
  const std::string tpv = R"({"class":"TPV","mode":3})";
  EXPECT_FALSE(v.take(tpv.data(), tpv.size()));
  EXPECT_EQ(v.other_count(), 2);
  EXPECT_FALSE(v.has_nav());
  EXPECT_THAT(v.screen(80), HasSubstr("other 2"));
}

}  // namespace
}  // namespace navd::mon
