// A GPS line the test can unplug, plug back and spoil: a thread reads the
// replay's GPS pty and writes what it reads, chunk by chunk as the replay
// wrote it, to a pty of its own (tools/replay/pty_link.h) linked at the path
// navd opens. Unplugged, the pty and its link are gone (navd's read fails and
// its reopen finds no device) and what the replay sends meanwhile is lost.
// Garbage: after each chunk, a copy of it with one byte flipped (a
// checksum error) and random bytes. Flood: copies of the last chunk, as fast
// as the line takes them.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tools/replay/pty_link.h"

namespace navd::test {

class PtyRelay {
 public:
  /// Throws std::runtime_error when `source` cannot be opened.
  PtyRelay(const std::string& source, const std::string& link);
  ~PtyRelay();
  PtyRelay(const PtyRelay&) = delete;
  PtyRelay& operator=(const PtyRelay&) = delete;

  void unplug();
  void plug();
  void garbage(bool on) { garbage_ = on; }
  void flood(bool on) { flood_ = on; }
  /// Spoilt copies and flood copies written so far.
  std::uint64_t spoilt() const { return spoilt_; }
  std::uint64_t flooded() const { return flooded_; }

 private:
  void run();
  // Writes all of `b` unless the line stays full for 50 ms; false then.
  bool write_all(const std::vector<std::uint8_t>& b);

  std::string link_;
  int source_ = -1;
  std::mutex m_;  // out_
  std::unique_ptr<replay::PtyLink> out_;
  std::vector<std::uint8_t> last_;
  std::atomic<bool> garbage_{false}, flood_{false}, stop_{false};
  std::atomic<std::uint64_t> spoilt_{0}, flooded_{0};
  std::thread thread_;
};

}  // namespace navd::test
