// Streaming navlog reader (docs/navlog.md): the header at construction, then
// one verified record per next(), viewed in a buffer reused from record to
// record. Damage is survived, never thrown: a record whose CRC or length is
// wrong is skipped by resynchronising on the next sync word whose record
// verifies, and counted; bytes after the last complete record are the torn
// tail of a crash, reported by tail(). Only a bad header or an I/O error throw.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/navlog/navlog_format.h"
#include "drivers/navlog/navlog_source.h"
#include "drivers/raw_record.h"

namespace navd::drv::navlog {

/// How the file ended; meaningful once next() has returned false.
struct TailState {
  bool torn = false;             // bytes after the last complete record were not a record
  std::uint64_t offset = 0;      // torn: offset of the torn record (end of the last good one,
                                 // or of the header); clean: the file size
  std::uint64_t bytes_lost = 0;  // torn: bytes from `offset` to the end of the file
};

/// A stretch of damaged bytes between two verified records.
struct BadRegion {
  std::uint64_t offset = 0;
  std::uint64_t bytes = 0;
};

struct ReaderStats {
  std::uint64_t records = 0;        // verified records returned by next()
  std::uint64_t bad_regions = 0;    // damaged stretches skipped (one per lost record or run)
  std::uint64_t bytes_skipped = 0;  // their total size (the torn tail not included)
};

class NavlogReader {
 public:
  /// Reads and checks the header from `source`; `name` (the file name) goes
  /// into error messages. Throws NavlogError (offset and why): not a navlog
  /// (magic), unsupported version, header CRC mismatch, truncated header.
  NavlogReader(std::unique_ptr<ByteSource> source, std::string name);
  /// Opens a file (FileSource).
  static NavlogReader open(const std::string& path);
  /// Reads a navlog held in memory; the bytes must outlive the reader.
  static NavlogReader from_memory(const std::uint8_t* data, std::size_t size,
                                  std::string name = "<memory>");

  const Header& header() const { return header_; }
  /// Size of the header: the offset of the first record.
  std::uint64_t header_bytes() const { return header_bytes_; }

  /// The next verified record, or false at the end of the file. r.data points
  /// into the reader's buffer and is valid until the next call.
  bool next(RawRecord& r);
  /// File offset of the record last returned by next().
  std::uint64_t record_offset() const { return record_offset_; }

  const ReaderStats& stats() const { return stats_; }
  /// The first kMaxListedRegions damaged stretches (stats() counts them all).
  const std::vector<BadRegion>& bad_regions() const { return regions_; }
  static constexpr std::size_t kMaxListedRegions = 64;
  bool at_end() const { return done_; }
  const TailState& tail() const { return tail_state_; }
  const std::string& name() const { return name_; }

 private:
  // Makes n bytes available from the read position unless the source ends
  // first; returns how many are available.
  std::size_t fill(std::size_t n);
  void consume(std::size_t n);
  RecordStatus check_here(RawRecord& r, std::size_t& total);
  void skip_to_sync_candidate();
  void close_bad_region();
  void read_header();

  std::unique_ptr<ByteSource> src_;
  std::string name_;
  Header header_;
  std::uint64_t header_bytes_ = 0;
  std::vector<std::uint8_t> buf_;
  std::size_t head_ = 0, end_ = 0;  // the unread bytes are buf_[head_, end_)
  std::uint64_t head_offset_ = 0;   // file offset of buf_[head_]
  bool source_ended_ = false;
  bool done_ = false;
  bool in_bad_ = false;
  std::uint64_t bad_start_ = 0;
  std::uint64_t record_offset_ = 0;
  ReaderStats stats_;
  std::vector<BadRegion> regions_;
  TailState tail_state_;
};

}  // namespace navd::drv::navlog
