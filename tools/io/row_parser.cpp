#include "tools/io/row_parser.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "filter/samples.h"

namespace navd::io {
namespace {
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
}  // namespace

RowParser::RowParser(ReadReport& report, const TextFile& file, std::vector<std::string> names)
    : report_(report), file_(file), names_(std::move(names)) {
  report_.file = file.path();
}

bool RowParser::begin(const std::vector<std::string_view>& fields) {
  fields_ = &fields;
  if (fields.size() == names_.size()) return true;
  report_.skip(SkipReason::FieldCount, file_.path() + ":" + std::to_string(file_.line_no()) + ": " +
                                           std::to_string(fields.size()) + " fields, expected " +
                                           std::to_string(names_.size()));
  return false;
}

bool RowParser::parse(std::size_t i, double& out, bool allow_empty) {
  const std::string_view f = (*fields_)[i];
  if (f.empty()) {
    if (allow_empty) {
      out = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
    return reject(i, SkipReason::NotANumber, "empty");
  }
  const auto r = std::from_chars(f.data(), f.data() + f.size(), out);
  if (r.ec == std::errc() && r.ptr == f.data() + f.size() && std::isfinite(out)) return true;
  const std::string quoted = "'" + std::string(f) + "'";
  if (r.ec == std::errc::result_out_of_range) {
    return reject(i, SkipReason::BadValue, quoted + " is out of range");
  }
  if (r.ec != std::errc() || r.ptr != f.data() + f.size()) {
    return reject(i, SkipReason::NotANumber, quoted + " is not a number");
  }
  return reject(i, SkipReason::NotFinite, quoted + " is not finite");
}

bool RowParser::number(std::size_t i, double& out) { return parse(i, out, false); }

bool RowParser::number_or_empty(std::size_t i, double& out) { return parse(i, out, true); }

bool RowParser::time_s(std::size_t i, double& t_s) {
  if (!number(i, t_s)) return false;
  if (have_last_ && !(t_s > last_t_s_)) {
    return reject(i, SkipReason::TimeOrder,
                  std::string((*fields_)[i]) + " does not increase on the previous row's " +
                      shortest(last_t_s_));
  }
  pending_t_s_ = t_s;
  return true;
}

bool RowParser::instant_ns(std::size_t i, std::int64_t& t_ns) {
  double t_s;
  if (!number(i, t_s)) return false;
  // Beyond this the nanosecond count overflows int64.
  if (std::abs(t_s) > 9.2e9) return reject(i, SkipReason::BadValue, "time out of range");
  t_ns = s_to_ns(t_s);
  return true;
}

bool RowParser::time_ns(std::size_t i, std::int64_t& t_ns) {
  if (!instant_ns(i, t_ns)) return false;
  if (have_last_ && t_ns <= last_t_ns_) {
    return reject(i, SkipReason::TimeOrder,
                  std::string((*fields_)[i]) + " does not increase on the previous row's " +
                      shortest(ns_to_s(last_t_ns_)));
  }
  pending_t_ns_ = t_ns;
  return true;
}

bool RowParser::reject(std::size_t i, SkipReason reason, const std::string& why) {
  report_.skip(reason, file_.path() + ":" + std::to_string(file_.line_no()) + ": field " +
                           names_[i] + ": " + why);
  return false;
}

void RowParser::accept() {
  ++report_.rows_read;
  have_last_ = true;
  last_t_s_ = pending_t_s_;
  last_t_ns_ = pending_t_ns_;
}

}  // namespace navd::io
