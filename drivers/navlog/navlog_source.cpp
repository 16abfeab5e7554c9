#include "drivers/navlog/navlog_source.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "drivers/navlog/navlog_format.h"

namespace navd::drv::navlog {

std::size_t MemorySource::read(std::uint8_t* dst, std::size_t n) {
  const std::size_t k = std::min(n, size_ - at_);
  if (k > 0) std::memcpy(dst, data_ + at_, k);
  at_ += k;
  return k;
}

FileSource::FileSource(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw NavlogError(path, 0, std::string("cannot open: ") + std::strerror(errno));
}

FileSource::~FileSource() { ::close(fd_); }

std::size_t FileSource::read(std::uint8_t* dst, std::size_t n) {
  for (;;) {
    const ssize_t k = ::read(fd_, dst, n);
    if (k >= 0) {
      offset_ += static_cast<std::uint64_t>(k);
      return static_cast<std::size_t>(k);
    }
    if (errno != EINTR)
      throw NavlogError(path_, offset_, std::string("read failed: ") + std::strerror(errno));
  }
}

}  // namespace navd::drv::navlog
