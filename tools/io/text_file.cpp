#include "tools/io/text_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "tools/io/read_report.h"

namespace navd::io {
namespace {
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view strip(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}
}  // namespace

TextFile::TextFile(std::string path) : path_(std::move(path)) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path_.c_str(), "rb"), &std::fclose);
  if (!f) throw FormatError(path_, 0, "", std::string("cannot open: ") + std::strerror(errno));
  char chunk[1 << 16];
  std::size_t n;
  while ((n = std::fread(chunk, 1, sizeof chunk, f.get())) > 0) text_.append(chunk, n);
  if (std::ferror(f.get())) throw FormatError(path_, 0, "", "read error");
}

bool TextFile::next(std::string_view& line) {
  while (pos_ < text_.size()) {
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    const std::string_view raw(text_.data() + pos_, end - pos_);
    pos_ = end + 1;
    ++line_no_;
    line = strip(raw);
    if (!line.empty() && line.front() != '#') return true;
  }
  return false;
}

std::size_t TextFile::lines_left() const {
  if (pos_ >= text_.size()) return 0;
  return 1 + static_cast<std::size_t>(std::count(text_.begin() + pos_, text_.end(), '\n'));
}

void split_csv(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  while (true) {
    const std::size_t comma = line.find(',');
    fields.push_back(strip(line.substr(0, comma)));
    if (comma == std::string_view::npos) return;
    line.remove_prefix(comma + 1);
  }
}

void split_blanks(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
}

}  // namespace navd::io
