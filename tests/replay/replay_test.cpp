// navtool replay against real interfaces: a reader on its pty, libmodbus
// clients over TCP on loopback and RTU over its pty, and the project's IMU
// decoder on what they read; the pacing report; stopping at the end of the
// recording and on SIGINT. CAN through its framing and its open error (this
// kernel has no CAN).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/can/error.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <regex>
#include <thread>

#include "drivers/imu/adc_card_poll.h"
#include "drivers/imu/adc_imu_decoder.h"
#include "drivers/imu/calibration_file.h"
#include "drivers/mag/mag_modbus.h"
#include "drivers/transport/can_receiver.h"
#include "drivers/transport/clock.h"
#include "drivers/transport/modbus_client.h"
#include "runtime/log_inputs.h"
#include "tests/replay/replay_process.h"
#include "tests/replay/simulated_drive.h"
#include "tools/replay/player.h"

namespace navd::test {
namespace {

constexpr std::uint16_t kCardStream = 0, kGpsStream = 1;

// "  stream 1 (gps): 120 played, 0 not played, ..." from the report.
std::uint64_t played(const std::string& report, std::uint16_t stream) {
  std::smatch m;
  const std::regex re("stream " + std::to_string(stream) + " \\([^)]*\\): ([0-9]+) played");
  return std::regex_search(report, m, re) ? std::stoull(m[1]) : 0;
}

std::string pacing_line(const std::string& report) {
  std::smatch m;
  return std::regex_search(report, m, std::regex("pacing error[^\n]*")) ? m[0].str() : "";
}

// Reads the slave of the replay's pty until the replay closes it, at the
// latest by `within` (a replay that does not stop by itself fails there).
std::vector<std::uint8_t> read_until_hangup(const std::string& path, ReplayProcess& p,
                                            std::chrono::seconds within) {
  const auto until = std::chrono::steady_clock::now() + within;
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOCTTY);
  EXPECT_GE(fd, 0) << path;
  termios t{};
  tcgetattr(fd, &t);
  cfmakeraw(&t);
  tcsetattr(fd, TCSANOW, &t);
  std::vector<std::uint8_t> got;
  std::uint8_t b[4096];
  for (;;) {
    pollfd pf{fd, POLLIN, 0};
    if (::poll(&pf, 1, 200) == 0) {
      if (!p.running()) break;
      if (std::chrono::steady_clock::now() > until) {
        ADD_FAILURE() << "the replay did not stop at the end of the recording";
        break;
      }
      continue;
    }
    const ssize_t n = ::read(fd, b, sizeof b);
    if (n <= 0) break;  // EIO: the master is gone
    got.insert(got.end(), b, b + n);
  }
  ::close(fd);
  return got;
}

TEST(ReplayPty, AReaderOnTheGpsPtyGetsExactlyTheRecordedBytes) {
  SimulatedDrive drive(8.0);
  const std::string link = drive.file("gps");
  ReplayProcess p({drive.navlog(), "--speed", "4", "--delay", "0.5", "--gps-pty", link});
  const std::string endpoint = p.line_starting("stream 1 ");
  ASSERT_NE(endpoint.find("(link " + link + ")"), std::string::npos) << endpoint;
  // 8 s of recording at 4x: 2 s and the delay.
  const std::vector<std::uint8_t> got = read_until_hangup(link, p, std::chrono::seconds(20));
  std::string report;
  ASSERT_EQ(p.wait(30.0, &report), 0) << report;
  const RecordedStream& gps = drive.stream(kGpsStream);
  ASSERT_FALSE(gps.bytes.empty());
  EXPECT_EQ(got.size(), gps.bytes.size());
  EXPECT_TRUE(got == gps.bytes) << "the bytes differ";
  EXPECT_EQ(played(report, kGpsStream), gps.payloads.size()) << report;
  EXPECT_NE(report.find("bytes_dropped 0"), std::string::npos) << report;
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(link))) << "link left behind";
  std::cout << pacing_line(report) << "\n";
}

// Captures every block a client reads and feeds it to the device's decoder,
// counting the samples it gives.
struct DecodingCapture final : drv::RecordSink, drv::SampleSink {
  explicit DecodingCapture(drv::Decoder& d) : decoder(d) {}
  void record(const drv::RawRecord& r) override {
    blocks.emplace_back(r.data, r.data + r.size);
    decoder.feed(r, *this);
  }
  void imu(const drv::ImuReading&) override { ++samples; }
  void mag(const drv::MagReading&) override { ++samples; }
  drv::Decoder& decoder;
  std::vector<std::vector<std::uint8_t>> blocks;
  std::uint64_t samples = 0;
};

std::uint64_t counter(const drv::Decoder& d, const std::string& name) {
  std::uint64_t value = 0;
  d.visit_counters([&](const char* n, std::uint64_t v) {
    if (name == n) value = v;
  });
  return value;
}

// Every block read (but those of `skip_size` bytes) is one the device gave on
// the vehicle, in recorded order; returns how many distinct ones were read.
std::size_t expect_recorded_in_order(const std::vector<std::vector<std::uint8_t>>& blocks,
                                     const RecordedStream& recorded, std::size_t skip_size,
                                     std::size_t& reads) {
  // A block's contents may recur (a fluxgate at rest): each read is matched
  // to the first recording of them at or after the one read before.
  std::map<std::vector<std::uint8_t>, std::vector<std::size_t>> index;
  for (std::size_t i = 0; i < recorded.payloads.size(); ++i) index[recorded.payloads[i]].push_back(i);
  std::size_t last = 0, distinct = 0;
  reads = 0;
  for (const auto& b : blocks) {
    if (b.size() == skip_size) continue;
    ++reads;
    const auto it = index.find(b);
    if (it == index.end()) {
      ADD_FAILURE() << "a block that was never recorded";
      break;
    }
    const auto at = std::lower_bound(it->second.begin(), it->second.end(), last);
    if (at == it->second.end()) {
      ADD_FAILURE() << "the image went back in time";
      break;
    }
    distinct += reads == 1 || *at != last;
    last = *at;
  }
  return distinct;
}

// The scans the decoder gives from the recording itself.
std::uint64_t recorded_scans(const NavdConfig& cfg, const drv::ImuCalibration& cal,
                             const RecordedStream& card) {
  drv::AdcImuDecoder d(cfg.devices.imu, cal);
  drv::SampleSink none;
  std::int64_t t = 0;
  for (const auto& b : card.payloads)
    d.feed({kCardStream, drv::RecordKind::ModbusRegisters, t += 15'000'000, b.data(), b.size()}, none);
  return counter(d, "scans");
}

enum class Link { Tcp, Rtu };

class ReplayModbus : public ::testing::TestWithParam<Link> {};

TEST_P(ReplayModbus, AClientReadsTheRecordedRegistersAndTheImuDecoderDecodesEveryScan) {
  SimulatedDrive drive(6.0);
  const NavdConfig cfg = runtime::config_from_log(drive.navlog());
  const drv::ImuCalibration cal = drv::read_calibration(drive.file("drive/calibration.toml"));
  const bool tcp = GetParam() == Link::Tcp;
  const std::string rtu = drive.file("card");
  ReplayProcess p({drive.navlog(), "--delay", "0.5", tcp ? "--imu-tcp" : "--imu-rtu", tcp ? "0" : rtu,
                   "--gps-pty", drive.file("gps")});
  const std::string endpoint = p.line_starting("stream 0 ");
  drv::ModbusConfig mc;
  mc.unit = cfg.devices.imu_link.unit;
  mc.stream = kCardStream;
  mc.timeouts_before_reconnect = 0;
  if (tcp) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(endpoint, m, std::regex("modbus tcp 127\\.0\\.0\\.1:([0-9]+)"))) << endpoint;
    mc.link = drv::ModbusTcpLink{"127.0.0.1", std::stoi(m[1])};
  } else {
    ASSERT_NE(endpoint.find("modbus rtu " + rtu), std::string::npos) << endpoint;
    mc.link = drv::ModbusRtuLink{rtu, drv::SerialLine{115200}};
  }
  drv::AdcImuDecoder decoder(cfg.devices.imu, cal);
  DecodingCapture capture(decoder);
  drv::ModbusClient client(mc, capture);
  client.open();
  ASSERT_EQ(drv::read_adc_serial(client), drv::ReadResult::Ok) << client.last_error();
  EXPECT_EQ(decoder.device_check(), drv::AdcImuDecoder::DeviceCheck::Match);

  // Twice the recording's read rate, so that no ring wraps between reads.
  const auto period = std::chrono::duration<double>(0.5 / cfg.devices.imu_link.poll_rate_hz);
  std::uint64_t busy = 0, failed_later = 0;
  while (p.running()) {
    const drv::ReadResult r = drv::poll_adc_card(client, cfg.devices.imu, decoder, drv::monotonic_ns());
    const bool ok = r == drv::ReadResult::Ok;
    // The server went away: the end of the recording (the exit follows the close).
    if (r == drv::ReadResult::Disconnected && p.wait(2.0) >= 0) break;
    // Refused only while the recording has not given the ring yet.
    (capture.blocks.size() > 1 ? failed_later : busy) += ok ? 0 : 1;
    std::this_thread::sleep_for(period);
  }
  std::string report;
  ASSERT_EQ(p.wait(10.0, &report), 0) << report;
  std::cout << pacing_line(report) << "\n";

  const RecordedStream& card = drive.stream(kCardStream);
  std::size_t ring_reads = 0;
  expect_recorded_in_order(capture.blocks, card, 4 + 2 * 2, ring_reads);  // not the serial read
  const std::uint64_t expected = recorded_scans(cfg, cal, card);
  EXPECT_GT(ring_reads, card.payloads.size());
  EXPECT_EQ(played(report, kCardStream), card.payloads.size()) << report;
  EXPECT_EQ(failed_later, 0u) << client.last_error();
  EXPECT_GT(busy, 0u) << "read before the first block, yet answered";
  EXPECT_EQ(counter(decoder, "bad_records"), 0u);
  EXPECT_EQ(counter(decoder, "bad_slots"), 0u);
  // The last blocks may play after the final read: at most one ring (K scans).
  EXPECT_GE(capture.samples + static_cast<std::uint64_t>(cfg.devices.imu.ring_size), expected);
  EXPECT_LE(capture.samples, expected);
  std::cout << "scans decoded " << capture.samples << " of " << expected << " recorded; " << ring_reads
            << " ring reads, " << busy << " failed (before the first block: server busy)\n";
}

INSTANTIATE_TEST_SUITE_P(Links, ReplayModbus, ::testing::Values(Link::Tcp, Link::Rtu));

TEST(ReplayModbusMag, TheFluxgateModulesRegistersAreServedAsRecordedAndDecoded) {
  SimulatedDrive drive(6.0, "[raw]\nmag_frames = \"modbus\"\n");
  const NavdConfig cfg = runtime::config_from_log(drive.navlog());
  const drv::MagModbusLayout& layout = cfg.devices.mag.modbus;
  ASSERT_EQ(cfg.devices.mag.transport, drv::MagTransport::Modbus);
  ReplayProcess p({drive.navlog(), "--delay", "0.5", "--mag-tcp", "0", "--gps-pty", drive.file("gps")});
  std::smatch m;
  const std::string endpoint = p.line_starting("stream " + std::to_string(cfg.devices.mag.stream) + " ");
  ASSERT_TRUE(std::regex_search(endpoint, m, std::regex("modbus tcp 127\\.0\\.0\\.1:([0-9]+)"))) << endpoint;
  drv::ModbusConfig mc;
  mc.link = drv::ModbusTcpLink{"127.0.0.1", std::stoi(m[1])};
  mc.unit = layout.unit;
  mc.stream = cfg.devices.mag.stream;
  mc.timeouts_before_reconnect = 0;
  drv::ModbusMagDecoder decoder(cfg.devices.mag);
  DecodingCapture capture(decoder);
  drv::ModbusClient client(mc, capture);
  client.open();
  // Twice the module's rate, so that every conversion is read at least once.
  const auto period = std::chrono::duration<double>(0.5 / layout.poll_rate_hz);
  std::uint16_t regs[8];
  while (p.running()) {
    client.read_input_registers(layout.first_register, layout.channels, regs);
    std::this_thread::sleep_for(period);
  }
  std::string report;
  ASSERT_EQ(p.wait(10.0, &report), 0) << report;
  const RecordedStream& module = drive.stream(cfg.devices.mag.stream);
  std::size_t reads = 0;
  const std::size_t distinct = expect_recorded_in_order(capture.blocks, module, 0, reads);
  EXPECT_EQ(played(report, cfg.devices.mag.stream), module.payloads.size()) << report;
  EXPECT_GE(distinct, module.payloads.size() * 9 / 10) << "of " << module.payloads.size();
  // The module has no counter: every read is a sample (docs/drivers_mag.md).
  EXPECT_EQ(capture.samples, reads);
  EXPECT_EQ(counter(decoder, "unexpected_blocks"), 0u);
  std::cout << distinct << " of " << module.payloads.size() << " recorded blocks read (" << reads
            << " reads)\n";
}

TEST(ReplayStop, SigintStopsThePlayWithItsReport) {
  SimulatedDrive drive(8.0);
  ReplayProcess p({drive.navlog(), "--gps-pty", drive.file("gps")});
  ASSERT_FALSE(p.line_starting("stream 1 ").empty());
  std::this_thread::sleep_for(std::chrono::seconds(1));
  p.signal(SIGINT);
  std::string report;
  ASSERT_EQ(p.wait(5.0, &report), 0) << report;
  EXPECT_NE(report.find("replay interrupted"), std::string::npos) << report;
  const std::uint64_t gps = played(report, kGpsStream);
  EXPECT_GT(gps, 0u) << report;
  EXPECT_LT(gps, drive.stream(kGpsStream).payloads.size()) << report;
  EXPECT_FALSE(pacing_line(report).empty()) << report;
}

TEST(ReplayPacing, DeadlinesFollowTheRecordedTimesDividedByTheSpeed) {
  const replay::Pacer pacer(4.0, 1'000'000'000, 50);
  EXPECT_EQ(pacer.deadline_ns(1'000'000'000), 50);
  EXPECT_EQ(pacer.deadline_ns(3'000'000'000), 50 + 500'000'000);
  EXPECT_THROW(replay::Pacer(0.0, 0, 0), std::invalid_argument);
}

TEST(ReplayPacing, FiguresAreNearestRankQuantiles) {
  // Ten values: the 99th percentile is the largest (rank ceil(9.9) = 10).
  replay::PacingLog log;
  for (const int v : {7, 3, 10, 1, 9, 5, 2, 8, 4, 6}) log.add(v * 1000);
  const replay::PacingFigures f = log.figures();
  EXPECT_EQ(f.count, 10u);
  EXPECT_EQ(f.p50_ns, 5'000);
  EXPECT_EQ(f.p99_ns, 10'000);
  EXPECT_EQ(f.max_ns, 10'000);
  EXPECT_EQ(replay::PacingLog().figures().count, 0u);
}

// A test source for the CAN path: a recorded frame as the replay sends it,
// received by the transport's receiver, is the same record again.
TEST(ReplayCan, AFrameSentIsTheRecordedFrameWhenReceived) {
  const std::uint8_t data[5] = {1, 2, 3, 4, 5};
  for (const std::uint32_t id : {0x101u, 0x18FF0010u | CAN_EFF_FLAG}) {
    std::vector<std::uint8_t> payload;
    drv::encode_can(id, data, 5, 0, payload);
    const drv::RawRecord rec{kCardStream, drv::RecordKind::CanFrame, 7, payload.data(), payload.size()};
    const auto frame = replay::to_can_frame(*drv::as_can(rec));
    ASSERT_TRUE(frame);
    struct Capture final : drv::RecordSink {
      void record(const drv::RawRecord& r) override { bytes.assign(r.data, r.data + r.size); }
      std::vector<std::uint8_t> bytes;
    } got;
    drv::StreamHealth health(1'000'000'000);
    drv::CanReceiver rx(kCardStream, got, health);
    rx.receive(*frame, 7);
    EXPECT_EQ(got.bytes, payload) << std::hex << id;
  }
  std::vector<std::uint8_t> err;
  drv::encode_can(CAN_ERR_FLAG | CAN_ERR_BUSOFF, data, 8, 0, err);
  EXPECT_FALSE(replay::to_can_frame(*drv::as_can({0, drv::RecordKind::CanFrame, 0, err.data(), err.size()})));
}

TEST(ReplayCan, AMissingInterfaceIsReportedAndTheOtherStreamsStillPlay) {
  NavdConfig cfg;
  cfg.devices.imu_link.kind = LinkKind::Can;
  cfg.devices.imu_link.interface = "navdnocan0";
  replay::Player player(cfg, "", {});
  EXPECT_NE(player.warnings().find("CAN interface navdnocan0: "), std::string::npos) << player.warnings();
  const std::string ep = player.endpoints();
  EXPECT_NE(ep.find("stream 0 (imu): not played: CAN interface navdnocan0"), std::string::npos) << ep;
  EXPECT_NE(ep.find("stream 1 (gps): pty /dev/pts/"), std::string::npos) << ep;
}

}  // namespace
}  // namespace navd::test
