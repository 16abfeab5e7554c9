// Streaming CSV output: a header, then rows of doubles formatted with
// std::to_chars at a fixed precision per column into one large buffer that is
// written with fwrite when full. Formats of the columns: docs/formats.md.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace navd::io {

enum class Notation {
  Fixed,    // `precision` digits after the decimal point
  General,  // `precision` significant digits, exponent when needed
};

struct ColumnSpec {
  std::string name;
  Notation notation = Notation::General;
  int precision = 12;  // Fixed: 0..17 decimals; General: 1..15 digits
};

/// The format navd writes a column with, chosen from the unit in its name so
/// that the rounding stays far below the accuracies navd is tested to:
/// t_s, t_rx_s and lat/lon in degrees with 9 decimals (1 ns, ~0.1 mm), other
/// angles in degrees with 6, lengths in m with 5, speeds in m/s with 6 (not
/// the velocity increments dv_*), the
/// integer columns status and fix with none; anything else (sensor data,
/// covariances, estimated parameters) with 12 significant digits.
ColumnSpec column_spec(std::string name);

/// column_spec() of each name.
std::vector<ColumnSpec> column_specs(const std::vector<std::string>& names);

class CsvWriter {
 public:
  /// Creates (truncates) the file and writes `comment` lines (each prefixed
  /// with "# ") and the header. Throws std::runtime_error if the file cannot
  /// be created or a column spec is invalid.
  CsvWriter(std::string path, std::vector<ColumnSpec> columns, const std::string& comment = "");
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  /// Flushes and closes if close() was not called; an I/O error is lost here.
  ~CsvWriter();

  const std::string& path() const { return path_; }
  std::size_t cols() const { return columns_.size(); }

  /// Writes one row of cols() values. NaN is written as an empty field
  /// ("no value"), e.g. the velocity of a GPS epoch without velocity.
  void write_row(const double* values);
  /// As above; throws std::invalid_argument unless values.size() == cols().
  void write_row(const std::vector<double>& values);

  /// Flushes and closes; throws std::runtime_error on an I/O error.
  void close();

 private:
  void flush();
  void put(const char* s, std::size_t n);

  std::string path_;
  std::vector<ColumnSpec> columns_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  std::vector<char> buf_;
  std::size_t used_ = 0;
  bool failed_ = false;
};

}  // namespace navd::io
