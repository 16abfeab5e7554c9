#include "runtime/json_writer.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace navd::runtime {

JsonWriter::JsonWriter(char* buf, std::size_t capacity) : buf_(buf), cap_(capacity) {
  if (cap_ > 0) buf_[0] = '\0';
  else ok_ = false;
}

void JsonWriter::put(char c) {
  if (n_ + 1 >= cap_) {
    ok_ = false;
    return;
  }
  buf_[n_++] = c;
  buf_[n_] = '\0';
}

void JsonWriter::put(const char* s) {
  while (*s) put(*s++);
}

void JsonWriter::printf_value(const char* fmt, ...) {
  if (!ok_) return;
  va_list ap;
  va_start(ap, fmt);
  const int w = std::vsnprintf(buf_ + n_, cap_ - n_, fmt, ap);
  va_end(ap);
  if (w < 0 || n_ + static_cast<std::size_t>(w) >= cap_) {
    ok_ = false;
    buf_[n_] = '\0';
    return;
  }
  n_ += static_cast<std::size_t>(w);
}

void JsonWriter::member(const char* key) {
  if (depth_ > 0) {
    if (!first_[depth_]) put(',');
    first_[depth_] = false;
  }
  if (key) {
    quoted(key);
    put(':');
  }
}

void JsonWriter::open(char c) {
  put(c);
  if (depth_ == kMaxDepth) {
    ok_ = false;
    return;
  }
  first_[++depth_] = true;
}

void JsonWriter::close(char c) {
  if (depth_ == 0) {
    ok_ = false;
    return;
  }
  --depth_;
  put(c);
}

JsonWriter& JsonWriter::begin_object(const char* key) {
  member(key);
  open('{');
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  close('}');
  return *this;
}
JsonWriter& JsonWriter::begin_array(const char* key) {
  member(key);
  open('[');
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  close(']');
  return *this;
}

JsonWriter& JsonWriter::number(const char* key, double v, int decimals) {
  member(key);
  if (!std::isfinite(v)) {
    put("null");
    return *this;
  }
  // + 0.0: no "-0.000".
  const double scale = std::pow(10.0, decimals);
  printf_value("%.*f", decimals, std::round(v * scale) / scale + 0.0);
  return *this;
}

JsonWriter& JsonWriter::integer(const char* key, std::int64_t v) {
  member(key);
  printf_value("%lld", static_cast<long long>(v));
  return *this;
}

JsonWriter& JsonWriter::boolean(const char* key, bool b) {
  member(key);
  put(b ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::null(const char* key) {
  member(key);
  put("null");
  return *this;
}

JsonWriter& JsonWriter::string(const char* key, const char* s) {
  member(key);
  quoted(s);
  return *this;
}

void JsonWriter::quoted(const char* s) {
  put('"');
  for (; *s; ++s) {
    const auto c = static_cast<unsigned char>(*s);
    if (c == '"' || c == '\\') {
      put('\\');
      put(*s);
    } else if (c < 0x20) {
      printf_value("\\u%04x", c);
    } else {
      put(*s);
    }
  }
  put('"');
}

}  // namespace navd::runtime
