#include "tools/replay/serial_output.h"

#include <unistd.h>

#include <cerrno>

namespace navd::replay {
namespace {

// The tty is only written: its reads would be records nobody wants.
struct NoRecords final : drv::RecordSink {
  void record(const drv::RawRecord&) override {}
};
NoRecords g_no_records;

}  // namespace

SerialOutput::SerialOutput(const SerialTarget& target) : device_(target.device) {
  if (device_.empty()) {
    pty_ = std::make_unique<PtyLink>(target.symlink);
    return;
  }
  drv::SerialConfig c;
  c.path = device_;
  c.line = target.line;
  c.flow = target.flow;
  tty_ = std::make_unique<drv::SerialPort>(c, g_no_records);
  tty_->open();
}

SerialOutput::~SerialOutput() = default;

bool SerialOutput::play(const drv::RawRecord& r) {
  if (r.kind != drv::RecordKind::SerialBytes) return false;
  std::size_t done = 0;
  if (pty_) {
    while (done < r.size) {
      const ssize_t n = ::write(pty_->master(), r.data + done, r.size - done);
      if (n > 0) done += static_cast<std::size_t>(n);
      else if (n < 0 && errno == EINTR) continue;
      else break;
    }
  } else if (tty_->write(r.data, r.size, 0) == drv::IoStatus::Ok) {
    done = r.size;
  }
  written_ += done;
  dropped_ += r.size - done;
  return true;
}

std::size_t SerialOutput::unread() const { return pty_ ? pty_->unread() : 0; }

const std::string& SerialOutput::path() const { return pty_ ? pty_->path() : device_; }

std::string SerialOutput::endpoint() const {
  if (!pty_) return "tty " + device_;
  if (pty_->path() == pty_->slave_path()) return "pty " + pty_->slave_path();
  return "pty " + pty_->slave_path() + " (link " + pty_->path() + ")";
}

void SerialOutput::visit_counters(const drv::CounterVisitor& v) const {
  v("bytes_written", written_);
  v("bytes_dropped", dropped_);
}

}  // namespace navd::replay
