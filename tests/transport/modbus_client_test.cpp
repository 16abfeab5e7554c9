#include "drivers/transport/modbus_client.h"

#include <gtest/gtest.h>
#include <modbus/modbus.h>

#include <algorithm>
#include <cerrno>
#include <memory>
#include <stdexcept>

#include "drivers/transport/clock.h"
#include "tests/transport/adc_registers.h"
#include "tests/transport/capture_sink.h"
#include "tests/transport/modbus_server.h"
#include "tests/transport/socat_pair.h"
#include "tests/support/temp_dir.h"

namespace navd::drv {
namespace {

using test::adc_register_map;
using test::CaptureSink;
using test::kAdcRingAddress;
using test::kAdcRingCount;
using test::ModbusServer;
using test::ModbusServerConfig;

constexpr std::int64_t kMs = 1'000'000;
constexpr std::uint32_t kSerial = 0x0001e240;
const std::vector<std::uint16_t> kHolding{0x1234, 0xabcd, 7};

// Checks that `r` is exactly the block of `map` from address, count registers.
void expect_block(const test::CapturedRecord& r, std::uint8_t function, std::uint8_t unit,
                  int address, int count, const std::vector<std::uint16_t>& map) {
  std::vector<std::uint8_t> want;
  encode_modbus(function, unit, static_cast<std::uint16_t>(address), map.data() + address,
                static_cast<std::size_t>(count), want);
  EXPECT_EQ(r.kind, RecordKind::ModbusRegisters);
  EXPECT_EQ(r.bytes, want);
  const auto b = as_modbus(r.view());
  ASSERT_TRUE(b);
  EXPECT_EQ(b->count, static_cast<std::size_t>(count));
}

// The checks shared by RTU and TCP: one read of the ADC ring, an exception
// reply, holding registers, a silent server.
void exercise(ModbusClient& client, ModbusServer& server, CaptureSink& sink, std::uint8_t unit) {
  const auto map = adc_register_map(kSerial, 1006);
  std::uint16_t regs[125] = {};

  const std::int64_t before = monotonic_ns();
  ASSERT_EQ(client.read_input_registers(kAdcRingAddress, kAdcRingCount, regs), ReadResult::Ok)
      << client.last_error();
  const std::int64_t after = monotonic_ns();
  EXPECT_TRUE(std::equal(regs, regs + kAdcRingCount, map.begin() + kAdcRingAddress));
  ASSERT_EQ(sink.records.size(), 1u);
  EXPECT_EQ(sink.records[0].stream, 0);
  expect_block(sink.records[0], 4, unit, kAdcRingAddress, kAdcRingCount, map);
  EXPECT_GE(sink.records[0].t_ns, before);
  EXPECT_LE(sink.records[0].t_ns, after);
  EXPECT_EQ(client.health().counters().reads, 1u);
  EXPECT_EQ(client.health().counters().bytes, 240u);

  // Beyond the 122 registers of the map: illegal data address, nothing recorded.
  EXPECT_EQ(client.read_input_registers(100, 30, regs), ReadResult::Exception);
  EXPECT_EQ(client.health().counters().exceptions, 1u);
  EXPECT_NE(client.last_error().find(modbus_strerror(EMBXILADD)), std::string::npos)
      << client.last_error();
  EXPECT_EQ(sink.records.size(), 1u);

  ASSERT_EQ(client.read_holding_registers(0, 3, regs), ReadResult::Ok) << client.last_error();
  ASSERT_EQ(sink.records.size(), 2u);
  expect_block(sink.records[1], 3, unit, 0, 3, kHolding);

  // No answer: a timeout per read, counted, nothing recorded; the third in a
  // row drops the link (timeouts_before_reconnect = 3), which is then reopened.
  server.set_silent(true);
  const std::int64_t t0 = monotonic_ns();
  EXPECT_EQ(client.read_input_registers(kAdcRingAddress, kAdcRingCount, regs), ReadResult::Timeout);
  EXPECT_GE(monotonic_ns() - t0, 50 * kMs);  // the response timeout
  EXPECT_EQ(client.read_input_registers(0, 3, regs), ReadResult::Timeout);
  EXPECT_EQ(client.read_input_registers(0, 3, regs), ReadResult::Timeout);
  EXPECT_EQ(client.health().counters().timeouts, 3u);
  EXPECT_EQ(client.health().counters().disconnects, 1u);
  EXPECT_EQ(sink.records.size(), 2u);
  server.set_silent(false);
  ReadResult r = ReadResult::Disconnected;
  for (int i = 0; i < 20 && r != ReadResult::Ok; ++i) r = client.read_input_registers(0, 3, regs);
  ASSERT_EQ(r, ReadResult::Ok) << client.last_error();
  EXPECT_EQ(client.health().counters().reconnects, 1u);
  ASSERT_EQ(sink.records.size(), 3u);
  expect_block(sink.records[2], 4, unit, 0, 3, map);
}

ModbusConfig tcp_config(int port) {
  ModbusConfig cfg;
  cfg.link = ModbusTcpLink{"127.0.0.1", port};
  cfg.unit = 1;
  cfg.response_timeout_ns = 50 * kMs;
  cfg.reconnect = {10 * kMs, 2.0, 40 * kMs};
  return cfg;
}

TEST(ModbusTcp, ReadsExceptionsTimeoutsAgainstALibmodbusServer) {
  ModbusServer server({}, adc_register_map(kSerial, 1006), kHolding);
  server.start();
  CaptureSink sink;
  ModbusClient client(tcp_config(server.port()), sink);
  EXPECT_EQ(client.name(), "modbus tcp 127.0.0.1:" + std::to_string(server.port()));
  client.open();
  exercise(client, server, sink, 1);
}

TEST(ModbusTcp, ServerThatGoesAwayAndComesBackIsReconnectedOnTheBackoff) {
  ModbusServer server({}, adc_register_map(kSerial, 1006), kHolding);
  server.start();
  CaptureSink sink;
  ModbusClient client(tcp_config(server.port()), sink);
  client.open();
  std::uint16_t regs[3];
  ASSERT_EQ(client.read_input_registers(0, 3, regs), ReadResult::Ok);

  server.stop();
  EXPECT_EQ(client.read_input_registers(0, 3, regs), ReadResult::Disconnected);
  EXPECT_EQ(client.health().counters().disconnects, 1u);
  EXPECT_TRUE(client.health().stale(monotonic_ns()));
  // While it is away every read waits at most the response timeout for the
  // next attempt, which fails (connection refused) and backs off further.
  for (int i = 0; i < 6; ++i) {
    const std::int64_t t0 = monotonic_ns();
    EXPECT_EQ(client.read_input_registers(0, 3, regs), ReadResult::Disconnected);
    EXPECT_LT(monotonic_ns() - t0, 200 * kMs);
  }
  EXPECT_GE(client.health().counters().reconnect_failures, 2u);
  EXPECT_NE(client.last_error().find("connect: Connection refused"), std::string::npos)
      << client.last_error();

  server.start();  // the same port
  ReadResult r = ReadResult::Disconnected;
  for (int i = 0; i < 20 && r != ReadResult::Ok; ++i) r = client.read_input_registers(0, 3, regs);
  ASSERT_EQ(r, ReadResult::Ok) << client.last_error();
  EXPECT_EQ(client.health().counters().reconnects, 1u);
  EXPECT_EQ(regs[0], kSerial >> 16);
  EXPECT_EQ(regs[1], kSerial & 0xffff);
  EXPECT_EQ(sink.records.size(), 2u);
  EXPECT_FALSE(client.health().stale(monotonic_ns()));
}

TEST(ModbusTcp, OpenFailsNamingTheEndpointAndTheReason) {
  // A port nothing listens on: bind a server, learn its port, stop it.
  int port = 0;
  {
    ModbusServer s({}, {0}, {0});
    s.start();
    port = s.port();
  }
  CaptureSink sink;
  ModbusClient client(tcp_config(port), sink);
  try {
    client.open();
    FAIL() << "connected to a closed port";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "modbus tcp 127.0.0.1:" + std::to_string(port) + ": connect: Connection refused");
  }
  std::uint16_t regs[1];
  EXPECT_EQ(client.read_input_registers(0, 1, regs), ReadResult::Disconnected);
  EXPECT_EQ(client.last_error(), "modbus tcp 127.0.0.1:" + std::to_string(port) + ": not open");
}

TEST(ModbusClient, ConfigAndRequestsAreValidated) {
  CaptureSink sink;
  ModbusConfig cfg = tcp_config(502);
  cfg.unit = 300;
  EXPECT_THROW(ModbusClient(cfg, sink), std::invalid_argument);
  cfg = tcp_config(70000);
  EXPECT_THROW(ModbusClient(cfg, sink), std::invalid_argument);
  cfg = tcp_config(502);
  cfg.response_timeout_ns = 0;
  EXPECT_THROW(ModbusClient(cfg, sink), std::invalid_argument);
  cfg.link = ModbusRtuLink{"/dev/ttyUSB0", {12345}};
  cfg.response_timeout_ns = 50 * kMs;
  EXPECT_THROW(ModbusClient(cfg, sink), std::invalid_argument);
  ModbusClient ok(tcp_config(502), sink);
  std::uint16_t regs[126];
  EXPECT_THROW(ok.read_input_registers(0, 126, regs), std::invalid_argument);
  EXPECT_THROW(ok.read_input_registers(65535, 2, regs), std::invalid_argument);
}

TEST(ModbusClient, ErrnoValuesAreClassifiedByKind) {
  EXPECT_EQ(classify_modbus_errno(ETIMEDOUT), ModbusFailure::Timeout);
  for (int e : {EMBXILFUN, EMBXILADD, EMBXILVAL, EMBXSFAIL, EMBXSBUSY, EMBXGTAR})
    EXPECT_EQ(classify_modbus_errno(e), ModbusFailure::Exception) << e;
  for (int e : {EMBBADCRC, EMBBADDATA, EMBBADEXC, EMBUNKEXC, EMBMDATA, EMBBADSLAVE})
    EXPECT_EQ(classify_modbus_errno(e), ModbusFailure::BadReply) << e;
  for (int e : {ECONNRESET, EPIPE, EIO, EBADF, ECONNREFUSED, ENOENT})
    EXPECT_EQ(classify_modbus_errno(e), ModbusFailure::Disconnected) << e;
  EXPECT_EQ(read_result(ModbusFailure::BadReply), ReadResult::Timeout);
  EXPECT_EQ(read_result(ModbusFailure::Exception), ReadResult::Exception);
}

// RTU across a socat pty pair: the client on one end, a libmodbus RTU server
// (slave 5) on the other.
class ModbusRtu : public ::testing::Test {
 protected:
  void SetUp() override { pair_.start(); }
  ModbusConfig config() const {
    ModbusConfig cfg;
    cfg.link = ModbusRtuLink{pair_.a(), {115200, 8, Parity::Even, 1}};
    cfg.unit = 5;
    cfg.response_timeout_ns = 50 * kMs;
    cfg.reconnect = {10 * kMs, 2.0, 40 * kMs};
    return cfg;
  }
  ModbusServerConfig server_config() const {
    ModbusServerConfig s;
    s.tcp = false;
    s.device = pair_.b();
    s.parity = 'E';
    s.unit = 5;
    return s;
  }
  test::TempDir dir_;
  test::SocatPair pair_{dir_.file("master"), dir_.file("slave")};
};

TEST_F(ModbusRtu, ReadsExceptionsTimeoutsAcrossAPtyPair) {
  ModbusServer server(server_config(), adc_register_map(kSerial, 1006), kHolding);
  server.start();
  CaptureSink sink;
  ModbusClient client(config(), sink);
  EXPECT_EQ(client.name(), "modbus rtu " + pair_.a());
  client.open();
  exercise(client, server, sink, 5);
}

TEST_F(ModbusRtu, AnotherSlaveIdIsATimeout) {
  ModbusServerConfig sc = server_config();
  sc.unit = 6;
  ModbusServer server(sc, adc_register_map(kSerial, 1006), kHolding);
  server.start();
  CaptureSink sink;
  ModbusClient client(config(), sink);
  client.open();
  std::uint16_t regs[3];
  EXPECT_EQ(client.read_input_registers(0, 3, regs), ReadResult::Timeout);
  EXPECT_EQ(client.health().counters().timeouts, 1u);
  EXPECT_TRUE(sink.records.empty());
}

TEST_F(ModbusRtu, LineThatDisappearsAndComesBackIsReopened) {
  auto server = std::make_unique<ModbusServer>(server_config(), adc_register_map(kSerial, 1006),
                                               kHolding);
  server->start();
  CaptureSink sink;
  ModbusClient client(config(), sink);
  client.open();
  std::uint16_t regs[3];
  ASSERT_EQ(client.read_input_registers(0, 3, regs), ReadResult::Ok) << client.last_error();

  server->stop();
  pair_.stop();  // both ptys vanish: EIO on the client's tty
  ReadResult r = ReadResult::Ok;
  for (int i = 0; i < 5 && r != ReadResult::Disconnected; ++i) r = client.read_input_registers(0, 3, regs);
  EXPECT_EQ(r, ReadResult::Disconnected) << client.last_error();
  EXPECT_EQ(client.health().counters().disconnects, 1u);

  pair_.start();
  server = std::make_unique<ModbusServer>(server_config(), adc_register_map(kSerial, 1006), kHolding);
  server->start();
  for (int i = 0; i < 20 && r != ReadResult::Ok; ++i) r = client.read_input_registers(0, 3, regs);
  ASSERT_EQ(r, ReadResult::Ok) << client.last_error();
  EXPECT_EQ(client.health().counters().reconnects, 1u);
  EXPECT_EQ(sink.records.size(), 2u);
}

TEST(ModbusRtuOpen, MissingDeviceFailsNamingIt) {
  CaptureSink sink;
  ModbusConfig cfg;
  cfg.link = ModbusRtuLink{"/nonexistent/ttyADC", {}};
  ModbusClient client(cfg, sink);
  try {
    client.open();
    FAIL() << "opened a missing tty";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "modbus rtu /nonexistent/ttyADC: connect: No such file or directory");
  }
}

}  // namespace
}  // namespace navd::drv
