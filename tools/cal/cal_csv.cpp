#include "tools/cal/cal_csv.h"

#include <charconv>
#include <cmath>

#include "io/csv_header.h"
#include "io/read_report.h"
#include "io/text_file.h"

namespace navd::cal {

CalCsv::CalCsv(const std::string& path, const std::vector<std::string>& required) : path_(path) {
  io::TextFile file(path);
  const io::CsvHeader header = io::CsvHeader::read(file);
  header.require(required);
  names_ = header.names();
  std::vector<std::string_view> f;
  for (std::string_view line; file.next(line);) {
    io::split_csv(line, f);
    if (f.size() != names_.size())
      throw io::FormatError(
          path, file.line_no(), "",
          std::to_string(f.size()) + " fields, the header has " + std::to_string(names_.size()));
    fields_.emplace_back(f.begin(), f.end());
    lines_.push_back(file.line_no());
  }
  if (fields_.empty()) throw io::FormatError(path, file.line_no(), "", "no data rows");
}

bool CalCsv::has(const std::string& column) const {
  for (const auto& n : names_)
    if (n == column) return true;
  return false;
}

std::size_t CalCsv::column(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return i;
  throw io::FormatError(path_, 0, name, "required column missing");
}

double CalCsv::number(std::size_t row, std::size_t col) const {
  const std::string& s = fields_[row][col];
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw io::FormatError(path_, lines_[row], names_[col], "'" + s + "' is not a number");
  if (!std::isfinite(v))
    throw io::FormatError(path_, lines_[row], names_[col],
                          "'" + s + "' is not a finite number: remove or repair the row");
  return v;
}

std::vector<double> CalCsv::numbers(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> v(rows());
  for (std::size_t r = 0; r < rows(); ++r) v[r] = number(r, c);
  return v;
}

}  // namespace navd::cal
