#include "io/read_report.h"

#include <numeric>

namespace navd::io {
namespace {
std::string format_what(const std::string& file, std::size_t line, const std::string& column,
                        const std::string& why) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!column.empty()) s += "column " + column + ": ";
  return s + why;
}
}  // namespace

FormatError::FormatError(std::string file, std::size_t line, std::string column, std::string why)
    : std::runtime_error(format_what(file, line, column, why)),
      file_(std::move(file)),
      line_(line),
      column_(std::move(column)),
      why_(std::move(why)) {}

const char* to_string(SkipReason reason) {
  switch (reason) {
    case SkipReason::NotANumber: return "not a number";
    case SkipReason::NotFinite: return "not finite";
    case SkipReason::FieldCount: return "wrong field count";
    case SkipReason::TimeOrder: return "time not increasing";
    case SkipReason::BadValue: return "value out of range";
  }
  return "unknown";
}

void ReadReport::skip(SkipReason reason, std::string message) {
  ++skipped[static_cast<std::size_t>(reason)];
  if (messages.size() < kMaxMessages) messages.push_back(std::move(message));
}

std::size_t ReadReport::skipped_total() const {
  return std::accumulate(skipped.begin(), skipped.end(), std::size_t{0});
}

std::string ReadReport::summary() const {
  std::string s = file + ": " + std::to_string(rows_read) + " rows, " +
                  std::to_string(skipped_total()) + " skipped";
  if (clean()) return s;
  std::string sep = " (";
  for (std::size_t i = 0; i < kSkipReasonCount; ++i) {
    if (skipped[i] == 0) continue;
    s += sep + std::to_string(skipped[i]) + " " + to_string(static_cast<SkipReason>(i));
    sep = ", ";
  }
  s += ")";
  for (const auto& m : messages) s += "\n  " + m;
  if (skipped_total() > messages.size()) s += "\n  ...";
  return s;
}

}  // namespace navd::io
