// navd live as a process, against real devices: the van drive played by
// `navtool replay` over ptys (GPS, fluxgate) and a Modbus TCP server on
// 127.0.0.1 (the ADC card), navd's UDP streams received on 127.0.0.1.
//   - recording: the recorder writes a navlog that `navd --replay` processes;
//     STATUS shows the recorder, the per-sensor rates and ages and the
//     daemon's figures; the state file is written at stop and warm-starts
//     the next run;
//   - SIGHUP: a new NAV rate in the file changes the datagram rate; a bad
//     file is logged with file:line: key and the old rate stays;
//   - the free-space guard stops recording with its state in STATUS while
//     navigation goes on;
//   - real-time settings: SCHED_FIFO and the affinity as configured, read
//     back from /proc; refusals logged once, navd runs on.
#include <fcntl.h>
#include <pty.h>
#include <signal.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <string>
#include <thread>

#include "config/config_loader.h"
#include "drivers/navlog/navlog_reader.h"
#include "runtime/state_file.h"
#include "tests/daemon/replay_rig.h"
#include "tests/publish/udp_socket.h"
#include "tests/support/file_bytes.h"
#include "tests/support/process.h"
#include "tests/support/temp_dir.h"
#include "tests/support/van_drive.h"

namespace navd::test {
namespace {

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

std::string recorded_file(const std::string& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".navlog") return e.path().string();
  return "";
}

TEST(NavdRecorder, LiveRunRecordsANavlogThatReplaysAndStatusReportsItAndTheSensors) {
  ReplayRig rig;
  rig.cfg.daemon.recording.enabled = true;
  rig.cfg.daemon.recording.flush_interval_s = 0.5;
  rig.cfg.daemon.recording.min_free_bytes = 0;
  rig.start_navd();
  ASSERT_FALSE(rig.wait_for_navigation(60.0).empty()) << read_file(rig.log());
  std::this_thread::sleep_for(std::chrono::seconds(4));
  const json s = rig.next_status();
  ASSERT_FALSE(s.is_null()) << read_file(rig.log());
  EXPECT_EQ(s["navd_schema"], 2);
  // The recorder.
  const json& rec = s["recorder"];
  EXPECT_EQ(rec["state"], "recording") << s.dump();
  EXPECT_EQ(rec["file"].get<std::string>(), recorded_file(rig.dir.path()));
  EXPECT_GT(rec["bytes"].get<std::int64_t>(), 100000);
  EXPECT_EQ(rec["drops"], 0);
  // The sensors: measured rates and ages (the card read at its poll rate, 200 Hz of scans).
  ASSERT_EQ(s["sensors"].size(), 3u) << s.dump();
  const double imu_rate = s["sensors"][0]["rate_hz"], gps_rate = s["sensors"][1]["rate_hz"];
  EXPECT_NEAR(imu_rate, rig.cfg.filter.imu.rate_hz, 0.2 * rig.cfg.filter.imu.rate_hz) << s.dump();
  EXPECT_NEAR(gps_rate, 10.0, 3.0) << s.dump();
  for (const json& sensor : s["sensors"]) {
    EXPECT_LT(sensor["age_s"].get<double>(), 0.5) << sensor.dump();
    EXPECT_EQ(sensor["stale"], false) << sensor.dump();
  }
  // The daemon's figures.
  const json& d = s["daemon"];
  for (const char* k : {"cpu_percent", "latency_p50_ms", "latency_p99_ms", "tick_jitter_p50_ms", "tick_jitter_p99_ms"})
    EXPECT_TRUE(d[k].is_number()) << k << ": " << d.dump();
  EXPECT_GT(d["cpu_percent"].get<double>(), 0.0);
  EXPECT_LT(d["latency_p50_ms"].get<double>(), 20.0);
  // GPS time in NAV.
  const json n = rig.wait_for_navigation(2.0);
  ASSERT_TRUE(n["time"].is_string()) << n.dump();
  EXPECT_EQ(n["time"].get<std::string>().size(), 24u) << n.dump();
  EXPECT_EQ(n["leapseconds"], 18);

  double stop_s = 0.0;
  EXPECT_EQ(stop(rig.navd(), &stop_s), 0) << read_file(rig.log());
  EXPECT_LT(stop_s, 1.0);
  // The state file is written at stop and holds the run's sensor errors.
  const runtime::StateFileLoad state = runtime::load_state_file(rig.cfg.daemon.state.file,
                                                                StateLayout(rig.cfg.filter.states), 1.0);
  EXPECT_TRUE(state.errors) << state.problem;

  // The recording replays.
  const std::string navlog = recorded_file(rig.dir.path());
  const CommandResult r = navd("--config " + rig.config() + " --replay " + navlog + " --output " + rig.dir.file("a.csv"));
  EXPECT_EQ(r.status, 0) << r.output;
  const std::smatch m = [&] {
    std::smatch x;
    std::regex_search(r.output, x, std::regex("solutions: ([0-9]+)"));
    return x;
  }();
  ASSERT_FALSE(m.empty()) << r.output;
  EXPECT_GT(std::stoi(m[1]), 30) << r.output;

  // The next run starts warm from the state file.
  rig.start_navd();
  EXPECT_FALSE(rig.wait_for_navigation(60.0).empty()) << read_file(rig.log());
  EXPECT_EQ(stop(rig.navd()), 0);
  EXPECT_NE(read_file(rig.log()).find("<6>navd: state file " + rig.cfg.daemon.state.file + ": warm start from"),
            std::string::npos)
      << read_file(rig.log());
}

TEST(NavdSighup, NewNavRateAndLogLevelTakeEffectAndABadFileKeepsTheOldSettings) {
  ReplayRig rig;
  std::ofstream(rig.cfg.daemon.state.file) << "navd-state 1\nstates 6\nbias_ax_mps2 zz\n";  // corrupt
  rig.start_navd();
  ASSERT_FALSE(rig.wait_for_navigation(60.0).empty()) << read_file(rig.log());
  const int at_10hz = rig.count_nav(3.0);
  EXPECT_NEAR(at_10hz, 30, 4);

  // At level warning, this reload's own info line is not logged.
  rig.cfg.output.udp.nav.rate_hz = 2.0;
  rig.cfg.daemon.log_level = LogLevel::Warning;
  rig.write_config();
  kill(rig.navd(), SIGHUP);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  rig.drain_nav();
  const int at_2hz = rig.count_nav(3.0);
  EXPECT_NEAR(at_2hz, 6, 2) << read_file(rig.log());

  // A bad file: reported with file:line: key, and the 2 Hz stay.
  std::string bad = to_toml(rig.cfg);
  bad = std::regex_replace(bad, std::regex("\\[output\\.udp\\.nav\\]\n"), "[output.udp.nav]\nrate_hzz = 50.0\n");
  std::ofstream(rig.config()) << bad;
  const int line = [&] {
    std::istringstream in(bad);
    std::string l;
    for (int i = 1; std::getline(in, l); ++i)
      if (l.rfind("rate_hzz", 0) == 0) return i;
    return 0;
  }();
  kill(rig.navd(), SIGHUP);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  rig.drain_nav();
  EXPECT_NEAR(rig.count_nav(3.0), 6, 2);
  const std::string log = read_file(rig.log());
  EXPECT_NE(log.find("<3>navd: SIGHUP: " + rig.config() + ":" + std::to_string(line) +
                     ": output.udp.nav.rate_hzz: unknown key"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("the old settings stay"), std::string::npos) << log;
  // The corrupt state file was reported and ignored: a cold start.
  EXPECT_NE(log.find("<4>navd: state file " + rig.cfg.daemon.state.file + ": line 3:"), std::string::npos) << log;

  // Back to level info: this reload's line is logged, the first one's was not.
  rig.cfg.daemon.log_level = LogLevel::Info;
  rig.write_config();
  kill(rig.navd(), SIGHUP);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(stop(rig.navd()), 0);
  const std::string all = read_file(rig.log());
  const std::regex reloaded("<6>navd: SIGHUP: reloaded");
  EXPECT_EQ(std::distance(std::sregex_iterator(all.begin(), all.end(), reloaded), std::sregex_iterator()), 1) << all;
}

TEST(NavdRecorder, FilesRotateAtTheirSizeAndEachOneReadsBackWhole) {
  ReplayRig rig;
  rig.cfg.daemon.recording.enabled = true;
  rig.cfg.daemon.recording.flush_interval_s = 0.2;
  rig.cfg.daemon.recording.min_free_bytes = 0;
  rig.cfg.daemon.recording.max_file_bytes = 64 * 1024;
  rig.start_navd();
  ASSERT_FALSE(rig.wait_for_navigation(60.0).empty()) << read_file(rig.log());
  json s;
  for (const auto end = Clock::now() + std::chrono::seconds(30); Clock::now() < end;) {
    s = rig.next_status();
    if (s["recorder"].value("rotations", 0) >= 3) break;
  }
  EXPECT_GE(s["recorder"].value("rotations", 0), 3) << s.dump();
  EXPECT_EQ(s["recorder"]["drops"], 0) << s.dump();
  EXPECT_EQ(stop(rig.navd()), 0) << read_file(rig.log());
  // One file a rotation and the one open at the stop, none far over its size
  // (a rotation comes at the next flush, 0.2 s of records later), each a
  // whole navlog: its header, every record verified, no torn tail.
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(rig.dir.path()))
    if (e.path().extension() == ".navlog") files.push_back(e.path().string());
  EXPECT_GE(files.size(), static_cast<std::size_t>(s["recorder"].value("rotations", 0)) + 1);
  for (const std::string& f : files) {
    EXPECT_LT(std::filesystem::file_size(f), 2 * 64 * 1024) << f;
    drv::navlog::NavlogReader r = drv::navlog::NavlogReader::open(f);
    drv::RawRecord rec;
    while (r.next(rec)) {
    }
    EXPECT_GT(r.stats().records, 0u) << f;
    EXPECT_EQ(r.stats().bad_regions, 0u) << f;
    EXPECT_FALSE(r.tail().torn) << f;
  }
}

// kill -9 in the middle of recording (issue 14, section 4), at random
// moments: every record that reached the file before the kill reads back
// verified, in one piece: the header, the records and at most a torn tail
// make up the file, with no damaged region. NAVD_KILL_RUNS sets the number of
// kills (default 6; scripts/kill9 runs 100), NAVD_KILL_SEED the moments'
// seed (default 14).
int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

TEST(NavdRecorder, KillNineAtRandomMomentsLosesNoRecordThatReachedTheFile) {
  ReplayRig rig;
  rig.cfg.daemon.recording.enabled = true;
  rig.cfg.daemon.recording.flush_interval_s = 0.2;
  rig.cfg.daemon.recording.min_free_bytes = 0;
  const int runs = env_int("NAVD_KILL_RUNS", 6);
  const int seed = env_int("NAVD_KILL_SEED", 14);
  std::mt19937 rng(static_cast<std::mt19937::result_type>(seed));
  std::uniform_real_distribution<double> moment_s(0.05, 2.5);
  int with_records = 0, torn = 0, header_only = 0;
  std::uint64_t records = 0;
  for (int k = 0; k < runs; ++k) {
    const std::string dir = rig.dir.file("kill" + std::to_string(k));
    std::filesystem::create_directory(dir);
    rig.cfg.daemon.recording.directory = dir;
    const double after_s = moment_s(rng);
    rig.start_navd();
    std::this_thread::sleep_for(std::chrono::duration<double>(after_s));
    ASSERT_TRUE(running(rig.navd())) << "run " << k << ": navd ended before the kill\n" << read_file(rig.log());
    ASSERT_EQ(kill(rig.navd(), SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(rig.navd(), &status, 0), rig.navd());
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    const std::string file = recorded_file(dir);
    if (file.empty()) continue;  // killed before the recorder opened its file
    const std::uint64_t size = std::filesystem::file_size(file);
    if (size == 0) continue;  // before the header's one write
    SCOPED_TRACE("run " + std::to_string(k) + ", killed " + std::to_string(after_s) + " s after the start: " + file);
    drv::navlog::NavlogReader r = drv::navlog::NavlogReader::open(file);
    drv::RawRecord rec;
    while (r.next(rec)) {
    }
    EXPECT_EQ(r.stats().bad_regions, 0u);
    EXPECT_EQ(r.stats().bytes_skipped, 0u);
    header_only += size == r.header_bytes();  // killed before the first flush: no record had reached it
    torn += r.tail().torn;
    records += r.stats().records;
    with_records += r.stats().records > 0;
  }
  std::printf("[ kill -9 ] %d kills (seed %d): %d files with records, %d with the header alone, %llu records read "
              "back, %d torn tails\n",
              runs, seed, with_records, header_only, static_cast<unsigned long long>(records), torn);
  EXPECT_GE(with_records, runs / 2) << "most kills come after records were written";
}

// navd's sockets of the network (issue 14, section 5): UDP sockets that only
// send, and no listening TCP socket. Datagrams sent to each of navd's UDP
// ports stay unread in its receive queue (navd has no receive path), and
// STATUS goes on at its rate.
struct ProcSocket {
  std::string local;     // hex address:port
  int state = 0;         // 0x07 UDP unconnected, 0x0A TCP listen
  std::uint64_t rx_queue = 0;
};

std::map<std::string, ProcSocket> proc_sockets(const std::string& table) {
  std::map<std::string, ProcSocket> out;  // by inode
  std::istringstream in(read_file("/proc/net/" + table));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string sl, local, remote, st, queues, tr, retr, uid, timeout, inode;
    f >> sl >> local >> remote >> st >> queues >> tr >> retr >> uid >> timeout >> inode;
    ProcSocket p;
    p.local = local;
    p.state = std::stoi(st, nullptr, 16);
    p.rx_queue = std::stoull(queues.substr(queues.find(':') + 1), nullptr, 16);
    out[inode] = p;
  }
  return out;
}

std::vector<std::string> socket_inodes(pid_t pid) {
  std::vector<std::string> v;
  for (const auto& e : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/fd")) {
    std::error_code ec;
    const std::string target = std::filesystem::read_symlink(e.path(), ec).string();
    if (target.rfind("socket:[", 0) == 0) v.push_back(target.substr(8, target.size() - 9));
  }
  return v;
}

TEST(NavdNetwork, UdpSocketsOnlySendAndNothingListens) {
  ReplayRig rig;
  rig.start_navd();
  ASSERT_FALSE(rig.next_status().is_null()) << read_file(rig.log());  // the socket has sent
  const std::vector<std::string> inodes = socket_inodes(rig.navd());
  std::vector<int> udp_ports;
  for (const char* table : {"udp", "udp6", "tcp", "tcp6"}) {
    const auto sockets = proc_sockets(table);
    for (const std::string& i : inodes) {
      const auto it = sockets.find(i);
      if (it == sockets.end()) continue;
      if (std::string(table).rfind("tcp", 0) == 0) {
        EXPECT_NE(it->second.state, 0x0A) << "navd listens on TCP " << it->second.local;
      } else {
        EXPECT_EQ(it->second.state, 0x07) << "UDP socket " << it->second.local;
        udp_ports.push_back(std::stoi(it->second.local.substr(it->second.local.find(':') + 1), nullptr, 16));
      }
    }
  }
  ASSERT_FALSE(udp_ports.empty()) << "navd's UDP output socket (bound at its first send)";
  // Commands a remote control might try, and garbage, to every UDP port of navd.
  const LoopbackReceiver sender;
  for (int port : udp_ports)
    for (const char* d : {"?WATCH={\"enable\":true}", "STOP", "RESET", "\x01\xff\x13\x37"})
      for (int k = 0; k < 10; ++k) sender.send_to(port, d);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto after = proc_sockets("udp");
  std::uint64_t unread = 0;
  for (const std::string& i : inodes)
    if (after.count(i)) unread += after.at(i).rx_queue;
  EXPECT_GT(unread, 0u) << "the datagrams stay in the receive queue: navd never reads";
  const json s1 = rig.next_status(), s2 = rig.next_status();
  ASSERT_FALSE(s1.is_null() || s2.is_null()) << "STATUS goes on at 2 Hz";
  EXPECT_NEAR(s2["t_mono_s"].get<double>() - s1["t_mono_s"].get<double>(), 0.5, 0.2);
  EXPECT_TRUE(running(rig.navd()));
  EXPECT_EQ(stop(rig.navd()), 0) << read_file(rig.log());
}

TEST(NavdRecorder, FreeSpaceGuardStopsRecordingAndNavigationGoesOn) {
  ReplayRig rig;
  rig.cfg.daemon.recording.enabled = true;
  rig.cfg.daemon.recording.flush_interval_s = 0.2;
  // A tmpfs of 256 KiB where mount works (root): the guard must stop before
  // it is full. Elsewhere a threshold above the free space of the directory.
  const std::string small = rig.dir.file("small");
  std::filesystem::create_directory(small);
  const bool mounted = run_command("mount -t tmpfs -o size=256k navd-test " + small + " 2>/dev/null").status == 0;
  rig.cfg.daemon.recording.directory = small;
  struct statvfs v {};
  statvfs(small.c_str(), &v);
  const std::int64_t free_bytes = static_cast<std::int64_t>(v.f_bavail) * v.f_frsize;
  rig.cfg.daemon.recording.min_free_bytes = mounted ? 128 * 1024 : free_bytes + (64 << 20);
  rig.start_navd();
  ASSERT_FALSE(rig.wait_for_navigation(60.0).empty()) << read_file(rig.log());
  json s;
  for (const auto end = Clock::now() + std::chrono::seconds(40); Clock::now() < end;) {
    s = rig.next_status();
    if (s["recorder"]["state"] != "recording") break;
  }
  EXPECT_EQ(s["recorder"]["state"], "stopped_disk_full") << s.dump();
  if (mounted) {
    EXPECT_GT(s["recorder"]["bytes"].get<std::int64_t>(), 50000) << s.dump();  // it did record first
    EXPECT_LE(s["recorder"]["bytes"].get<std::int64_t>(), 256 * 1024 - 128 * 1024 + 64 * 1024) << s.dump();
  }
  rig.next_status();
  s = rig.next_status();
  EXPECT_GT(s["recorder"]["drops"].get<std::int64_t>(), 0) << s.dump();  // records since are counted
  EXPECT_FALSE(rig.wait_for_navigation(2.0).empty()) << "navigation must go on";
  EXPECT_EQ(stop(rig.navd()), 0);
  const std::string log = read_file(rig.log());
  const std::regex warning("<4>navd: recording: less than [0-9]+ bytes free in " + small);
  EXPECT_EQ(std::distance(std::sregex_iterator(log.begin(), log.end(), warning), std::sregex_iterator()), 1) << log;
  if (mounted) run_command("umount " + small);
}

// /proc/PID/task/TID/{comm,stat,status} of navd's thread named `name`.
struct ThreadInfo {
  int policy = -1, rt_priority = -1;
  std::string cpus;
};
ThreadInfo thread_info(pid_t pid, const std::string& name) {
  ThreadInfo t;
  for (const auto& e : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task")) {
    std::string comm = read_file(e.path().string() + "/comm");
    if (comm != name + "\n") continue;
    // stat: "tid (comm) state ..." fields 40 and 41 after the comm are rt_priority and policy.
    std::istringstream stat(read_file(e.path().string() + "/stat").substr(read_file(e.path().string() + "/stat").rfind(')') + 2));
    std::string field;
    for (int i = 3; i <= 41 && stat >> field; ++i) {
      if (i == 40) t.rt_priority = std::stoi(field);
      if (i == 41) t.policy = std::stoi(field);
    }
    std::smatch m;
    const std::string status = read_file(e.path().string() + "/status");
    if (std::regex_search(status, m, std::regex("Cpus_allowed_list:\\s*(\\S+)"))) t.cpus = m[1];
  }
  return t;
}

TEST(NavdRealtime, ConfiguredPriorityAndAffinityAreAppliedRefusalsLoggedOnceAndNavdRuns) {
  TempDir dir;
  int master = -1, slave = -1;
  char tty[64];
  ASSERT_EQ(openpty(&master, &slave, tty, nullptr, nullptr), 0);
  NavdConfig cfg = load_config(van_drive_dir() + "/navd.toml");
  cfg.devices.imu_link.host = "127.0.0.1";
  cfg.devices.imu_link.port = 1;  // nothing listens: retried
  cfg.devices.gps_link.path = tty;
  cfg.devices.mag_link.path = dir.file("no-mag");
  cfg.devices.imu_calibration_file = van_drive_dir() + "/calibration.toml";
  cfg.daemon.state.file.clear();
  cfg.daemon.threads.mlockall = true;
  cfg.daemon.threads.filter = {20, {0}};
  cfg.daemon.threads.gps = {0, {1000}};  // no such CPU: EINVAL
  cfg.daemon.threads.mag = {5, {}};
  std::ofstream(dir.file("navd.toml")) << to_toml(cfg);
  const pid_t pid = spawn(std::string(NAVD_BINARY_DIR) + "/daemon/navd --config " + dir.file("navd.toml") + " 2>" +
                          dir.file("log"));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_TRUE(running(pid)) << read_file(dir.file("log"));
  const ThreadInfo filter = thread_info(pid, "navd-filter");
  EXPECT_EQ(filter.policy, SCHED_FIFO);
  EXPECT_EQ(filter.rt_priority, 20);
  EXPECT_EQ(filter.cpus, "0");
  const ThreadInfo mag = thread_info(pid, "navd-mag");
  EXPECT_EQ(mag.policy, SCHED_FIFO);
  EXPECT_EQ(mag.rt_priority, 5);
  const ThreadInfo gps = thread_info(pid, "navd-gps");
  EXPECT_EQ(gps.policy, SCHED_OTHER);  // not asked for
  EXPECT_NE(gps.cpus, "");             // the thread exists, on its inherited CPUs
  const std::string st = read_file("/proc/" + std::to_string(pid) + "/status");
  const auto status_kib = [&](const char* key) {
    std::smatch m;
    return std::regex_search(st, m, std::regex(std::string(key) + ":\\s*([0-9]+) kB")) ? std::stol(m[1]) : -1L;
  };
  EXPECT_GT(status_kib("VmLck"), 0) << "mlockall";
  // Locked, every page of every thread's stack is resident: on glibc's
  // default 8 MiB stacks the daemon's four threads alone would take 32 MiB.
  EXPECT_LT(status_kib("VmRSS"), 24 * 1024) << "the RSS target of docs/daemon.md";
  EXPECT_EQ(stop(pid), 0);
  const std::string log = read_file(dir.file("log"));
  const std::regex refused("<4>navd: navd-gps: CPU affinity \\[1000\\] refused \\([^)]*\\); going on without it");
  EXPECT_EQ(std::distance(std::sregex_iterator(log.begin(), log.end(), refused), std::sregex_iterator()), 1) << log;
  close(master);
  close(slave);
}

}  // namespace
}  // namespace navd::test
