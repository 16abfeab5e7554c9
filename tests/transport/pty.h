// A pseudo-terminal pair from openpty(3), with a symlink the test controls so
// that a "device path" can be re-pointed at a new pty (a replugged adapter).
#pragma once

#include <pty.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace navd::test {

class Pty {
 public:
  Pty() {
    char name[256];
    if (openpty(&master_, &slave_, name, nullptr, nullptr) != 0)
      throw std::runtime_error("openpty failed");
    slave_name_ = name;
  }
  ~Pty() { close_master(); close_slave(); }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;

  /// Points `link` at this pty's slave (atomically replacing what was there).
  void link_as(const std::string& link) const {
    const std::string tmp = link + ".new";
    std::filesystem::remove(tmp);
    std::filesystem::create_symlink(slave_name_, tmp);
    std::filesystem::rename(tmp, link);
  }
  void write_master(const std::vector<std::uint8_t>& bytes) const {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) throw std::runtime_error("write to pty master failed");
      done += static_cast<std::size_t>(n);
    }
  }
  void close_master() { if (master_ >= 0) ::close(master_); master_ = -1; }
  void close_slave() { if (slave_ >= 0) ::close(slave_); slave_ = -1; }
  int master() const { return master_; }
  int slave() const { return slave_; }

 private:
  int master_ = -1, slave_ = -1;
  std::string slave_name_;
};

}  // namespace navd::test
