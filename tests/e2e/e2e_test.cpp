// End to end: `navtool sim` writes a van drive, `navtool replay` plays it at
// its recorded pace (GPS bytes on a pty, the ADC card and the fluxgate module
// over Modbus TCP on 127.0.0.1), navd live processes it, and what navd
// publishes over UDP is judged: the NAV stream against the truth, the NMEA
// stream sentence by sentence, the systemd notifications, and the stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <regex>

#include "tests/accuracy/van_targets.h"
#include "tests/e2e/live_drive.h"
#include "tests/replay/simulated_drive.h"

namespace navd::test {
namespace {

// 150 s of the van drive: 60 s at rest (the alignment), moving off, the
// first left circle, the run up to 15 m/s and the hill. Judged from 120 s, as
// the accuracy targets are (tests/accuracy/van_targets.h).
constexpr double kDuration_s = 150.0, kFrom_s = 120.0;

double allowed(std::size_t component) { return kVanTargets[component] + kRealTimeSlack[component / 3]; }

// One NMEA 0183 sentence: $, talker and type, fields, *, two hex digits of
// the XOR of everything between $ and *, CR LF; at most 82 characters.
struct Sentence {
  std::string type;
  bool ok = false;
  std::string why;
};

Sentence check_sentence(const std::string& s) {
  static const std::regex form("^\\$(GN)([A-Z]{3}),([^*$\r\n]*)\\*([0-9A-F]{2})\r\n$");
  Sentence r;
  std::smatch m;
  if (!std::regex_match(s, m, form)) return {"", false, "malformed: " + s};
  r.type = m[2];
  if (s.size() > 82) return {r.type, false, "longer than 82 characters: " + s};
  unsigned x = 0;
  for (std::size_t i = 1; s[i] != '*'; ++i) x ^= static_cast<unsigned char>(s[i]);
  if (x != std::stoul(m[4].str(), nullptr, 16)) return {r.type, false, "checksum: " + s};
  r.ok = true;
  return r;
}

std::vector<std::string> sentences(const std::string& datagram) {
  std::vector<std::string> out;
  for (std::size_t b = 0, e; b < datagram.size(); b = e + 2) {
    e = datagram.find("\r\n", b);
    if (e == std::string::npos) {
      out.push_back(datagram.substr(b));  // no CR LF: malformed
      break;
    }
    out.push_back(datagram.substr(b, e + 2 - b));
  }
  return out;
}

TEST(EndToEnd, NavdLiveOnTheReplayedVanDriveMeetsTheAccuracyTargetsAndStopsCleanly) {
  SimulatedDrive drive(kDuration_s, "[raw]\nmag_frames = \"modbus\"\n");
  TempDir dir;
  LiveDrive live(dir, drive.file("drive"));
  ASSERT_TRUE(live.notify().wait_for("READY=1", 10.0)) << live.notify().got() << live.navd().log();
  std::string report;
  ASSERT_EQ(live.wait_replay(kDuration_s + 30.0, &report), 0) << report;
  std::cout << report;
  ASSERT_TRUE(live.navd().running()) << live.navd().log();
  // WATCHDOG=1 from the filter thread's loop, every half of WATCHDOG_USEC
  // (2 s), all along the drive.
  EXPECT_GE(pings(live.notify().got()), static_cast<std::size_t>(0.9 * kDuration_s)) << live.notify().got();

  const double stop_s = live.navd().stop(SIGTERM);
  EXPECT_TRUE(live.navd().exited_cleanly()) << live.navd().wait_status() << live.navd().log();
  EXPECT_LT(stop_s, 1.0);
  EXPECT_TRUE(live.notify().wait_for("STOPPING=1", 1.0)) << live.notify().got();
  std::cout << "navd stopped " << stop_s * 1e3 << " ms after SIGTERM\n";

  // The NAV stream against the truth.
  const std::vector<Datagram> json = live.udp().json();
  const post::EvalResult e = evaluate_nav(json, drive.file("drive"), live.clock_offset_s(), kFrom_s);
  std::cout << post::format_table(e);
  for (std::size_t i = 0; i < 9; ++i)
    EXPECT_LE(e.stats[i].rms, allowed(i)) << post::error_component_names()[i] << " RMS";
  // 10 Hz from 120 s to the end, but for the datagrams the kernel may lose.
  EXPECT_GE(e.epochs.size(), static_cast<std::size_t>(0.98 * 10 * (kDuration_s - kFrom_s)));
  const std::vector<Received> nav = of_class(json, "NAV");
  ASSERT_FALSE(nav.empty());
  EXPECT_EQ(nav.back().j.value("navd_mode", ""), "aided");

  const std::vector<Received> status = of_class(json, "STATUS");
  ASSERT_FALSE(status.empty());
  const nlohmann::json& last = status.back().j;
  for (const char* q : {"imu", "gps", "mag"}) EXPECT_EQ(queue(last, q).value("drops", -1), 0) << q;
  EXPECT_EQ(last["filter"].value("numerical_faults", -1), 0);
  EXPECT_GT(last["filter"]["fused"].value("gps_pos", 0), static_cast<int>(0.9 * 10 * (kDuration_s - 20.0)));
  // How long a NAV datagram took from its solution's time (the newest IMU
  // sample's scan start) to the listener: for the record, not judged here.
  std::vector<double> delay_ms;
  for (const Received& r : nav) delay_ms.push_back(r.t_rx_ns * 1e-6 - r.j.value("t_mono_s", 0.0) * 1e3);
  std::sort(delay_ms.begin(), delay_ms.end());
  std::cout << "NAV received after its solution time: median " << delay_ms[delay_ms.size() / 2] << " ms, p99 "
            << delay_ms[static_cast<std::size_t>(0.99 * (delay_ms.size() - 1))] << " ms\n";
  EXPECT_GT(last["filter"]["fused"].value("mag", 0), 0);

  // The NMEA stream: well formed, valid checksums, every sentence once aided.
  const std::vector<Datagram> nmea = live.udp().nmea();
  EXPECT_GE(nmea.size(), static_cast<std::size_t>(0.9 * (kDuration_s - 20.0)));
  std::map<std::string, int> types;
  std::size_t checked = 0;
  for (const Datagram& d : nmea)
    for (const std::string& s : sentences(d.bytes)) {
      const Sentence c = check_sentence(s);
      EXPECT_TRUE(c.ok) << c.why;
      ++types[c.type];
      ++checked;
    }
  for (const char* t : {"GGA", "RMC", "VTG", "HDT", "GST"}) EXPECT_GT(types[t], kDuration_s / 2) << t;
  std::cout << checked << " NMEA sentences in " << nmea.size() << " datagrams, all well formed\n";
}

}  // namespace
}  // namespace navd::test
