// Line-by-line access to a text data file through one reused read buffer (no
// per-line allocation, and no copy of the whole file in memory), and
// splitting a line into fields. Shared by the CSV and the whitespace-separated
// (KF-GINS) readers.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace navd::io {

class TextFile {
 public:
  /// Opens the file and counts its lines; throws FormatError if it cannot be
  /// opened or read.
  explicit TextFile(std::string path);

  const std::string& path() const { return path_; }

  /// Advances to the next line that holds data: blank lines and lines whose
  /// first non-blank character is '#' are passed over. Returns false at the
  /// end. The line is stripped of surrounding blanks and of a trailing '\r';
  /// it stays valid until the next call. Throws FormatError on a read error.
  bool next(std::string_view& line);

  /// 1-based number of the line last returned by next().
  std::size_t line_no() const { return line_no_; }

  /// Byte offset in the file just past the line last returned by next() and
  /// its newline (what a logger's time-tag file counts, io/rtklib_tag.h).
  std::size_t end_offset() const { return end_offset_; }

  /// Upper bound of the lines left.
  std::size_t lines_left() const { return line_count_ - line_no_; }
  /// Upper bound of the rows of `fields` fields left, for reserving storage:
  /// the lines left, and no more than the file's bytes hold (a field takes a
  /// character and its separator), so that a file of empty or short lines
  /// reserves no more than a file of rows of its size would.
  std::size_t rows_left(std::size_t fields) const {
    return std::min(lines_left(), bytes_ / (2 * std::max<std::size_t>(fields, 1)));
  }

 private:
  bool fill();

  std::string path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  std::vector<char> buf_;
  std::size_t begin_ = 0, end_ = 0;  // unread bytes of buf_
  bool eof_ = false;
  std::size_t line_no_ = 0;
  std::size_t line_count_ = 0;
  std::size_t bytes_ = 0;  // in the file, from the first pass
  std::size_t end_offset_ = 0;
};

/// Splits a CSV line at every ','; fields are stripped of surrounding blanks
/// (so "a,,b" gives an empty middle field).
void split_csv(std::string_view line, std::vector<std::string_view>& fields);

/// Splits a line at runs of spaces and tabs.
void split_blanks(std::string_view line, std::vector<std::string_view>& fields);

}  // namespace navd::io
