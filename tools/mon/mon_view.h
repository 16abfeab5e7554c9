// What `navtool mon` shows: the newest NAV and STATUS datagrams (docs/status.md)
// as a full-screen view refreshed in place (like gpsd's cgps) or as one
// summary line. Rendering is pure text, so tests check it without a terminal.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace navd::mon {

class MonView {
 public:
  /// Takes one datagram; returns false (and counts it) when it is not a
  /// navd JSON datagram (not JSON, or no "class" NAV or STATUS).
  bool take(const char* data, std::size_t n);

  bool has_nav() const { return !nav_.is_null(); }
  bool has_status() const { return !status_.is_null(); }
  long nav_count() const { return nav_count_; }
  long status_count() const { return status_count_; }
  long other_count() const { return other_count_; }

  /// The screen: lines of at most `width` characters, '\n'-separated.
  std::string screen(int width) const;
  /// One line: time, mode, position, attitude, horizontal sigma, and the
  /// sensors' rates and the fault counters when a STATUS has arrived.
  std::string summary() const;

 private:
  nlohmann::json nav_, status_;
  long nav_count_ = 0, status_count_ = 0, other_count_ = 0;
};

}  // namespace navd::mon
