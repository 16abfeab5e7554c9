#include "tools/replay/register_server.h"

#include <modbus/modbus.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>

namespace navd::replay {
namespace {

constexpr int kRegisters = 65536;  // the whole address space: any recorded block fits

std::runtime_error modbus_failure(const std::string& where, const char* call) {
  return std::runtime_error(where + ": " + call + ": " + modbus_strerror(errno));
}

}  // namespace

RegisterServer::RegisterServer(const RegisterTarget& target)
    : target_(target), known_input_(kRegisters), known_holding_(kRegisters) {
  const std::string where = target.tcp ? "modbus tcp 127.0.0.1:" + std::to_string(target.port)
                                       : "modbus rtu pty";
  if (target.tcp) {
    ctx_ = modbus_new_tcp("127.0.0.1", target.port);
    if (!ctx_) throw modbus_failure(where, "modbus_new_tcp");
    listen_fd_ = modbus_tcp_listen(ctx_, 4);
    if (listen_fd_ < 0) {
      modbus_free(ctx_);
      throw modbus_failure(where, "listen");
    }
    sockaddr_in a{};
    socklen_t len = sizeof a;
    getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  } else {
    pty_ = std::make_unique<PtyLink>(target.symlink);
    // The RTU backend reads and writes ctx->s; the pty master is the far end
    // of the line the client opens, so it is set directly, never "connected".
    ctx_ = modbus_new_rtu(pty_->slave_path().c_str(), 115200, 'N', 8, 1);
    if (!ctx_) throw modbus_failure(where, "modbus_new_rtu");
    modbus_set_slave(ctx_, target.unit);
    modbus_set_socket(ctx_, pty_->master());
  }
  map_ = modbus_mapping_new(0, 0, kRegisters, kRegisters);
  if (!map_) {
    if (listen_fd_ >= 0) ::close(listen_fd_);
    modbus_free(ctx_);
    throw modbus_failure(where, "modbus_mapping_new");
  }
}

RegisterServer::~RegisterServer() {
  for (const int fd : clients_) ::close(fd);
  if (listen_fd_ >= 0) ::close(listen_fd_);
  modbus_mapping_free(map_);
  modbus_free(ctx_);  // not modbus_close: the fds are closed here and by the pty
}

bool RegisterServer::play(const drv::RawRecord& r) {
  const auto b = drv::as_modbus(r);
  if (!b || (b->function != 3 && b->function != 4) || b->address + b->count > kRegisters) return false;
  std::uint16_t* table = b->function == 4 ? map_->tab_input_registers : map_->tab_registers;
  for (std::size_t i = 0; i < b->count; ++i) table[b->address + i] = b->reg(i);
  mark_known(b->function == 4 ? known_input_ : known_holding_, b->address, static_cast<int>(b->count));
  ++blocks_;
  return true;
}

void RegisterServer::seed_input(int address, const std::uint16_t* regs, int count) {
  std::copy(regs, regs + count, map_->tab_input_registers + address);
  mark_known(known_input_, address, count);
}

void RegisterServer::mark_known(std::vector<bool>& table, int address, int count) {
  std::fill(table.begin() + address, table.begin() + address + count, true);
}

bool RegisterServer::known(const std::uint8_t* q) const {
  const int h = modbus_get_header_length(ctx_);
  const int function = q[h];
  if (function != 3 && function != 4) return true;  // libmodbus answers the rest itself
  const int address = (q[h + 1] << 8) | q[h + 2];
  const int count = (q[h + 3] << 8) | q[h + 4];
  const std::vector<bool>& table = function == 4 ? known_input_ : known_holding_;
  if (address + count > kRegisters) return true;  // libmodbus replies "illegal data address"
  return std::all_of(table.begin() + address, table.begin() + address + count, [](bool k) { return k; });
}

void RegisterServer::poll_fds(std::vector<pollfd>& out) const {
  if (pty_) out.push_back({pty_->master(), POLLIN, 0});
  if (listen_fd_ >= 0) out.push_back({listen_fd_, POLLIN, 0});
  for (const int fd : clients_) out.push_back({fd, POLLIN, 0});
}

bool RegisterServer::serve(const pollfd& p) {
  if (pty_ && p.fd == pty_->master()) {
    if (p.revents & POLLIN) answer(p.fd);
    return true;
  }
  if (p.fd == listen_fd_) {
    if (!(p.revents & POLLIN)) return true;
    const int fd = ::accept(listen_fd_, nullptr, nullptr);
    if (fd >= 0) {
      clients_.push_back(fd);
      ++accepted_;
    }
    return true;
  }
  if (std::find(clients_.begin(), clients_.end(), p.fd) == clients_.end()) return false;
  if (p.revents & POLLIN) answer(p.fd);
  else if (p.revents & (POLLHUP | POLLERR)) drop_client(p.fd);
  return true;
}

void RegisterServer::answer(int fd) {
  std::uint8_t query[MODBUS_MAX_ADU_LENGTH];
  modbus_set_socket(ctx_, fd);
  const int rc = modbus_receive(ctx_, query);
  if (rc > 0) {
    ++requests_;
    if (known(query)) {
      modbus_reply(ctx_, query, rc, map_);
    } else {
      ++busy_;
      modbus_reply_exception(ctx_, query, MODBUS_EXCEPTION_SLAVE_OR_SERVER_BUSY);
    }
  } else if (rc < 0) {
    // A frame libmodbus could not take (bad CRC, cut short) on the RTU line
    // is the client's to retry; on TCP an error is the connection's end.
    if (errno != ECONNRESET) ++bad_requests_;
    if (!pty_) drop_client(fd);
  }
}

void RegisterServer::drop_client(int fd) {
  ::close(fd);
  clients_.erase(std::remove(clients_.begin(), clients_.end(), fd), clients_.end());
}

const std::string& RegisterServer::rtu_path() const {
  static const std::string none;
  return pty_ ? pty_->path() : none;
}

std::string RegisterServer::endpoint() const {
  if (!pty_) return "modbus tcp 127.0.0.1:" + std::to_string(port_);
  return "modbus rtu " + pty_->path() + " unit " + std::to_string(target_.unit);
}

void RegisterServer::visit_counters(const drv::CounterVisitor& v) const {
  v("blocks", blocks_);
  v("requests", requests_);
  v("busy", busy_);
  v("clients", accepted_);
  v("bad_requests", bad_requests_);
}

}  // namespace navd::replay
