// A Modbus master through libmodbus 3.1.x, on a serial line (RTU) or TCP:
// the ADC card's and the fluxgate ADC module's transport. Each successful
// read goes to the RecordSink as a ModbusRegisters record stamped with
// CLOCK_MONOTONIC when the reply had arrived (modbus_read_* returned).
// Failures come back as a ReadResult, are counted by kind, and a lost link
// is reopened (modbus_close + modbus_connect) on the reconnect backoff; a
// read never throws for what the device or the link does.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "drivers/raw_record.h"
#include "drivers/transport/backoff.h"
#include "drivers/transport/reconnector.h"
#include "drivers/transport/register_reader.h"
#include "drivers/serial_line.h"
#include "drivers/transport/stream_health.h"

struct _modbus;

namespace navd::drv {

struct ModbusRtuLink {
  std::string device;  // tty path
  SerialLine line{115200};
};

struct ModbusTcpLink {
  std::string host = "127.0.0.1";  // IPv4 address (modbus_new_tcp takes no names)
  int port = 502;
};

struct ModbusConfig {
  std::variant<ModbusRtuLink, ModbusTcpLink> link;
  int unit = 1;  // slave / unit id: 1 .. 247 (TCP: 0 .. 255)
  std::int64_t response_timeout_ns = 100'000'000;  // modbus_set_response_timeout
  /// Consecutive timeouts after which the link counts as lost (a half-open
  /// TCP connection, a device that hung): closed, reopened on the backoff. 0: never.
  int timeouts_before_reconnect = 3;
  std::uint16_t stream = 0;  // RawRecord::stream of the register blocks
  BackoffConfig reconnect;
  std::int64_t stale_after_ns = 1'000'000'000;
};

/// What a failed libmodbus call's errno means for the link.
enum class ModbusFailure {
  Timeout,       // ETIMEDOUT: no reply within the response timeout
  Exception,     // EMBXILFUN .. EMBXGTAR: the device answered with an exception code
  BadReply,      // EMBBADCRC, EMBBADDATA, EMBBADEXC, EMBUNKEXC, EMBMDATA, EMBBADSLAVE
  Disconnected,  // anything else (ECONNRESET, EPIPE, EIO, EBADF, ...): the link is gone
};
ModbusFailure classify_modbus_errno(int err);
/// The ReadResult of a failure: a bad reply is a reply lost (Timeout).
ReadResult read_result(ModbusFailure f);

class ModbusClient final : public RegisterReader {
 public:
  /// Validates the config and creates the libmodbus context (std::invalid_argument
  /// naming the endpoint); does not connect.
  ModbusClient(const ModbusConfig& cfg, RecordSink& sink);
  ~ModbusClient() override;
  ModbusClient(const ModbusClient&) = delete;
  ModbusClient& operator=(const ModbusClient&) = delete;

  /// Connects; throws std::runtime_error
  /// "modbus tcp 127.0.0.1:502: connect: Connection refused".
  void open();
  /// Disconnects; reads then return Disconnected without trying to reconnect.
  void close();
  bool is_open() const { return connected_; }

  /// Function 4. count 1 .. 125, address 0 .. 65535 - count (else
  /// std::invalid_argument: a caller's bug, not the device's). While the link
  /// is down, waits at most the response timeout for the next reopen attempt.
  ReadResult read_input_registers(int address, int count, std::uint16_t* regs) override;
  /// Function 3, the same otherwise.
  ReadResult read_holding_registers(int address, int count, std::uint16_t* regs);
  const std::string& last_error() const override { return last_error_; }
  /// "modbus rtu /dev/ttyUSB1" or "modbus tcp 10.0.0.5:502".
  const std::string& name() const { return name_; }

  const StreamHealth& health() const { return health_; }
  const Reconnector& reconnector() const { return reconnector_; }
  void visit_counters(const CounterVisitor& v) const { health_.visit_counters(v); }

 private:
  ReadResult read(std::uint8_t function, int address, int count, std::uint16_t* regs);
  bool try_connect();
  void drop_link();

  ModbusConfig cfg_;
  RecordSink& sink_;
  std::string name_;
  _modbus* ctx_ = nullptr;
  StreamHealth health_;
  Reconnector reconnector_;
  std::vector<std::uint8_t> buf_;
  std::string last_error_;
  int consecutive_timeouts_ = 0;
  bool connected_ = false;
  bool wanted_open_ = false;
};

}  // namespace navd::drv
