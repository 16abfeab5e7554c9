// Streaming navlog writer (docs/navlog.md): a RecordSink that transports write
// into directly. Records are encoded into one buffer allocated at
// construction and written out when it is full, when the oldest buffered
// record is flush_interval_ms old (by record time: CLOCK_MONOTONIC live), or
// on flush(); a crash loses at most that much, and the reader recovers every
// record before the torn tail. Appending to an existing file first cuts off
// such a torn tail so the new records follow the last complete one.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/navlog/navlog_format.h"
#include "drivers/navlog/navlog_reader.h"
#include "drivers/raw_record.h"

namespace navd::drv::navlog {

struct WriterOptions {
  /// Longest time a record waits in the buffer, in record time; 0 writes
  /// every record through at once; negative is refused.
  std::int64_t flush_interval_ms = 100;
  /// Buffer size; a larger record bypasses the buffer.
  std::size_t buffer_bytes = 64 * 1024;
  /// fdatasync(2) after every flush (time-based, flush(), close()), so a
  /// power loss, not only a crash of navd, keeps what was flushed.
  bool fsync = false;
};

/// What append() found in the existing file.
struct AppendReport {
  std::uint64_t records = 0;  // complete records kept
  ReaderStats stats;          // incl. damaged stretches left in place (readers skip them)
  TailState tail;             // tail.torn: the file was cut at tail.offset,
                              // tail.bytes_lost bytes removed
};

class NavlogWriter final : public RecordSink {
 public:
  /// Creates `path` (replacing any file there) and writes the header. Throws
  /// NavlogError naming the file when it cannot, std::invalid_argument when a
  /// header text is above its cap.
  static std::unique_ptr<NavlogWriter> create(const std::string& path, const Header& header,
                                              const WriterOptions& opt = {});
  /// Opens an existing navlog to add records after its last complete one,
  /// cutting off a torn tail (reported by append_report()). Throws
  /// NavlogError when the file is missing or its header is bad. The header
  /// stays the file's own: compare header() with the config in force.
  static std::unique_ptr<NavlogWriter> append(const std::string& path,
                                              const WriterOptions& opt = {});
  /// Flushes; an error then is lost: call close() to see it.
  ~NavlogWriter() override;
  NavlogWriter(const NavlogWriter&) = delete;
  NavlogWriter& operator=(const NavlogWriter&) = delete;

  /// Buffers r's record. Throws std::invalid_argument when r.size exceeds
  /// kMaxPayloadBytes (nothing written), NavlogError when writing fails.
  void record(const RawRecord& r) override;
  /// Writes the buffer out (and fdatasyncs when options say so).
  void flush();
  /// Flushes and closes; later records throw.
  void close();

  const Header& header() const { return header_; }
  const AppendReport& append_report() const { return report_; }
  std::uint64_t records_written() const { return records_; }
  /// File size once everything buffered is written.
  std::uint64_t size() const { return written_ + used_; }
  const std::string& path() const { return path_; }

 private:
  NavlogWriter(const std::string& path, int fd, Header header, std::uint64_t size,
               const WriterOptions& opt);
  void write_all(const std::uint8_t* p, std::size_t n);
  void write_out();
  void write_unbuffered(const RawRecord& r);

  std::string path_;
  int fd_;
  Header header_;
  WriterOptions opt_;
  std::vector<std::uint8_t> buf_;
  std::size_t used_ = 0;
  std::uint64_t written_ = 0;  // bytes in the file
  std::uint64_t records_ = 0;
  std::int64_t oldest_t_ns_ = 0;  // time of the oldest buffered record
  AppendReport report_;
};

/// A header stamped with the clocks now (CLOCK_REALTIME, CLOCK_MONOTONIC).
Header make_header(std::string creator, std::string config_toml, std::string calibration_toml);

}  // namespace navd::drv::navlog
