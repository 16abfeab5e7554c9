#include "tests/transport/modbus_server.h"

#include <modbus/modbus.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>

namespace navd::test {
namespace {

constexpr int kPollMs = 20;  // how soon the thread sees stop()

}  // namespace

ModbusServer::ModbusServer(const ModbusServerConfig& cfg, std::vector<std::uint16_t> input,
                           std::vector<std::uint16_t> holding)
    : cfg_(cfg), input_(std::move(input)), holding_(std::move(holding)) {}

ModbusServer::~ModbusServer() { stop(); }

void ModbusServer::start() {
  stop();
  ctx_ = cfg_.tcp ? modbus_new_tcp("127.0.0.1", cfg_.port)
                  : modbus_new_rtu(cfg_.device.c_str(), cfg_.baud, cfg_.parity, 8, 1);
  if (!ctx_) throw std::runtime_error(std::string("test server: ") + modbus_strerror(errno));
  modbus_set_slave(ctx_, cfg_.unit);
  modbus_set_indication_timeout(ctx_, 0, kPollMs * 1000);
  if (cfg_.tcp) {
    listen_fd_ = modbus_tcp_listen(ctx_, 1);
    if (listen_fd_ < 0) throw std::runtime_error(std::string("test server: listen: ") + modbus_strerror(errno));
    sockaddr_in a{};
    socklen_t len = sizeof a;
    getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
    cfg_.port = ntohs(a.sin_port);
  } else if (modbus_connect(ctx_) != 0) {
    throw std::runtime_error("test server: open " + cfg_.device + ": " + modbus_strerror(errno));
  }
  map_ = modbus_mapping_new(0, 0, static_cast<int>(holding_.size()), static_cast<int>(input_.size()));
  std::copy(input_.begin(), input_.end(), map_->tab_input_registers);
  std::copy(holding_.begin(), holding_.end(), map_->tab_registers);
  stop_ = false;
  thread_ = std::thread([this] { serve(); });
}

void ModbusServer::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (listen_fd_ >= 0) ::close(listen_fd_);
  listen_fd_ = -1;
  if (ctx_) {
    modbus_close(ctx_);
    modbus_free(ctx_);
  }
  ctx_ = nullptr;
  if (map_) modbus_mapping_free(map_);
  map_ = nullptr;
}

void ModbusServer::serve() {
  if (!cfg_.tcp) return serve_connection();
  while (!stop_) {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, kPollMs) <= 0) continue;
    int s = listen_fd_;
    if (modbus_tcp_accept(ctx_, &s) < 0) continue;
    serve_connection();
    modbus_close(ctx_);
  }
}

void ModbusServer::set_input(int first, std::vector<std::uint16_t> regs) {
  const std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_first_ = first;
  pending_ = std::move(regs);
}

void ModbusServer::serve_connection() {
  std::uint8_t query[MODBUS_MAX_ADU_LENGTH];
  while (!stop_) {
    const int rc = modbus_receive(ctx_, query);
    if (rc > 0) {
      ++requests_;
      {
        const std::lock_guard<std::mutex> lock(pending_mutex_);
        std::copy(pending_.begin(), pending_.end(), map_->tab_input_registers + pending_first_);
        pending_.clear();
      }
      if (!silent_) modbus_reply(ctx_, query, rc, map_);
    } else if (rc < 0 && errno != ETIMEDOUT && errno < MODBUS_ENOBASE) {
      return;  // the client or the line went away
    }
  }
}

}  // namespace navd::test
