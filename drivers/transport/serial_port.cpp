#include "drivers/transport/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "drivers/transport/clock.h"

namespace navd::drv {
namespace {

speed_t speed_constant(int baud) {
  switch (baud) {
    case 300: return B300;
    case 600: return B600;
    case 1200: return B1200;
    case 2400: return B2400;
    case 4800: return B4800;
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 576000: return B576000;
    case 921600: return B921600;
  }
  return B0;  // not reached: validate() admits only the rates above
}

tcflag_t size_flag(int data_bits) {
  switch (data_bits) {
    case 5: return CS5;
    case 6: return CS6;
    case 7: return CS7;
  }
  return CS8;
}

constexpr tcflag_t kCflagMask = CSIZE | PARENB | PARODD | CSTOPB | CRTSCTS;

// UNIX98 pty slaves: majors 136 .. 143 (Documentation/admin-guide/devices.txt).
bool is_pty_slave(int fd) {
  struct stat st {};
  return fstat(fd, &st) == 0 && S_ISCHR(st.st_mode) && major(st.st_rdev) >= 136 &&
         major(st.st_rdev) <= 143;
}

void make_termios(const SerialLine& line, FlowControl flow, termios& t) {
  cfmakeraw(&t);
  t.c_cflag &= ~kCflagMask;
  t.c_cflag |= CLOCAL | CREAD | size_flag(line.data_bits);
  if (line.parity != Parity::None) t.c_cflag |= PARENB;
  if (line.parity == Parity::Odd) t.c_cflag |= PARODD;
  if (line.stop_bits == 2) t.c_cflag |= CSTOPB;
  if (flow == FlowControl::RtsCts) t.c_cflag |= CRTSCTS;
  t.c_iflag &= ~(IXON | IXOFF | IXANY);
  if (flow == FlowControl::XonXoff) t.c_iflag |= IXON | IXOFF;
  t.c_cc[VMIN] = 0;  // non-blocking reads; poll(2) does the waiting
  t.c_cc[VTIME] = 0;
  cfsetispeed(&t, speed_constant(line.baud));
  cfsetospeed(&t, speed_constant(line.baud));
}

std::int64_t remaining(std::int64_t deadline_ns) {
  const std::int64_t r = deadline_ns - monotonic_ns();
  return r > 0 ? r : 0;
}

// poll(2) for one fd with a ns timeout; -1 with errno on error.
int wait_fd(int fd, short events, std::int64_t timeout_ns, short& revents) {
  pollfd p{fd, events, 0};
  const timespec ts = ns_to_timespec(timeout_ns);
  const int rc = ppoll(&p, 1, &ts, nullptr);
  revents = p.revents;
  return rc;
}

}  // namespace

std::string termios_refused(const termios& want, const termios& got, bool pseudo_terminal) {
  std::string out;
  const auto check = [&](bool same, const char* what) {
    if (!same) out += (out.empty() ? "" : ", ") + std::string(what);
  };
  const auto same_bits = [&](tcflag_t mask) { return (want.c_cflag & mask) == (got.c_cflag & mask); };
  check(cfgetispeed(&want) == cfgetispeed(&got) && cfgetospeed(&want) == cfgetospeed(&got), "baud");
  if (!pseudo_terminal) {
    check(same_bits(CSIZE), "data bits");
    check(same_bits(PARENB), "parity");
  }
  check(!(want.c_cflag & PARENB) || same_bits(PARODD), "odd/even");
  check(same_bits(CSTOPB), "stop bits");
  check(same_bits(CRTSCTS) && (want.c_iflag & (IXON | IXOFF)) == (got.c_iflag & (IXON | IXOFF)),
        "flow control");
  return out;
}

SerialPort::SerialPort(const SerialConfig& cfg, RecordSink& sink)
    : cfg_(cfg),
      line_(cfg.line),
      sink_(sink),
      health_(cfg.stale_after_ns),
      reconnector_(cfg.reconnect, health_),
      buf_(cfg.read_size) {
  if (cfg.path.empty()) throw std::invalid_argument("serial: empty device path");
  validate(cfg.line, cfg.path);
  if (cfg.read_size == 0) throw std::invalid_argument("serial " + cfg.path + ": read_size is 0");
}

SerialPort::~SerialPort() { close(); }

void SerialPort::open() {
  close();
  if (!try_open()) throw std::runtime_error(last_error_);
  wanted_open_ = true;
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  wanted_open_ = false;
  reconnector_.clear();
}

bool SerialPort::try_open() {
  fd_ = ::open(cfg_.path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    last_error_ = "serial " + cfg_.path + ": open: " + std::strerror(errno);
    return false;
  }
  if (!isatty(fd_)) {
    last_error_ = "serial " + cfg_.path + ": not a tty";
  } else if (configure()) {
    return true;
  }
  ::close(fd_);
  fd_ = -1;
  return false;
}

bool SerialPort::configure() {
  termios t{};
  if (tcgetattr(fd_, &t) != 0) {
    last_error_ = "serial " + cfg_.path + ": tcgetattr: " + std::strerror(errno);
    return false;
  }
  make_termios(line_, cfg_.flow, t);
  if (tcsetattr(fd_, TCSANOW, &t) != 0) {
    last_error_ = "serial " + cfg_.path + ": tcsetattr: " + std::strerror(errno);
    return false;
  }
  termios back{};
  if (tcgetattr(fd_, &back) != 0) {
    last_error_ = "serial " + cfg_.path + ": tcgetattr: " + std::strerror(errno);
    return false;
  }
  pty_ = is_pty_slave(fd_);
  const std::string refused = termios_refused(t, back, pty_);
  if (!refused.empty()) {
    last_error_ = "serial " + cfg_.path + ": the tty did not take " + std::to_string(line_.baud) +
                  " baud " + std::to_string(line_.data_bits) + parity_char(line_.parity) +
                  std::to_string(line_.stop_bits) + " (" + refused + ")";
    return false;
  }
  return true;
}

bool SerialPort::set_baud(int baud) {
  SerialLine next = line_;
  next.baud = baud;
  validate(next, cfg_.path);
  line_ = next;
  return fd_ < 0 || configure();
}

IoStatus SerialPort::fail(const char* what, int err) {
  last_error_ = "serial " + cfg_.path + ": " + what + ": " + (err ? std::strerror(err) : "end of file");
  ::close(fd_);
  fd_ = -1;
  reconnector_.lost(monotonic_ns());
  return IoStatus::Disconnected;
}

IoStatus SerialPort::poll(std::int64_t timeout_ns) {
  if (!wanted_open_) return IoStatus::Closed;
  const std::int64_t deadline = monotonic_ns() + timeout_ns;
  if (!reconnector_.ensure_up(timeout_ns, [this] { return try_open(); })) return IoStatus::Down;
  short revents = 0;
  const int rc = wait_fd(fd_, POLLIN, remaining(deadline), revents);
  if (rc < 0) return errno == EINTR ? IoStatus::Timeout : fail("poll", errno);
  if (rc == 0) return IoStatus::Timeout;
  const ssize_t n = ::read(fd_, buf_.data(), buf_.size());
  const std::int64_t t_ns = monotonic_ns();
  if (n == 0) return fail("read", 0);
  if (n < 0) return errno == EAGAIN || errno == EINTR ? IoStatus::Timeout : fail("read", errno);
  RawRecord r;
  r.stream = cfg_.stream;
  r.kind = RecordKind::SerialBytes;
  r.t_ns = t_ns;
  r.data = buf_.data();
  r.size = static_cast<std::size_t>(n);
  health_.data(t_ns, r.size);
  reconnector_.delivered();
  sink_.record(r);
  return IoStatus::Ok;
}

IoStatus SerialPort::write(const std::uint8_t* data, std::size_t size, std::int64_t timeout_ns) {
  if (!wanted_open_) return IoStatus::Closed;
  if (fd_ < 0) return IoStatus::Down;
  const std::int64_t deadline = monotonic_ns() + timeout_ns;
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return fail("write", errno);
    short revents = 0;
    const std::int64_t left = remaining(deadline);
    if (left == 0) return IoStatus::Timeout;
    if (wait_fd(fd_, POLLOUT, left, revents) < 0 && errno != EINTR) return fail("poll", errno);
  }
  return IoStatus::Ok;
}

}  // namespace navd::drv
