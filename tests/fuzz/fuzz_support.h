// What the fuzz targets share (docs/reliability.md): the invariant check,
// which aborts so that libFuzzer and the replay driver both see a crash; a
// reader of the fuzz input; a memory file for the readers that take a path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace navd::fuzz {

[[noreturn]] inline void broken(const char* what, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: fuzz invariant broken: %s\n", file, line, what);
  std::abort();
}

/// Consumes the fuzz input from the front; past its end every read gives 0.
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
  std::uint8_t u8() { return n_ ? (--n_, *p_++) : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
  std::uint32_t u32() { return u16() | (static_cast<std::uint32_t>(u16()) << 16); }
  /// Up to k bytes, fewer at the end of the input.
  const std::uint8_t* take(std::size_t k, std::size_t& got) {
    got = k < n_ ? k : n_;
    const std::uint8_t* at = p_;
    p_ += got;
    n_ -= got;
    return at;
  }
  const std::uint8_t* rest() const { return p_; }
  std::size_t left() const { return n_; }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
};

/// A file in memory (memfd) whose /proc/self/fd path the file readers open:
/// no disk traffic per input. Each write() replaces the contents.
class MemoryFile {
 public:
  MemoryFile();
  ~MemoryFile();
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  void write(const std::uint8_t* data, std::size_t size);
  const std::string& path() const { return path_; }

 private:
  int fd_;
  std::string path_;
};

}  // namespace navd::fuzz

#define FUZZ_CHECK(cond) ((cond) ? (void)0 : ::navd::fuzz::broken(#cond, __FILE__, __LINE__))
