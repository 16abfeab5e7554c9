#include "tests/fuzz/fuzz_support.h"

#include <sys/mman.h>
#include <unistd.h>

namespace navd::fuzz {

MemoryFile::MemoryFile() : fd_(memfd_create("navd-fuzz", 0)) {
  if (fd_ < 0) broken("memfd_create", __FILE__, __LINE__);
  path_ = "/proc/self/fd/" + std::to_string(fd_);
}

MemoryFile::~MemoryFile() { close(fd_); }

void MemoryFile::write(const std::uint8_t* data, std::size_t size) {
  if (ftruncate(fd_, 0) != 0) broken("ftruncate", __FILE__, __LINE__);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t k = pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
    if (k <= 0) broken("pwrite", __FILE__, __LINE__);
    done += static_cast<std::size_t>(k);
  }
}

}  // namespace navd::fuzz
