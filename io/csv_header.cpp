#include "io/csv_header.h"

#include <algorithm>
#include <charconv>

#include "io/read_report.h"

namespace navd::io {
namespace {
bool looks_numeric(std::string_view s) {
  double v;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}
}  // namespace

CsvHeader CsvHeader::read(TextFile& file) {
  std::string_view line;
  if (!file.next(line)) throw FormatError(file.path(), 0, "", "empty file: no header row");
  std::vector<std::string_view> fields;
  split_csv(line, fields);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string name(fields[i]);
    const auto col = "#" + std::to_string(i + 1);
    if (name.empty()) throw FormatError(file.path(), file.line_no(), col, "empty column name");
    if (looks_numeric(name)) {
      throw FormatError(file.path(), file.line_no(), col,
                        "header row expected, found the number '" + name + "'");
    }
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      throw FormatError(file.path(), file.line_no(), name, "duplicate column name");
    }
    names.push_back(name);
  }
  return CsvHeader(file.path(), file.line_no(), std::move(names));
}

std::optional<std::size_t> CsvHeader::find(std::string_view name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names_.begin());
}

std::vector<std::size_t> CsvHeader::require(const std::vector<std::string>& names) const {
  std::vector<std::size_t> idx;
  std::vector<std::string> missing;
  for (const auto& n : names) {
    const auto i = find(n);
    if (i) idx.push_back(*i);
    else missing.push_back(n);
  }
  if (!missing.empty()) {
    fail(join(missing), missing.size() == 1 ? "required column missing"
                                            : "required columns missing");
  }
  return idx;
}

std::vector<std::size_t> CsvHeader::optional_group(const std::vector<std::string>& names) const {
  const bool any = std::any_of(names.begin(), names.end(), [&](const auto& n) { return find(n); });
  if (!any) return {};
  return require(names);
}

void CsvHeader::reject_unknown(const std::vector<std::string>& known) const {
  for (const auto& n : names_) {
    if (std::find(known.begin(), known.end(), n) == known.end()) {
      fail(n, "unknown column (known: " + join(known) + ")");
    }
  }
}

void CsvHeader::fail(const std::string& column, const std::string& why) const {
  throw FormatError(file_, line_, column, why);
}

}  // namespace navd::io
