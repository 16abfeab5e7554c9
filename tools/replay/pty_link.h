// A pseudo-terminal for a replayed device: openpty(3), both ends raw (no echo,
// no CR/NL translation: the bytes arrive as recorded), the master
// non-blocking so that a reader that is missing or slow never stalls the
// pace (what the line cannot take is counted as dropped), and an optional
// symlink to the slave that a navd config can name. The slave stays open
// here too: the line never hangs up while navd closes and reopens it.
#pragma once

#include <cstddef>
#include <string>

namespace navd::replay {

class PtyLink {
 public:
  /// Throws std::runtime_error naming the failing call (openpty, the symlink).
  explicit PtyLink(const std::string& symlink = "");
  ~PtyLink();
  PtyLink(const PtyLink&) = delete;
  PtyLink& operator=(const PtyLink&) = delete;

  int master() const { return master_; }
  /// Bytes written to the master that no reader of the slave has read yet.
  std::size_t unread() const;
  /// The slave tty (/dev/pts/N).
  const std::string& slave_path() const { return slave_path_; }
  /// What a device config names: the symlink when there is one, else the slave.
  const std::string& path() const { return symlink_.empty() ? slave_path_ : symlink_; }

 private:
  int master_ = -1, slave_ = -1;
  std::string slave_path_, symlink_;
};

}  // namespace navd::replay
