#include "drivers/navlog/navlog_reader.h"

#include <algorithm>
#include <cstring>

namespace navd::drv::navlog {
namespace {
constexpr std::size_t kInitialBuffer = 64 * 1024;
}

NavlogReader::NavlogReader(std::unique_ptr<ByteSource> source, std::string name)
    : src_(std::move(source)), name_(std::move(name)), buf_(kInitialBuffer) {
  read_header();
}

NavlogReader NavlogReader::open(const std::string& path) {
  return NavlogReader(std::make_unique<FileSource>(path), path);
}

NavlogReader NavlogReader::from_memory(const std::uint8_t* data, std::size_t size,
                                       std::string name) {
  return NavlogReader(std::make_unique<MemorySource>(data, size), std::move(name));
}

void NavlogReader::read_header() {
  std::size_t want = 1;
  for (;;) {
    const std::size_t avail = fill(want);
    if (avail == 0) throw NavlogError(name_, 0, "empty file (no navlog header)");
    const HeaderParse p = parse_header(buf_.data() + head_, avail, header_);
    if (p.status == HeaderParse::Bad) throw NavlogError(name_, p.bad_offset, p.why);
    if (p.status == HeaderParse::Ok) {
      header_bytes_ = p.size;
      consume(p.size);
      return;
    }
    if (avail < want)
      throw NavlogError(name_, avail,
                        "truncated header: the file ends after " + std::to_string(avail) +
                            " bytes, the header needs at least " + std::to_string(p.size));
    want = p.size;
  }
}

std::size_t NavlogReader::fill(std::size_t n) {
  if (end_ - head_ >= n || source_ended_) return end_ - head_;
  if (buf_.size() - head_ < n) {
    std::memmove(buf_.data(), buf_.data() + head_, end_ - head_);
    end_ -= head_;
    head_ = 0;
  }
  while (end_ - head_ < n) {
    // The buffer grows as bytes arrive, not to what a length field claims: a
    // damaged or hostile length costs no more memory than the file holds.
    if (end_ == buf_.size()) buf_.resize(std::min(std::max(n, buf_.size()), 2 * buf_.size()));
    const std::size_t k = src_->read(buf_.data() + end_, buf_.size() - end_);
    if (k == 0) {
      source_ended_ = true;
      break;
    }
    end_ += k;
  }
  return end_ - head_;
}

void NavlogReader::consume(std::size_t n) {
  head_ += n;
  head_offset_ += n;
}

RecordStatus NavlogReader::check_here(RawRecord& r, std::size_t& total) {
  std::size_t avail = fill(kRecordHeaderBytes);
  for (;;) {
    const RecordStatus s = check_record(buf_.data() + head_, avail, r, total);
    if (s != RecordStatus::NeedMore) return s;
    avail = fill(total);
    if (avail < total) return RecordStatus::NeedMore;  // the file ends inside it
  }
}

void NavlogReader::skip_to_sync_candidate() {
  consume(1);
  for (std::size_t avail; (avail = fill(1)) > 0;) {
    const auto* p =
        static_cast<const std::uint8_t*>(std::memchr(buf_.data() + head_, kSync[0], avail));
    if (p != nullptr) {
      consume(static_cast<std::size_t>(p - (buf_.data() + head_)));
      return;
    }
    consume(avail);
  }
}

void NavlogReader::close_bad_region() {
  const std::uint64_t bytes = head_offset_ - bad_start_;
  ++stats_.bad_regions;
  stats_.bytes_skipped += bytes;
  if (regions_.size() < kMaxListedRegions) regions_.push_back({bad_start_, bytes});
  in_bad_ = false;
}

bool NavlogReader::next(RawRecord& r) {
  while (!done_) {
    if (fill(1) == 0) {
      done_ = true;
      tail_state_.torn = in_bad_;
      tail_state_.offset = in_bad_ ? bad_start_ : head_offset_;
      tail_state_.bytes_lost = head_offset_ - tail_state_.offset;
      break;
    }
    std::size_t total = 0;
    if (check_here(r, total) == RecordStatus::Ok) {
      if (in_bad_) close_bad_region();
      record_offset_ = head_offset_;
      consume(total);  // r views bytes that stay put until the next fill()
      ++stats_.records;
      return true;
    }
    if (!in_bad_) {
      in_bad_ = true;
      bad_start_ = head_offset_;
    }
    skip_to_sync_candidate();
  }
  return false;
}

}  // namespace navd::drv::navlog
