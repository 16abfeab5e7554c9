// A Modbus TCP server that stops answering and comes back: a proxy on
// 127.0.0.1 in front of the replay's server. Each client connection gets one
// to the server and bytes pass both ways; held, the proxy still accepts
// connections but reads and drops what clients send, so their requests time
// out as with a hung device.
#pragma once

#include <atomic>
#include <thread>
#include <utility>
#include <vector>

namespace navd::test {

class TcpProxy {
 public:
  /// Throws std::runtime_error when it cannot listen.
  explicit TcpProxy(int server_port);
  ~TcpProxy();
  TcpProxy(const TcpProxy&) = delete;
  TcpProxy& operator=(const TcpProxy&) = delete;

  int port() const { return port_; }
  void hold(bool on) { hold_ = on; }
  int connections() const { return connections_; }

 private:
  void run();
  void accept_one();

  int server_port_, port_ = 0, listen_ = -1;
  std::vector<std::pair<int, int>> pairs_;  // client, server
  std::atomic<bool> hold_{false}, stop_{false};
  std::atomic<int> connections_{0};
  std::thread thread_;
};

}  // namespace navd::test
