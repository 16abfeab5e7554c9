// The header row of a navd CSV file: column names, located by name so the
// column order is free.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/text_file.h"

namespace navd::io {

class CsvHeader {
 public:
  /// Reads the header from the first non-comment line of the file. Throws
  /// FormatError for an empty file, an empty or duplicate column name, or a
  /// first line of numbers (a file without header).
  static CsvHeader read(TextFile& file);

  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }
  std::optional<std::size_t> find(std::string_view name) const;

  /// Indices of the named columns; throws FormatError naming every missing one.
  std::vector<std::size_t> require(const std::vector<std::string>& names) const;

  /// Indices of a group of columns that must be all present or all absent:
  /// empty when all are absent; throws FormatError naming the missing ones
  /// when only some are present.
  std::vector<std::size_t> optional_group(const std::vector<std::string>& names) const;

  /// Throws FormatError naming the first column that is not in `known`.
  void reject_unknown(const std::vector<std::string>& known) const;

 private:
  CsvHeader(std::string file, std::size_t line, std::vector<std::string> names)
      : file_(std::move(file)), line_(line), names_(std::move(names)) {}
  [[noreturn]] void fail(const std::string& column, const std::string& why) const;

  std::string file_;
  std::size_t line_;
  std::vector<std::string> names_;
};

}  // namespace navd::io
