#include "drivers/transport/modbus_client.h"

#include <modbus/modbus.h>

#include <cerrno>
#include <stdexcept>

#include "drivers/transport/clock.h"

namespace navd::drv {
namespace {

constexpr int kMaxRegisters = 125;  // MODBUS_MAX_READ_REGISTERS

std::string endpoint_name(const ModbusConfig& cfg) {
  if (const auto* rtu = std::get_if<ModbusRtuLink>(&cfg.link)) return "modbus rtu " + rtu->device;
  const auto& tcp = std::get<ModbusTcpLink>(cfg.link);
  return "modbus tcp " + tcp.host + ":" + std::to_string(tcp.port);
}

modbus_t* new_context(const ModbusConfig& cfg, const std::string& name) {
  if (const auto* rtu = std::get_if<ModbusRtuLink>(&cfg.link)) {
    if (rtu->device.empty()) throw std::invalid_argument("modbus rtu: empty device path");
    validate(rtu->line, rtu->device);
    return modbus_new_rtu(rtu->device.c_str(), rtu->line.baud, parity_char(rtu->line.parity),
                          rtu->line.data_bits, rtu->line.stop_bits);
  }
  const auto& tcp = std::get<ModbusTcpLink>(cfg.link);
  if (tcp.port < 1 || tcp.port > 65535)
    throw std::invalid_argument(name + ": port must be 1 .. 65535");
  return modbus_new_tcp(tcp.host.c_str(), tcp.port);
}

}  // namespace

ModbusFailure classify_modbus_errno(int err) {
  if (err == ETIMEDOUT) return ModbusFailure::Timeout;
  if (err >= EMBXILFUN && err <= EMBXGTAR) return ModbusFailure::Exception;
  if (err >= EMBBADCRC && err <= EMBBADSLAVE) return ModbusFailure::BadReply;
  return ModbusFailure::Disconnected;
}

ReadResult read_result(ModbusFailure f) {
  switch (f) {
    case ModbusFailure::Timeout:
    case ModbusFailure::BadReply: return ReadResult::Timeout;
    case ModbusFailure::Exception: return ReadResult::Exception;
    case ModbusFailure::Disconnected: return ReadResult::Disconnected;
  }
  return ReadResult::Disconnected;
}

ModbusClient::ModbusClient(const ModbusConfig& cfg, RecordSink& sink)
    : cfg_(cfg),
      sink_(sink),
      name_(endpoint_name(cfg)),
      health_(cfg.stale_after_ns),
      reconnector_(cfg.reconnect, health_) {
  const bool tcp = std::holds_alternative<ModbusTcpLink>(cfg.link);
  if (cfg.unit < (tcp ? 0 : 1) || cfg.unit > (tcp ? 255 : 247))
    throw std::invalid_argument(name_ + ": unit id " + std::to_string(cfg.unit) + " out of range");
  if (cfg.response_timeout_ns <= 0 || cfg.timeouts_before_reconnect < 0)
    throw std::invalid_argument(name_ + ": response_timeout must be > 0, timeouts_before_reconnect >= 0");
  ctx_ = new_context(cfg, name_);
  if (!ctx_) throw std::invalid_argument(name_ + ": " + modbus_strerror(errno));
  const auto us = cfg.response_timeout_ns / 1000;
  if (modbus_set_slave(ctx_, cfg.unit) != 0 ||
      modbus_set_response_timeout(ctx_, static_cast<std::uint32_t>(us / 1'000'000),
                                  static_cast<std::uint32_t>(us % 1'000'000)) != 0) {
    const std::string why = modbus_strerror(errno);
    modbus_free(ctx_);
    throw std::invalid_argument(name_ + ": " + why);
  }
}

ModbusClient::~ModbusClient() {
  close();
  modbus_free(ctx_);
}

void ModbusClient::open() {
  close();
  if (!try_connect()) throw std::runtime_error(last_error_);
  wanted_open_ = true;
}

void ModbusClient::close() {
  if (connected_) modbus_close(ctx_);
  connected_ = false;
  wanted_open_ = false;
  reconnector_.clear();
}

bool ModbusClient::try_connect() {
  if (modbus_connect(ctx_) != 0) {
    last_error_ = name_ + ": connect: " + modbus_strerror(errno);
    modbus_close(ctx_);  // RTU: the tty may be open with its settings refused
    return false;
  }
  connected_ = true;
  consecutive_timeouts_ = 0;
  return true;
}

void ModbusClient::drop_link() {
  modbus_close(ctx_);
  connected_ = false;
  reconnector_.lost(monotonic_ns());
}

ReadResult ModbusClient::read_input_registers(int address, int count, std::uint16_t* regs) {
  return read(4, address, count, regs);
}

ReadResult ModbusClient::read_holding_registers(int address, int count, std::uint16_t* regs) {
  return read(3, address, count, regs);
}

ReadResult ModbusClient::read(std::uint8_t function, int address, int count, std::uint16_t* regs) {
  if (count < 1 || count > kMaxRegisters || address < 0 || address + count > 65536)
    throw std::invalid_argument(name_ + ": cannot read " + std::to_string(count) +
                                " registers from " + std::to_string(address));
  if (!wanted_open_) {
    last_error_ = name_ + ": not open";
    return ReadResult::Disconnected;
  }
  if (!reconnector_.ensure_up(cfg_.response_timeout_ns, [this] { return try_connect(); }))
    return ReadResult::Disconnected;
  const int rc = function == 4 ? modbus_read_input_registers(ctx_, address, count, regs)
                               : modbus_read_registers(ctx_, address, count, regs);
  const std::int64_t t_ns = monotonic_ns();
  if (rc == count) {
    consecutive_timeouts_ = 0;
    encode_modbus(function, static_cast<std::uint8_t>(cfg_.unit),
                  static_cast<std::uint16_t>(address), regs, static_cast<std::size_t>(count), buf_);
    health_.data(t_ns, 2 * static_cast<std::size_t>(count));
    reconnector_.delivered();
    sink_.record(RawRecord{cfg_.stream, RecordKind::ModbusRegisters, t_ns, buf_.data(), buf_.size()});
    return ReadResult::Ok;
  }
  const int err = rc < 0 ? errno : EMBMDATA;
  last_error_ = name_ + ": read " + std::to_string(count) + " registers at " +
                std::to_string(address) + ": " + modbus_strerror(err);
  const ModbusFailure f = classify_modbus_errno(err);
  switch (f) {
    case ModbusFailure::Exception: health_.exception(); break;
    case ModbusFailure::Timeout: health_.timeout(); break;
    case ModbusFailure::BadReply: health_.bad_reply(); break;
    case ModbusFailure::Disconnected: drop_link(); return ReadResult::Disconnected;
  }
  if (f == ModbusFailure::Exception) {
    consecutive_timeouts_ = 0;
    return ReadResult::Exception;
  }
  // A late or corrupted reply must not be taken for the next request's.
  modbus_flush(ctx_);
  if (cfg_.timeouts_before_reconnect > 0 && ++consecutive_timeouts_ >= cfg_.timeouts_before_reconnect)
    drop_link();
  return ReadResult::Timeout;
}

}  // namespace navd::drv
