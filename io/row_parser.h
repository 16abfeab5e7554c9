// Field-by-field parsing of one data row under the skip-and-count policy of
// read_report.h: every failure counts the row as skipped with a message
// "FILE:LINE: field NAME: why" and returns false, so a reader writes
//   if (!row.begin(fields) || !row.number(i, x) || ...) continue;
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/read_report.h"
#include "io/text_file.h"

namespace navd::io {

class RowParser {
 public:
  /// names: the column names used in messages, one per expected field.
  RowParser(ReadReport& report, const TextFile& file, std::vector<std::string> names);

  /// Starts a row; false unless it has one field per column.
  bool begin(const std::vector<std::string_view>& fields);

  /// Field i as a finite number (std::from_chars, whole field).
  bool number(std::size_t i, double& out);
  /// As number(), but an empty field or "nan" is allowed and gives NaN.
  bool number_or_empty(std::size_t i, double& out);
  /// Field i as a time (s) strictly after the last accepted row's time.
  bool time_s(std::size_t i, double& t_s);
  /// As time_s(), on the integer-nanosecond time base of the samples.
  bool time_ns(std::size_t i, std::int64_t& t_ns);
  /// Field i as a time (s) in nanoseconds, without the ordering check.
  bool instant_ns(std::size_t i, std::int64_t& t_ns);

  /// Skips the row because field i has a value outside its domain.
  bool reject(std::size_t i, SkipReason reason, const std::string& why);

  /// Counts the row as read and makes its time the one to increase on.
  void accept();

 private:
  bool parse(std::size_t i, double& out, bool allow_empty);

  ReadReport& report_;
  const TextFile& file_;
  std::vector<std::string> names_;
  const std::vector<std::string_view>* fields_ = nullptr;
  bool have_last_ = false;
  double last_t_s_ = 0.0, pending_t_s_ = 0.0;
  std::int64_t last_t_ns_ = 0, pending_t_ns_ = 0;
};

}  // namespace navd::io
