#include "tools/replay/player.h"

#include <sys/prctl.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "drivers/imu/adc_card.h"
#include "drivers/imu/calibration_file.h"
#include "drivers/transport/clock.h"

namespace navd::replay {
namespace {

constexpr const char* kNoGpio = "GPIO edges: driving lines needs gpio-sim, which this tool does not use";

constexpr std::int64_t kLinger_ns = 1'000'000'000, kLingerStep_ns = 10'000'000;

bool readable(const pollfd& p) { return p.revents & (POLLIN | POLLHUP | POLLERR); }

std::string us(std::int64_t ns) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << static_cast<double>(ns) * 1e-3 << " us";
  return s.str();
}

}  // namespace

Player::Player(const NavdConfig& cfg, const std::string& calibration_toml,
               const ReplayOptions& options)
    : options_(options) {
  if (!(options.speed > 0.0) || !std::isfinite(options.speed))
    throw std::invalid_argument("--speed must be a positive factor (1: the recorded pace)");
  const DevicesConfig& d = cfg.devices;

  if (d.imu_link.kind == LinkKind::Can) {
    add_can(d.imu.card_stream, "imu", d.imu_link.interface);
  } else {
    add_register(d.imu.card_stream, "imu", options.imu_modbus, d.imu_link.unit);
    if (!calibration_toml.empty()) {
      const std::uint32_t serial = drv::parse_calibration(calibration_toml, "<navlog> (header)").serial;
      const std::uint16_t regs[2] = {static_cast<std::uint16_t>(serial >> 16),
                                     static_cast<std::uint16_t>(serial & 0xFFFF)};
      streams_[d.imu.card_stream].server->seed_input(drv::adc::kSerialRegister, regs, 2);
    }
  }
  if (d.imu_data_ready.enabled) streams_[d.imu.data_ready_stream] = {"imu data-ready", {}, {}, kNoGpio};

  SerialTarget gps = options.gps;
  gps.line = d.gps_link.line;
  gps.flow = d.gps_link.flow;
  streams_[d.gps.gps_stream] = {"gps", std::make_unique<SerialOutput>(gps), {}, {}};
  if (d.gps_pps.enabled) streams_[d.gps.pps_stream] = {"gps pps", {}, {}, kNoGpio};

  switch (d.mag.transport) {
    case drv::MagTransport::Serial: {
      SerialTarget mag = options.mag_serial;
      mag.line = d.mag_link.line;
      mag.flow = d.mag_link.flow;
      streams_[d.mag.stream] = {"mag", std::make_unique<SerialOutput>(mag), {}, {}};
      break;
    }
    case drv::MagTransport::Modbus:
      add_register(d.mag.stream, "mag", options.mag_modbus, d.mag.modbus.unit);
      break;
    case drv::MagTransport::Can:
      add_can(d.mag.stream, "mag", d.mag_link.interface);
      break;
  }

  timer_fd_ = timerfd_create(CLOCK_MONOTONIC, TFD_CLOEXEC);
  if (timer_fd_ < 0) throw std::runtime_error(std::string("timerfd_create: ") + std::strerror(errno));
}

Player::~Player() {
  if (timer_fd_ >= 0) ::close(timer_fd_);
}

void Player::add_register(std::uint16_t stream, const std::string& role, RegisterTarget t, int unit) {
  t.unit = unit;
  auto server = std::make_unique<RegisterServer>(t);
  RegisterServer* s = server.get();
  streams_[stream] = {role, std::move(server), s, {}};
}

void Player::add_can(std::uint16_t stream, const std::string& role, const std::string& interface) {
  const std::string name = options_.can_interface.empty() ? interface : options_.can_interface;
  try {
    streams_[stream] = {role, std::make_unique<CanOutput>(name), {}, {}};
  } catch (const std::runtime_error& e) {
    streams_[stream] = {role, {}, {}, e.what()};
    warnings_ += "stream " + std::to_string(stream) + " (" + role + "): " + e.what() + "\n";
  }
}

std::string Player::endpoints() const {
  std::string s;
  for (const auto& [id, st] : streams_)
    s += "stream " + std::to_string(id) + " (" + st.role + "): " +
         (st.out ? st.out->endpoint() : "not played: " + st.why_not) + "\n";
  return s;
}

const RegisterServer* Player::server(std::uint16_t stream) const {
  const auto it = streams_.find(stream);
  return it == streams_.end() ? nullptr : it->second.server;
}

bool Player::wait_until(std::int64_t deadline_ns, int stop_fd) {
  itimerspec spec{};
  spec.it_value.tv_sec = deadline_ns / 1'000'000'000;
  spec.it_value.tv_nsec = deadline_ns % 1'000'000'000;
  timerfd_settime(timer_fd_, TFD_TIMER_ABSTIME, &spec, nullptr);
  for (;;) {
    fds_.clear();
    fds_.push_back({timer_fd_, POLLIN, 0});
    if (stop_fd >= 0) fds_.push_back({stop_fd, POLLIN, 0});
    for (const auto& [id, st] : streams_)
      if (st.server) st.server->poll_fds(fds_);
    if (::poll(fds_.data(), fds_.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    }
    if (stop_fd >= 0 && readable(fds_[1])) return false;
    for (std::size_t i = stop_fd >= 0 ? 2 : 1; i < fds_.size(); ++i) {
      if (!fds_[i].revents) continue;
      for (auto& [id, st] : streams_)
        if (st.server && st.server->serve(fds_[i])) break;
    }
    if (fds_[0].revents & POLLIN) {
      std::uint64_t expirations;
      if (::read(timer_fd_, &expirations, sizeof expirations) == sizeof expirations) return true;
    }
  }
}

ReplayReport Player::run(drv::navlog::NavlogReader& reader, int stop_fd) {
  ReplayReport rep;
  PacingLog pacing;
  // The default timer slack (50 us) would be in every figure.
  prctl(PR_SET_TIMERSLACK, 1UL);
  const std::int64_t start_ns = drv::monotonic_ns() + std::llround(options_.delay_s * 1e9);
  std::optional<Pacer> pacer;
  drv::RawRecord r;
  while (reader.next(r)) {
    ++rep.records;
    if (!pacer) {
      pacer.emplace(options_.speed, r.t_ns, start_ns);
      if (options_.on_start) options_.on_start(r.t_ns, start_ns);
    }
    StreamCounts& counts = rep.streams[r.stream];
    const auto it = streams_.find(r.stream);
    if (it == streams_.end() || !it->second.out) {
      ++counts.not_played;
      continue;
    }
    const std::int64_t deadline = pacer->deadline_ns(r.t_ns);
    // The record was read before the wait: the reader's buffer holds it.
    if (!wait_until(deadline, stop_fd)) {
      rep.interrupted = true;
      --rep.records;
      break;
    }
    if (it->second.out->play(r)) {
      pacing.add(drv::monotonic_ns() - deadline);
      ++counts.played;
    } else {
      ++counts.not_played;
    }
  }
  if (!rep.interrupted) linger(stop_fd);
  rep.pacing = pacing.figures();
  rep.text = report_text(rep);
  return rep;
}

void Player::linger(int stop_fd) {
  const std::int64_t until = drv::monotonic_ns() + kLinger_ns;
  const auto unread = [this] {
    std::size_t n = 0;
    for (const auto& [id, st] : streams_)
      if (st.out) n += st.out->unread();
    return n;
  };
  while (unread() > 0 && drv::monotonic_ns() < until)
    if (!wait_until(drv::monotonic_ns() + kLingerStep_ns, stop_fd)) return;
}

std::string Player::report_text(const ReplayReport& r) const {
  std::ostringstream s;
  s << (r.interrupted ? "replay interrupted: " : "replay done: ") << r.records << " records\n";
  for (const auto& [id, c] : r.streams) {
    const auto it = streams_.find(id);
    s << "  stream " << id << " (" << (it == streams_.end() ? "not in the config" : it->second.role)
      << "): " << c.played << " played, " << c.not_played << " not played";
    if (it != streams_.end() && it->second.out)
      it->second.out->visit_counters([&](const char* name, std::uint64_t v) { s << ", " << name << " " << v; });
    else if (it != streams_.end())
      s << " (" << it->second.why_not << ")";
    s << "\n";
  }
  s << "pacing error (played minus due): p50 " << us(r.pacing.p50_ns) << ", p99 " << us(r.pacing.p99_ns)
    << ", max " << us(r.pacing.max_ns) << " over " << r.pacing.count << " records\n";
  return s.str();
}

}  // namespace navd::replay
