// Where a navlog reader gets its bytes: a file (read(2), no mmap, so a file
// still being written or on a pipe reads the same) or a buffer in memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace navd::drv::navlog {

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  /// Copies up to n bytes to dst; returns how many, 0 only at the end.
  /// Throws NavlogError on an I/O error.
  virtual std::size_t read(std::uint8_t* dst, std::size_t n) = 0;
};

/// The bytes belong to the caller and must outlive the source.
class MemorySource final : public ByteSource {
 public:
  MemorySource(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::size_t read(std::uint8_t* dst, std::size_t n) override;

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

class FileSource final : public ByteSource {
 public:
  /// Opens `path` for reading; throws NavlogError naming it when it cannot.
  explicit FileSource(const std::string& path);
  ~FileSource() override;
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;
  std::size_t read(std::uint8_t* dst, std::size_t n) override;

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t offset_ = 0;
};

}  // namespace navd::drv::navlog
