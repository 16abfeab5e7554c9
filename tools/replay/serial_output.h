// A recorded serial stream (GPS receiver, serial fluxgate) written to a pty
// this tool creates, or to a real tty through the termios transport, byte for
// byte and one write per recorded read(2), so that the receiving driver sees
// the recorded chunking as well as the bytes.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "drivers/serial_line.h"
#include "drivers/transport/serial_port.h"
#include "tools/replay/output.h"
#include "tools/replay/pty_link.h"

namespace navd::replay {

struct SerialTarget {
  std::string device;   // a tty to write to; empty: a new pty
  std::string symlink;  // pty: also reachable by this path (empty: none)
  drv::SerialLine line{115200};
  drv::FlowControl flow = drv::FlowControl::None;
};

class SerialOutput final : public Output {
 public:
  /// Creates the pty or opens the tty; throws std::runtime_error naming it.
  explicit SerialOutput(const SerialTarget& target);
  ~SerialOutput() override;

  bool play(const drv::RawRecord& r) override;
  std::string endpoint() const override;
  /// bytes_written, bytes_dropped (the line was full, or the tty away).
  void visit_counters(const drv::CounterVisitor& v) const override;
  std::size_t unread() const override;
  /// The path a device config names.
  const std::string& path() const;

 private:
  std::unique_ptr<PtyLink> pty_;
  std::unique_ptr<drv::SerialPort> tty_;
  std::string device_;
  std::uint64_t written_ = 0, dropped_ = 0;
};

}  // namespace navd::replay
