// The calibration inputs (tilt.csv, turn.csv, thermal.csv, mag.csv; formats in
// docs/calibration.md) read whole, strictly: a calibration must not quietly
// lose or invent a sample, so a missing column, a row of the wrong length, a
// field that is not a finite number are errors naming file, line and column
// (io::FormatError), not skipped rows.
#pragma once

#include <string>
#include <vector>

namespace navd::cal {

class CalCsv {
 public:
  /// Reads the file; `required` columns must be present (all missing ones are
  /// named at once). Other columns are kept as text.
  CalCsv(const std::string& path, const std::vector<std::string>& required);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& names() const { return names_; }
  std::size_t rows() const { return fields_.size(); }
  bool has(const std::string& column) const;
  /// The index of a column; throws io::FormatError when it is missing.
  std::size_t column(const std::string& name) const;

  /// Field (row, col) as text.
  const std::string& text(std::size_t row, std::size_t col) const { return fields_[row][col]; }
  /// Field (row, col) as a finite number; throws io::FormatError "FILE:LINE:
  /// column NAME: ..." otherwise.
  double number(std::size_t row, std::size_t col) const;
  /// A whole column as numbers.
  std::vector<double> numbers(const std::string& name) const;
  /// The file's line of a row, for messages.
  std::size_t line(std::size_t row) const { return lines_[row]; }

 private:
  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::vector<std::string>> fields_;
  std::vector<std::size_t> lines_;
};

}  // namespace navd::cal
