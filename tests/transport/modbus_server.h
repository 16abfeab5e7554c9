// A libmodbus server (slave) in its own thread for the Modbus tests, serving
// given input and holding registers. It can stay silent (requests received
// and dropped: the client times out) and be stopped and started again (the
// device going away and coming back).
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

struct _modbus;
struct _modbus_mapping_t;

namespace navd::test {

struct ModbusServerConfig {
  bool tcp = true;
  std::string device;  // RTU: the tty (one end of a socat pair)
  int baud = 115200;
  char parity = 'N';
  int unit = 1;        // RTU slave id
  int port = 0;        // TCP on 127.0.0.1; 0: a free port (port() after start)
};

class ModbusServer {
 public:
  ModbusServer(const ModbusServerConfig& cfg, std::vector<std::uint16_t> input,
               std::vector<std::uint16_t> holding);
  ~ModbusServer();
  ModbusServer(const ModbusServer&) = delete;
  ModbusServer& operator=(const ModbusServer&) = delete;

  /// Opens the tty or binds the port (throws std::runtime_error), then serves.
  void start();
  /// Stops serving and closes everything (a TCP client sees its connection reset).
  void stop();
  void set_silent(bool silent) { silent_ = silent; }
  /// The input registers from `first` on become `regs` before the next reply
  /// (a device whose data changes between polls).
  void set_input(int first, std::vector<std::uint16_t> regs);
  int port() const { return cfg_.port; }
  /// Requests received so far (answered or not).
  int requests() const { return requests_; }

 private:
  void serve();
  void serve_connection();

  ModbusServerConfig cfg_;
  std::vector<std::uint16_t> input_, holding_;
  std::mutex pending_mutex_;
  int pending_first_ = 0;
  std::vector<std::uint16_t> pending_;
  _modbus* ctx_ = nullptr;
  _modbus_mapping_t* map_ = nullptr;
  int listen_fd_ = -1;
  std::atomic<bool> stop_{false}, silent_{false};
  std::atomic<int> requests_{0};
  std::thread thread_;
};

}  // namespace navd::test
