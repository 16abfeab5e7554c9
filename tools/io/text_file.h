// Line-by-line access to a text data file read whole into memory (one read,
// no per-line allocation), and splitting a line into fields. Shared by the CSV
// and the whitespace-separated (KF-GINS) readers.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace navd::io {

class TextFile {
 public:
  /// Reads the file; throws FormatError if it cannot be opened or read.
  explicit TextFile(std::string path);

  const std::string& path() const { return path_; }

  /// Advances to the next line that holds data: blank lines and lines whose
  /// first non-blank character is '#' are passed over. Returns false at the
  /// end. The line is stripped of surrounding blanks and of a trailing '\r'.
  bool next(std::string_view& line);

  /// 1-based number of the line last returned by next().
  std::size_t line_no() const { return line_no_; }

  /// Upper bound of the data lines left (for reserving storage).
  std::size_t lines_left() const;

 private:
  std::string path_;
  std::string text_;
  std::size_t pos_ = 0;
  std::size_t line_no_ = 0;
};

/// Splits a CSV line at every ','; fields are stripped of surrounding blanks
/// (so "a,,b" gives an empty middle field).
void split_csv(std::string_view line, std::vector<std::string_view>& fields);

/// Splits a line at runs of spaces and tabs.
void split_blanks(std::string_view line, std::vector<std::string_view>& fields);

}  // namespace navd::io
