#include "tests/e2e/live_drive.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>

#include "drivers/transport/clock.h"
#include "io/nav_csv.h"
#include "tests/support/process.h"
#include "tools/mon/nav_table_log.h"

namespace navd::test {
namespace {

int port_of(const std::string& endpoint) {
  std::smatch m;
  if (!std::regex_search(endpoint, m, std::regex("modbus tcp 127\\.0\\.0\\.1:([0-9]+)")))
    throw std::runtime_error("no Modbus TCP port in the replay's line: " + endpoint);
  return std::stoi(m[1]);
}

std::string loopback(int port) { return "127.0.0.1:" + std::to_string(port); }

}  // namespace

UdpCapture::UdpCapture() : listener_({"127.0.0.1:0", "127.0.0.1:0"}) {
  thread_ = std::thread([this] {
    std::string d;
    while (!stop_) {
      if (!listener_.receive(d, 50)) continue;
      const std::int64_t t = drv::monotonic_ns();
      std::lock_guard<std::mutex> lock(m_);
      // navd's JSON is one object a datagram; its NMEA is sentences ('$').
      (!d.empty() && d[0] == '$' ? nmea_ : json_).push_back({t, d});
    }
  });
}

UdpCapture::~UdpCapture() {
  stop_ = true;
  thread_.join();
}

std::vector<Datagram> UdpCapture::json() const {
  std::lock_guard<std::mutex> lock(m_);
  return json_;
}

std::vector<Datagram> UdpCapture::nmea() const {
  std::lock_guard<std::mutex> lock(m_);
  return nmea_;
}

std::vector<Received> of_class(const std::vector<Datagram>& d, const std::string& cls) {
  std::vector<Received> out;
  for (const Datagram& g : d) {
    nlohmann::json j = nlohmann::json::parse(g.bytes, nullptr, false);
    if (j.is_object() && j.value("class", "") == cls) out.push_back({g.t_rx_ns, std::move(j)});
  }
  return out;
}

LiveDrive::LiveDrive(const TempDir& dir, const std::string& drive_dir, LiveOptions o)
    : dir_(dir), drive_dir_(drive_dir), notify_(dir.file("notify")) {
  const std::string navlog = drive_dir + "/raw.navlog";
  replay_ = std::make_unique<ReplayProcess>(std::vector<std::string>{
      navlog, "--delay", std::to_string(o.delay_s), "--gps-pty", replay_gps_link(), "--imu-tcp", "0",
      "--mag-tcp", "0"});
  cfg_ = load_config(drive_dir + "/navd.toml");
  const int imu_port = port_of(replay_->line_starting("stream " + std::to_string(cfg_.devices.imu.card_stream) + " "));
  const int mag_port = port_of(replay_->line_starting("stream " + std::to_string(cfg_.devices.mag.stream) + " "));
  std::smatch m;
  const std::string clock = replay_->line_starting("clock: ");
  if (!std::regex_search(clock, m, std::regex("recording time ([0-9.]+) s plays at monotonic ([0-9.]+) s, speed 1$")))
    throw std::runtime_error("no clock line from the replay: " + clock);
  clock_offset_s_ = std::stod(m[2]) - std::stod(m[1]);

  // Never anything but loopback: the simulated config names the vehicle's
  // network (192.168.1.50).
  DevicesConfig& d = cfg_.devices;
  d.imu_link.host = d.mag_link.host = "127.0.0.1";
  d.imu_link.port = imu_port;
  d.mag_link.port = mag_port;
  d.gps_link.path = o.gps_path.empty() ? replay_gps_link() : o.gps_path;
  // The replay plays no GPIO edges (docs/replay.md).
  d.imu_data_ready.enabled = d.gps_pps.enabled = false;
  // The replay's card image moves a recorded ring read at a time (3 scans
  // every 15 ms): read at that very rate, navd would lock to one phase of it
  // and its clock model would stamp every scan late by that phase, up to
  // 15 ms (docs/replay.md). A faster rate that does not divide it sweeps the
  // phases (0.22 ms a read) and finds the fresh scans.
  d.imu_link.poll_rate_hz = kHilCardPollRateHz;
  d.imu_calibration_file = drive_dir + "/calibration.toml";
  UdpOutputConfig& u = cfg_.output.udp;
  u.nav.destinations = u.status.destinations = {loopback(udp_.json_port())};
  u.nmea.destinations = {loopback(udp_.nmea_port())};
  if (o.edit_config) o.edit_config(cfg_);
  config_path_ = dir.file("navd.toml");
  std::ofstream(config_path_) << to_toml(cfg_);
  cfg_ = load_config(config_path_);

  std::vector<std::pair<std::string, std::string>> env = o.navd_env;
  env.emplace_back("WATCHDOG_USEC", std::to_string(static_cast<long long>(o.watchdog_s * 1e6)));
  navd_ = std::make_unique<NavdProcess>(config_path_, notify_.path(), dir.file("navd.stderr"), env);
}

std::int64_t LiveDrive::mono_ns(double t_s) const { return std::llround((t_s + clock_offset_s_) * 1e9); }

int LiveDrive::wait_replay(double timeout_s, std::string* report) { return replay_->wait(timeout_s, report); }

post::EvalResult offline_eval(const std::string& drive_dir, double from_s, double until_s) {
  const std::string sol = drive_dir + "/solution_offline.csv";
  if (!std::filesystem::exists(sol)) {
    const CommandResult r =
        navtool("run --config " + drive_dir + "/navd.toml --log " + drive_dir + "/raw.navlog --out " + sol);
    if (r.status != 0) throw std::runtime_error("navtool run --log failed: " + r.output);
  }
  const auto truth = io::read_nav_csv(drive_dir + "/truth.csv");
  const auto all = io::read_nav_csv(sol);
  io::NavTable window(all.data.columns());
  for (std::size_t i = 0; i < all.data.rows(); ++i)
    if (all.data.t_s(i) <= until_s) window.add_row(all.data.row(i));
  return post::evaluate(truth.data, window, from_s);
}

post::EvalResult evaluate_nav(const std::vector<Datagram>& json, const std::string& drive_dir,
                              double clock_offset_s, double from_s, double until_s) {
  mon::NavTableLog log(clock_offset_s);
  for (const Received& r : of_class(json, "NAV"))
    if (r.j["t_mono_s"].is_number() && r.j["t_mono_s"].get<double>() - clock_offset_s <= until_s) log.take(r.j);
  const auto truth = io::read_nav_csv(drive_dir + "/truth.csv");
  return post::evaluate(truth.data, log.table(), from_s);
}

nlohmann::json status_at(const std::vector<Received>& status, std::int64_t t_rx_ns) {
  nlohmann::json last;
  for (const Received& r : status)
    if (r.t_rx_ns <= t_rx_ns) last = r.j;
  return last;
}

std::size_t pings(const std::string& notifications) {
  std::size_t n = 0;
  for (std::size_t p = 0; (p = notifications.find("WATCHDOG=1", p)) != std::string::npos; ++p) ++n;
  return n;
}

nlohmann::json sensor(const nlohmann::json& status, const std::string& name) {
  for (const nlohmann::json& s : status.value("sensors", nlohmann::json::array()))
    if (s.value("name", "").rfind(name, 0) == 0) return s;
  return {};
}

nlohmann::json queue(const nlohmann::json& status, const std::string& name) {
  for (const nlohmann::json& q : status.value("queues", nlohmann::json::array()))
    if (q.value("name", "") == name) return q;
  return {};
}

}  // namespace navd::test
