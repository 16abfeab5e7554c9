// How the navio readers report bad input. A file that cannot be a data file
// of its kind (no header, a required column missing, nothing in it) throws a
// FormatError; a bad row is skipped and counted in the ReadReport, so one
// corrupt line costs one sample and the caller still learns about it.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace navd::io {

/// The file is not usable as a whole. what() reads
/// "FILE:LINE: column NAME: WHY" (line 0 and the column part are left out
/// when they do not apply).
class FormatError : public std::runtime_error {
 public:
  FormatError(std::string file, std::size_t line, std::string column, std::string why);
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  const std::string& column() const { return column_; }
  const std::string& why() const { return why_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string column_;
  std::string why_;
};

/// Why a row was skipped.
enum class SkipReason : int {
  NotANumber,   // empty or non-numeric field
  NotFinite,    // nan or inf
  FieldCount,   // more or fewer fields than the header
  TimeOrder,    // t_s not strictly greater than the previous accepted row
  BadValue,     // a number outside its domain (negative sigma, unknown fix code, ...)
};
constexpr std::size_t kSkipReasonCount = 5;

/// Short text of a reason, e.g. "not a number".
const char* to_string(SkipReason reason);

/// Outcome of reading one file: rows accepted, rows skipped per reason, and
/// the first kMaxMessages messages ("imu.csv:1234: field accel_y_mps2: 'abc'
/// is not a number").
struct ReadReport {
  static constexpr std::size_t kMaxMessages = 10;

  std::string file;
  std::size_t rows_read = 0;  // data rows accepted
  std::array<std::size_t, kSkipReasonCount> skipped{};
  std::vector<std::string> messages;

  void skip(SkipReason reason, std::string message);
  std::size_t skipped_total() const;
  std::size_t skipped_for(SkipReason reason) const {
    return skipped[static_cast<std::size_t>(reason)];
  }
  bool clean() const { return skipped_total() == 0; }
  /// One line "FILE: N rows, M skipped (k not a number, ...)" and, when rows
  /// were skipped, the stored messages indented below it.
  std::string summary() const;
};

/// What a reader returns: the data and the report of what it skipped.
template <class T>
struct ReadResult {
  T data;
  ReadReport report;
};

}  // namespace navd::io
