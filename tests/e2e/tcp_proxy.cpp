#include "tests/e2e/tcp_proxy.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>

namespace navd::test {
namespace {

sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

}  // namespace

TcpProxy::TcpProxy(int server_port) : server_port_(server_port) {
  listen_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a = loopback(0);
  if (bind(listen_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_, 8) != 0)
    throw std::runtime_error("proxy: cannot listen on 127.0.0.1");
  socklen_t n = sizeof a;
  getsockname(listen_, reinterpret_cast<sockaddr*>(&a), &n);
  port_ = ntohs(a.sin_port);
  thread_ = std::thread([this] { run(); });
}

TcpProxy::~TcpProxy() {
  stop_ = true;
  thread_.join();
  for (auto [c, s] : pairs_) {
    ::close(c);
    ::close(s);
  }
  ::close(listen_);
}

void TcpProxy::accept_one() {
  const int c = accept4(listen_, nullptr, nullptr, SOCK_CLOEXEC);
  if (c < 0) return;
  const int s = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const sockaddr_in a = loopback(server_port_);
  if (connect(s, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    ::close(c);
    ::close(s);
    return;
  }
  pairs_.emplace_back(c, s);
  ++connections_;
}

void TcpProxy::run() {
  char buf[4096];
  while (!stop_) {
    std::vector<pollfd> p{{listen_, POLLIN, 0}};
    for (auto [c, s] : pairs_) {
      p.push_back({c, POLLIN, 0});
      p.push_back({s, POLLIN, 0});
    }
    if (::poll(p.data(), p.size(), 20) <= 0) continue;
    if (p[0].revents & POLLIN) accept_one();
    std::vector<std::pair<int, int>> alive;
    for (std::size_t i = 0; i < (p.size() - 1) / 2; ++i) {
      auto [c, s] = pairs_[i];
      bool open = true;
      for (int side = 0; side < 2 && open; ++side) {
        const pollfd& q = p[1 + 2 * i + side];
        if (!q.revents) continue;
        const ssize_t n = ::read(q.fd, buf, sizeof buf);
        if (n <= 0) {
          open = false;
          break;
        }
        // Held: the requests go nowhere, so no answer comes.
        if (!hold_) ::send(side == 0 ? s : c, buf, static_cast<std::size_t>(n), MSG_NOSIGNAL);
      }
      if (open) {
        alive.emplace_back(c, s);
      } else {
        ::close(c);
        ::close(s);
      }
    }
    // Connections accepted in this round come after the polled ones.
    alive.insert(alive.end(), pairs_.begin() + static_cast<std::ptrdiff_t>((p.size() - 1) / 2), pairs_.end());
    pairs_ = std::move(alive);
  }
}

}  // namespace navd::test
