#include "drivers/gps/gps_serial_driver.h"

#include "drivers/transport/clock.h"

namespace navd::drv {
namespace {

constexpr std::int64_t kSetupTimeout_ns = 1'000'000'000;

SerialConfig start_line(SerialConfig c, const gps::GpsDecoderConfig& g, bool hunt) {
  if (hunt && !g.hunt_bauds.empty()) c.line.baud = g.hunt_bauds.front();
  return c;
}

}  // namespace

GpsSerialDriver::GpsSerialDriver(const SerialConfig& line, const gps::GpsDecoderConfig& gps,
                                 bool hunt, SampleSink& out, RecordSink* recorder)
    : config_(gps),
      hunt_(hunt),
      decoder_(gps),
      joint_(decoder_, out, recorder),
      port_(start_line(line, gps, hunt), joint_),
      hunter_(gps.hunt_bauds) {}

void GpsSerialDriver::open() {
  port_.open();
  window_start_ = decoder_.epochs().lexer_counters();
  if (!hunt_) send_setup();
}

IoStatus GpsSerialDriver::poll(std::int64_t timeout_ns) {
  const std::uint64_t bytes_before = port_.health().counters().bytes;
  const IoStatus s = port_.poll(timeout_ns);
  if (s == IoStatus::Disconnected) decoder_.mark_stale(monotonic_ns());
  if (s != IoStatus::Ok) return s;
  window_bytes_ += port_.health().counters().bytes - bytes_before;
  if (hunt_ && window_bytes_ >= gps::BaudHunter::kWindowBytes) judge_window();
  return s;
}

// Judged on whole windows of bytes so that one good packet in noise does not
// lock a wrong rate, and one burst of noise does not unlock a right one.
void GpsSerialDriver::judge_window() {
  const gps::LexerCounters now = decoder_.epochs().lexer_counters();
  const gps::BaudHunter::Verdict v = hunter_.judge(now - window_start_);
  window_start_ = now;
  window_bytes_ = 0;
  if (v == gps::BaudHunter::Verdict::TryNext) {
    // Bytes of the old rate must not start a packet at the new one.
    decoder_.mark_stale(monotonic_ns());
    port_.set_baud(hunter_.current());
  } else if (hunter_.locked() && !setup_sent_) {
    send_setup();
  }
}

void GpsSerialDriver::send_setup() {
  if (!config_.setup || setup_sent_) return;
  std::vector<std::uint8_t> bytes;
  if (config_.protocol == gps::GpsProtocol::Novatel) {
    const std::string cmd = gps::novatel_setup(config_);
    bytes.assign(cmd.begin(), cmd.end());
  } else {
    bytes = gps::ublox_setup(config_, port_.baud());
  }
  setup_sent_ = port_.write(bytes.data(), bytes.size(), kSetupTimeout_ns) == IoStatus::Ok;
}

}  // namespace navd::drv
