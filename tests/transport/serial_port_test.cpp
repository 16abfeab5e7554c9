#include "drivers/transport/serial_port.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "drivers/transport/clock.h"
#include "tests/transport/capture_sink.h"
#include "tests/transport/pty.h"
#include "tests/support/temp_dir.h"

namespace navd::drv {
namespace {

using test::CaptureSink;
using test::Pty;
using test::TempDir;

constexpr std::int64_t kMs = 1'000'000;

std::vector<std::uint8_t> received(const CaptureSink& s) {
  std::vector<std::uint8_t> all;
  for (const auto& r : s.records) all.insert(all.end(), r.bytes.begin(), r.bytes.end());
  return all;
}

// Polls until `want` bytes in all have arrived or two seconds have passed.
void poll_for(SerialPort& port, const CaptureSink& sink, std::size_t want) {
  const std::int64_t give_up = monotonic_ns() + 2000 * kMs;
  while (received(sink).size() < want && monotonic_ns() < give_up) port.poll(50 * kMs);
}

std::vector<std::uint8_t> pattern(std::size_t n, bool seven_bit, bool no_xon_xoff) {
  std::vector<std::uint8_t> v;
  for (std::size_t i = 0; v.size() < n; ++i) {
    auto b = static_cast<std::uint8_t>(i * 7 + 3);
    if (seven_bit) b &= 0x7f;
    if (no_xon_xoff && (b == 0x11 || b == 0x13)) continue;
    v.push_back(b);
  }
  return v;
}

struct LineCase {
  SerialLine line;
  FlowControl flow;
};

class SerialSettings : public ::testing::TestWithParam<LineCase> {};

TEST_P(SerialSettings, ConfiguresTheTtyAndPassesBytesUnchangedAndTimestamped) {
  const LineCase c = GetParam();
  TempDir dir;
  Pty pty;
  pty.link_as(dir.file("gps"));
  CaptureSink sink;
  SerialConfig cfg;
  cfg.path = dir.file("gps");
  cfg.line = c.line;
  cfg.flow = c.flow;
  cfg.stream = 7;
  cfg.read_size = 100;  // several records for the 1000 bytes
  SerialPort port(cfg, sink);
  port.open();

  termios t{};
  ASSERT_EQ(tcgetattr(pty.slave(), &t), 0);
  const speed_t want_speed = [&] {
    termios w{};
    cfsetispeed(&w, B0);
    switch (c.line.baud) {
      case 4800: return B4800;
      case 9600: return B9600;
      case 38400: return B38400;
      case 57600: return B57600;
      case 115200: return B115200;
      case 921600: return B921600;
    }
    return B0;
  }();
  EXPECT_EQ(cfgetispeed(&t), want_speed);
  // Linux fixes a pty at 8 data bits without parity (it has no wire); the
  // rest of the format is kept as set.
  EXPECT_TRUE(port.is_pty());
  EXPECT_EQ(t.c_cflag & CSIZE, tcflag_t(CS8));
  EXPECT_EQ(t.c_cflag & PARENB, 0u);
  EXPECT_EQ((t.c_cflag & PARODD) != 0, c.line.parity == Parity::Odd);
  EXPECT_EQ((t.c_cflag & CSTOPB) != 0, c.line.stop_bits == 2);
  EXPECT_EQ((t.c_cflag & CRTSCTS) != 0, c.flow == FlowControl::RtsCts);
  EXPECT_EQ((t.c_iflag & IXON) != 0, c.flow == FlowControl::XonXoff);
  EXPECT_EQ(t.c_lflag & (ICANON | ECHO), 0u);

  const auto bytes = pattern(1000, c.line.data_bits == 7, c.flow == FlowControl::XonXoff);
  const std::int64_t before = monotonic_ns();
  pty.write_master(bytes);
  poll_for(port, sink, bytes.size());
  const std::int64_t after = monotonic_ns();

  EXPECT_EQ(received(sink), bytes);
  ASSERT_GE(sink.records.size(), 10u);
  std::int64_t last = before;
  for (const auto& r : sink.records) {
    EXPECT_EQ(r.stream, 7);
    EXPECT_EQ(r.kind, RecordKind::SerialBytes);
    EXPECT_LE(r.bytes.size(), 100u);
    EXPECT_GE(r.t_ns, last);
    last = r.t_ns;
  }
  EXPECT_LE(last, after);
  EXPECT_EQ(port.health().counters().reads, sink.records.size());
  EXPECT_EQ(port.health().counters().bytes, bytes.size());
  EXPECT_FALSE(port.health().stale(after));
}

INSTANTIATE_TEST_SUITE_P(
    Lines, SerialSettings,
    ::testing::Values(LineCase{{9600, 8, Parity::None, 1}, FlowControl::None},
                      LineCase{{115200, 8, Parity::Even, 1}, FlowControl::None},
                      LineCase{{921600, 8, Parity::Odd, 2}, FlowControl::None},
                      LineCase{{4800, 7, Parity::Even, 1}, FlowControl::None},
                      LineCase{{38400, 8, Parity::None, 1}, FlowControl::RtsCts},
                      LineCase{{57600, 8, Parity::None, 1}, FlowControl::XonXoff}));

termios line_termios(speed_t speed, tcflag_t cflag) {
  termios t{};
  t.c_cflag = cflag;  // before the speeds: Linux keeps them in c_cflag too
  cfsetispeed(&t, speed);
  cfsetospeed(&t, speed);
  return t;
}

TEST(SerialPort, RefusedSettingsAreNamed) {
  const termios want = line_termios(B115200, CS7 | PARENB | PARODD | CSTOPB | CRTSCTS);
  EXPECT_EQ(termios_refused(want, want, false), "");
  // What Linux makes of it on a pty: CS8, no parity.
  const termios pty = line_termios(B115200, CS8 | PARODD | CSTOPB | CRTSCTS);
  EXPECT_EQ(termios_refused(want, pty, true), "");
  EXPECT_EQ(termios_refused(want, pty, false), "data bits, parity");
  EXPECT_EQ(termios_refused(want, line_termios(B9600, CS7 | PARENB), false),
            "baud, odd/even, stop bits, flow control");
  termios xon = want;
  xon.c_iflag = IXON | IXOFF;
  EXPECT_EQ(termios_refused(xon, want, false), "flow control");
}

TEST(SerialPort, QuietLineTimesOutWithoutRecords) {
  TempDir dir;
  Pty pty;
  pty.link_as(dir.file("tty"));
  CaptureSink sink;
  SerialConfig cfg;
  cfg.path = dir.file("tty");
  SerialPort port(cfg, sink);
  port.open();
  const std::int64_t t0 = monotonic_ns();
  EXPECT_EQ(port.poll(30 * kMs), IoStatus::Timeout);
  EXPECT_GE(monotonic_ns() - t0, 30 * kMs);
  EXPECT_TRUE(sink.records.empty());
  EXPECT_EQ(port.health().counters().timeouts, 0u);  // silence is not an error
  EXPECT_TRUE(port.health().stale(monotonic_ns()));  // nothing ever arrived
}

TEST(SerialPort, WritesReachTheDevice) {
  TempDir dir;
  Pty pty;
  pty.link_as(dir.file("tty"));
  CaptureSink sink;
  SerialConfig cfg;
  cfg.path = dir.file("tty");
  cfg.line.baud = 115200;
  SerialPort port(cfg, sink);
  port.open();
  const std::vector<std::uint8_t> msg{0xb5, 0x62, 0x06, 0x01, 0x03, 0x00, 0x01, 0x07, 0x01};
  ASSERT_EQ(port.write(msg.data(), msg.size(), 100 * kMs), IoStatus::Ok);
  std::vector<std::uint8_t> got(msg.size());
  std::size_t n = 0;
  while (n < got.size()) {
    pollfd p{pty.master(), POLLIN, 0};
    ASSERT_GT(::poll(&p, 1, 1000), 0);
    const ssize_t k = ::read(pty.master(), got.data() + n, got.size() - n);
    ASSERT_GT(k, 0);
    n += static_cast<std::size_t>(k);
  }
  EXPECT_EQ(got, msg);
}

TEST(SerialPort, SetBaudChangesTheRateNowAndRejectsNonStandardRates) {
  TempDir dir;
  Pty pty;
  pty.link_as(dir.file("tty"));
  CaptureSink sink;
  SerialConfig cfg;
  cfg.path = dir.file("tty");
  cfg.line.baud = 9600;
  SerialPort port(cfg, sink);
  port.open();
  EXPECT_TRUE(port.set_baud(38400));
  termios t{};
  ASSERT_EQ(tcgetattr(pty.slave(), &t), 0);
  EXPECT_EQ(cfgetospeed(&t), speed_t(B38400));
  EXPECT_EQ(port.baud(), 38400);
  EXPECT_THROW(port.set_baud(12345), std::invalid_argument);
  EXPECT_EQ(port.baud(), 38400);
}

TEST(SerialPort, OpenErrorsNameTheDeviceAndTheReason) {
  CaptureSink sink;
  SerialConfig cfg;
  cfg.path = "/nonexistent/ttyNAVD0";
  SerialPort missing(cfg, sink);
  try {
    missing.open();
    FAIL() << "opened a missing device";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "serial /nonexistent/ttyNAVD0: open: No such file or directory");
  }
  cfg.path = "/dev/null";
  SerialPort not_tty(cfg, sink);
  try {
    not_tty.open();
    FAIL() << "opened /dev/null as a tty";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "serial /dev/null: not a tty");
  }
  EXPECT_EQ(missing.poll(0), IoStatus::Closed);
}

TEST(SerialPort, ConfigIsValidated) {
  CaptureSink sink;
  SerialConfig cfg;
  cfg.path = "/dev/ttyS0";
  cfg.line.baud = 100000;
  EXPECT_THROW(SerialPort(cfg, sink), std::invalid_argument);
  cfg.line.baud = 9600;
  cfg.line.data_bits = 9;
  EXPECT_THROW(SerialPort(cfg, sink), std::invalid_argument);
  cfg.line.data_bits = 8;
  cfg.line.stop_bits = 3;
  EXPECT_THROW(SerialPort(cfg, sink), std::invalid_argument);
  cfg.line.stop_bits = 1;
  cfg.path.clear();
  EXPECT_THROW(SerialPort(cfg, sink), std::invalid_argument);
}

// The device disappears (the pty master closes, as a USB adapter unplugged),
// the path is missing for a while, then a new device appears at it.
TEST(SerialPort, DisconnectIsCountedAndReopeningFollowsTheBackoffUntilANewDeviceAppears) {
  TempDir dir;
  const std::string link = dir.file("ttyGPS");
  auto first = std::make_unique<Pty>();
  first->link_as(link);
  CaptureSink sink;
  SerialConfig cfg;
  cfg.path = link;
  cfg.reconnect = {10 * kMs, 2.0, 40 * kMs};
  SerialPort port(cfg, sink);
  port.open();
  first->write_master({'$', 'G', 'P'});
  poll_for(port, sink, 3);
  ASSERT_EQ(received(sink).size(), 3u);

  std::filesystem::remove(link);
  first->close_master();
  const std::int64_t t_close = monotonic_ns();
  IoStatus s = IoStatus::Timeout;
  for (int i = 0; i < 20 && s != IoStatus::Disconnected; ++i) s = port.poll(50 * kMs);
  ASSERT_EQ(s, IoStatus::Disconnected);
  const std::int64_t t_lost = monotonic_ns();
  EXPECT_FALSE(port.is_open());
  EXPECT_EQ(port.health().counters().disconnects, 1u);
  EXPECT_TRUE(port.health().stale(t_lost));
  EXPECT_NE(port.last_error().find("serial " + link + ": read: "), std::string::npos)
      << port.last_error();
  // The first attempt is one initial delay after the loss.
  const std::int64_t first_attempt = port.reconnector().next_attempt_ns();
  EXPECT_GE(first_attempt - 10 * kMs, t_close);
  EXPECT_LE(first_attempt - 10 * kMs, t_lost);

  // Each failed attempt at time a schedules the next at a + delay, delays
  // 20, 40, 40 ms (the cap); no attempt happens before it is due.
  const std::int64_t delays[] = {20 * kMs, 40 * kMs, 40 * kMs};
  for (std::int64_t d : delays) {
    const std::int64_t due = port.reconnector().next_attempt_ns();
    const auto failures = port.health().counters().reconnect_failures;
    while (port.health().counters().reconnect_failures == failures)
      EXPECT_EQ(port.poll(5 * kMs), IoStatus::Down);
    const std::int64_t after = monotonic_ns();
    const std::int64_t attempt = port.reconnector().next_attempt_ns() - d;
    EXPECT_GE(attempt, due);
    EXPECT_LE(attempt, after);
  }
  EXPECT_EQ(port.health().counters().reconnect_failures, 3u);

  Pty second;
  second.link_as(link);
  second.write_master({'G', 'A'});
  const std::int64_t give_up = monotonic_ns() + 2000 * kMs;
  while (received(sink).size() < 5 && monotonic_ns() < give_up) port.poll(50 * kMs);
  EXPECT_EQ(received(sink), (std::vector<std::uint8_t>{'$', 'G', 'P', 'G', 'A'}));
  EXPECT_EQ(port.health().counters().reconnects, 1u);
  EXPECT_EQ(port.health().counters().disconnects, 1u);
  EXPECT_FALSE(port.health().stale(monotonic_ns()));
  EXPECT_EQ(port.reconnector().next_delay_ns(), 10 * kMs);  // reset by the data
}

}  // namespace
}  // namespace navd::drv
