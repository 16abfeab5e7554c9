#include "io/text_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <sys/stat.h>

#include "io/read_report.h"

namespace navd::io {
namespace {
constexpr std::size_t kBufferBytes = 1 << 20;

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view strip(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}
}  // namespace

TextFile::TextFile(std::string path)
    : path_(std::move(path)), file_(std::fopen(path_.c_str(), "rb"), &std::fclose) {
  if (!file_) throw FormatError(path_, 0, "", std::string("cannot open: ") + std::strerror(errno));
  // A small file gets a small buffer: allocating and clearing the full one
  // dominated reading it (a line longer than the buffer still grows it).
  struct stat st {};
  const bool sized = fstat(fileno(file_.get()), &st) == 0 && st.st_size >= 0;
  buf_.resize(sized ? std::min<std::size_t>(kBufferBytes, static_cast<std::size_t>(st.st_size) + 1)
                    : kBufferBytes);
  // A first pass counts the lines so that readers reserve their output once
  // instead of growing it (and copying it) as they go.
  std::size_t n;
  char last = '\n';
  while ((n = std::fread(buf_.data(), 1, buf_.size(), file_.get())) > 0) {
    bytes_ += n;
    // memchr skips whole lines at a time; std::count looks at every byte.
    const char* const end = buf_.data() + n;
    for (const char* p = buf_.data(); (p = static_cast<const char*>(std::memchr(p, '\n', end - p)));
         ++p) {
      ++line_count_;
    }
    last = buf_[n - 1];
  }
  if (last != '\n') ++line_count_;
  if (std::ferror(file_.get())) throw FormatError(path_, 0, "", "read error");
  std::rewind(file_.get());
}

bool TextFile::fill() {
  if (eof_) return false;
  std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
  end_ -= begin_;
  begin_ = 0;
  if (end_ == buf_.size()) buf_.resize(2 * buf_.size());  // a line longer than the buffer
  end_ += std::fread(buf_.data() + end_, 1, buf_.size() - end_, file_.get());
  if (std::ferror(file_.get())) throw FormatError(path_, line_no_ + 1, "", "read error");
  eof_ = std::feof(file_.get()) != 0;
  return true;
}

bool TextFile::next(std::string_view& line) {
  while (true) {
    const char* start = buf_.data() + begin_;
    const auto* nl = static_cast<const char*>(std::memchr(start, '\n', end_ - begin_));
    if (!nl && fill()) continue;
    if (!nl && begin_ == end_) return false;
    const std::size_t len = nl ? static_cast<std::size_t>(nl - start) : end_ - begin_;
    line = strip(std::string_view(start, len));
    begin_ += nl ? len + 1 : len;
    end_offset_ += nl ? len + 1 : len;
    ++line_no_;
    if (!line.empty() && line.front() != '#') return true;
  }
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
