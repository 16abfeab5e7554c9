#include "tests/e2e/pty_relay.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <random>
#include <stdexcept>

namespace navd::test {

PtyRelay::PtyRelay(const std::string& source, const std::string& link) : link_(link) {
  source_ = ::open(source.c_str(), O_RDONLY | O_NOCTTY | O_CLOEXEC);
  if (source_ < 0) throw std::runtime_error("cannot open " + source);
  termios t{};
  tcgetattr(source_, &t);
  cfmakeraw(&t);
  tcsetattr(source_, TCSANOW, &t);
  plug();
  thread_ = std::thread([this] { run(); });
}

PtyRelay::~PtyRelay() {
  stop_ = true;
  thread_.join();
  ::close(source_);
}

void PtyRelay::unplug() {
  std::lock_guard<std::mutex> lock(m_);
  out_.reset();
}

void PtyRelay::plug() {
  std::lock_guard<std::mutex> lock(m_);
  out_ = std::make_unique<replay::PtyLink>(link_);
}

bool PtyRelay::write_all(const std::vector<std::uint8_t>& b) {
  std::size_t done = 0;
  while (done < b.size()) {
    const ssize_t n = ::write(out_->master(), b.data() + done, b.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN) return false;
    pollfd p{out_->master(), POLLOUT, 0};
    if (::poll(&p, 1, 50) <= 0) return false;
  }
  return true;
}

void PtyRelay::run() {
  std::mt19937 rng(7);
  std::vector<std::uint8_t> chunk(4096);
  while (!stop_) {
    pollfd p{source_, POLLIN, 0};
    const bool flooding = flood_ && !last_.empty();
    if (::poll(&p, 1, flooding ? 0 : 20) > 0) {
      const ssize_t n = ::read(source_, chunk.data(), chunk.size());
      if (n <= 0) break;  // the replay ended
      last_.assign(chunk.begin(), chunk.begin() + n);
      std::lock_guard<std::mutex> lock(m_);
      if (!out_) continue;
      write_all(last_);
      if (garbage_) {
        std::vector<std::uint8_t> bad = last_;
        bad[bad.size() / 2] ^= 0x5A;
        for (int i = 0; i < 24; ++i) bad.push_back(static_cast<std::uint8_t>(rng()));
        if (write_all(bad)) ++spoilt_;
      }
      continue;
    }
    if (!flooding) continue;
    std::lock_guard<std::mutex> lock(m_);
    // Copies while the line takes them, a bounded batch so that the real
    // chunks keep their pace.
    for (int i = 0; i < 64 && out_; ++i) {
      if (::write(out_->master(), last_.data(), last_.size()) != static_cast<ssize_t>(last_.size())) break;
      ++flooded_;
    }
  }
}

}  // namespace navd::test
