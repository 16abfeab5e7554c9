#include "drivers/navlog/navlog_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace navd::drv::navlog {
namespace {

int open_or_throw(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC, 0644);
  if (fd < 0)
    throw NavlogError(path, 0, std::string("cannot open for writing: ") + std::strerror(errno));
  return fd;
}

void check_options(const WriterOptions& opt) {
  if (opt.flush_interval_ms < 0)
    throw std::invalid_argument("navlog writer: flush_interval_ms " +
                                std::to_string(opt.flush_interval_ms) + " is negative");
}

std::int64_t clock_ns(clockid_t id) {
  timespec ts{};
  ::clock_gettime(id, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

NavlogWriter::NavlogWriter(const std::string& path, int fd, Header header, std::uint64_t size,
                           const WriterOptions& opt)
    : path_(path), fd_(fd), header_(std::move(header)), opt_(opt), written_(size) {
  // At least one record of a typical size fits, so the buffer is not bypassed.
  buf_.resize(std::max<std::size_t>(opt.buffer_bytes, 4096));
}

std::unique_ptr<NavlogWriter> NavlogWriter::create(const std::string& path, const Header& header,
                                                   const WriterOptions& opt) {
  check_options(opt);
  std::vector<std::uint8_t> bytes;
  encode_header(header, bytes);
  const int fd = open_or_throw(path, O_WRONLY | O_CREAT | O_TRUNC);
  std::unique_ptr<NavlogWriter> w(new NavlogWriter(path, fd, header, 0, opt));
  w->header_.version = kVersion;
  w->write_all(bytes.data(), bytes.size());
  w->flush();
  return w;
}

std::unique_ptr<NavlogWriter> NavlogWriter::append(const std::string& path,
                                                   const WriterOptions& opt) {
  check_options(opt);
  NavlogReader reader = NavlogReader::open(path);
  for (RawRecord r; reader.next(r);) {
  }
  AppendReport report;
  report.records = reader.stats().records;
  report.stats = reader.stats();
  report.tail = reader.tail();
  const std::uint64_t end = reader.tail().offset;
  const int fd = open_or_throw(path, O_WRONLY);
  std::unique_ptr<NavlogWriter> w(new NavlogWriter(path, fd, reader.header(), end, opt));
  w->report_ = report;
  if (report.tail.torn && ::ftruncate(fd, static_cast<off_t>(end)) != 0)
    throw NavlogError(path, end,
                      std::string("cannot cut off the torn tail: ") + std::strerror(errno));
  if (::lseek(fd, static_cast<off_t>(end), SEEK_SET) < 0)
    throw NavlogError(path, end, std::string("cannot seek: ") + std::strerror(errno));
  return w;
}

NavlogWriter::~NavlogWriter() {
  try {
    close();
  } catch (const std::exception&) {
    // Reported only through close(); a destructor must not throw.
  }
}

void NavlogWriter::record(const RawRecord& r) {
  if (fd_ < 0) throw NavlogError(path_, size(), "record written after close()");
  const std::size_t n = encoded_size(r);
  if (used_ + n > buf_.size()) write_out();
  if (n > buf_.size()) {
    write_unbuffered(r);
  } else {
    encode_record(r, buf_.data() + used_);
    if (used_ == 0) oldest_t_ns_ = r.t_ns;
    used_ += n;
  }
  ++records_;
  // Unsigned difference: record times may span the whole i64 range.
  if (used_ > 0 && r.t_ns >= oldest_t_ns_ &&
      static_cast<std::uint64_t>(r.t_ns) - static_cast<std::uint64_t>(oldest_t_ns_) >=
          static_cast<std::uint64_t>(opt_.flush_interval_ms) * 1'000'000u)
    flush();
}

void NavlogWriter::write_unbuffered(const RawRecord& r) {
  std::uint8_t head[kRecordHeaderBytes], crc[kRecordCrcBytes];
  encode_record_header(r, head);
  put_crc(record_crc(head, r.data, r.size), crc);
  write_all(head, sizeof head);
  write_all(r.data, r.size);
  write_all(crc, sizeof crc);
}

void NavlogWriter::flush() {
  if (fd_ < 0) return;
  write_out();
  if (opt_.fsync && ::fdatasync(fd_) != 0)
    throw NavlogError(path_, written_, std::string("fdatasync failed: ") + std::strerror(errno));
}

void NavlogWriter::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  try {
    flush();
  } catch (const NavlogError&) {
    fd_ = -1;
    ::close(fd);
    throw;
  }
  fd_ = -1;
  if (::close(fd) != 0)
    throw NavlogError(path_, written_, std::string("close failed: ") + std::strerror(errno));
}

void NavlogWriter::write_out() {
  const std::uint64_t before = written_;
  try {
    write_all(buf_.data(), used_);
  } catch (const NavlogError&) {
    // Keep only what did not reach the file, so a retry neither loses nor
    // duplicates records.
    const std::size_t done = static_cast<std::size_t>(written_ - before);
    std::memmove(buf_.data(), buf_.data() + done, used_ - done);
    used_ -= done;
    throw;
  }
  used_ = 0;
}

void NavlogWriter::write_all(const std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const ssize_t k = ::write(fd_, p, n);
    if (k < 0) {
      if (errno == EINTR) continue;
      throw NavlogError(path_, written_, std::string("write failed: ") + std::strerror(errno));
    }
    p += k;
    n -= static_cast<std::size_t>(k);
    written_ += static_cast<std::uint64_t>(k);
  }
}

Header make_header(std::string creator, std::string config_toml, std::string calibration_toml) {
  Header h;
  h.created_unix_ns = clock_ns(CLOCK_REALTIME);
  h.created_monotonic_ns = clock_ns(CLOCK_MONOTONIC);
  h.creator = std::move(creator);
  h.config_toml = std::move(config_toml);
  h.calibration_toml = std::move(calibration_toml);
  return h;
}

}  // namespace navd::drv::navlog
