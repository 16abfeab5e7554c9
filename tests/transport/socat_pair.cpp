#include "tests/transport/socat_pair.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace navd::test {

SocatPair::SocatPair(std::string a, std::string b) : a_(std::move(a)), b_(std::move(b)) {}

SocatPair::~SocatPair() { stop(); }

void SocatPair::start() {
  stop();
  const std::string pa = "pty,raw,echo=0,link=" + a_, pb = "pty,raw,echo=0,link=" + b_;
  const char* argv[] = {"socat", pa.c_str(), pb.c_str(), nullptr};
  if (posix_spawnp(&pid_, "socat", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start socat");
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (access(a_.c_str(), F_OK) != 0 || access(b_.c_str(), F_OK) != 0) {
    if (std::chrono::steady_clock::now() > give_up) throw std::runtime_error("socat made no links");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void SocatPair::stop() {
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
  // socat removes its links on SIGTERM; make sure before a restart.
  unlink(a_.c_str());
  unlink(b_.c_str());
}

}  // namespace navd::test
