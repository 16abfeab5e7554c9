#include "io/csv_writer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "io/number_format.h"

namespace navd::io {
namespace {
constexpr std::size_t kBufferBytes = 1 << 20;
constexpr std::size_t kMaxField = kMaxNumberChars;

bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}
}  // namespace

ColumnSpec column_spec(std::string name) {
  auto fixed = [&](int p) { return ColumnSpec{std::move(name), Notation::Fixed, p}; };
  if (name == "t_s" || name == "t_rx_s" || name == "lat_deg" || name == "lon_deg") return fixed(9);
  if (name == "status" || name == "fix") return fixed(0);
  if (ends_with(name, "_deg")) return fixed(6);
  if (ends_with(name, "_m")) return fixed(5);
  // Velocity increments (dv_x_mps, ...) are a thousand times smaller than
  // velocities and need significant digits, not decimals.
  if (ends_with(name, "_mps") && name.compare(0, 3, "dv_") != 0) return fixed(6);
  return ColumnSpec{std::move(name), Notation::General, 12};
}

std::vector<ColumnSpec> column_specs(const std::vector<std::string>& names) {
  std::vector<ColumnSpec> specs;
  specs.reserve(names.size());
  for (const auto& n : names) specs.push_back(column_spec(n));
  return specs;
}

CsvWriter::CsvWriter(std::string path, std::vector<ColumnSpec> columns, const std::string& comment)
    : path_(std::move(path)), columns_(std::move(columns)), file_(nullptr, &std::fclose) {
  if (columns_.empty()) throw std::runtime_error(path_ + ": a CSV file needs at least one column");
  for (const auto& c : columns_) {
    if (c.name.empty() || c.name.find_first_of(",\n#") != std::string::npos) {
      throw std::runtime_error(path_ + ": invalid column name '" + c.name + "'");
    }
    const bool fixed = c.notation == Notation::Fixed;
    if (c.precision < (fixed ? 0 : 1) || c.precision > (fixed ? 17 : 15)) {
      throw std::runtime_error(path_ + ": column " + c.name + ": precision out of " +
                               (fixed ? "[0, 17]" : "[1, 15]"));
    }
  }
  file_.reset(std::fopen(path_.c_str(), "wb"));
  if (!file_) throw std::runtime_error("cannot create " + path_ + ": " + std::strerror(errno));
  buf_.resize(std::max(kBufferBytes, columns_.size() * (kMaxField + 1) + 1));  // a row fits
  std::string head;
  std::size_t start = 0;
  while (start < comment.size()) {
    const std::size_t end = std::min(comment.find('\n', start), comment.size());
    head += "# " + comment.substr(start, end - start) + "\n";
    start = end + 1;
  }
  for (std::size_t i = 0; i < columns_.size(); ++i) head += (i ? "," : "") + columns_[i].name;
  head += "\n";
  put(head.data(), head.size());
}

CsvWriter::~CsvWriter() {
  if (!file_) return;
  flush();
}

void CsvWriter::put(const char* s, std::size_t n) {
  while (n > 0) {
    if (used_ == buf_.size()) flush();
    const std::size_t k = std::min(n, buf_.size() - used_);
    std::memcpy(buf_.data() + used_, s, k);
    used_ += k;
    s += k;
    n -= k;
  }
}

void CsvWriter::write_row(const double* values) {
  // Room for the longest row is made once per row, not per field.
  const std::size_t n = columns_.size();
  if (buf_.size() - used_ < n * (kMaxField + 1) + 1) flush();
  char* p = buf_.data() + used_;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) *p++ = ',';
    const double v = values[i];
    if (!std::isnan(v)) {
      const ColumnSpec& c = columns_[i];
      p = c.notation == Notation::Fixed ? format_fixed(p, v, c.precision)
                                        : format_general(p, v, c.precision);
    }
  }
  *p++ = '\n';
  used_ = static_cast<std::size_t>(p - buf_.data());
}

void CsvWriter::write_row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument(path_ + ": row of " + std::to_string(values.size()) +
                                " values, expected " + std::to_string(columns_.size()));
  }
  write_row(values.data());
}

void CsvWriter::flush() {
  if (used_ > 0 && std::fwrite(buf_.data(), 1, used_, file_.get()) != used_) failed_ = true;
  used_ = 0;
}

void CsvWriter::close() {
  if (!file_) return;
  flush();
  const bool close_failed = std::fclose(file_.release()) != 0;
  if (failed_ || close_failed) throw std::runtime_error("error writing " + path_);
}

}  // namespace navd::io
