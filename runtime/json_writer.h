// A JSON object written into a caller's fixed buffer, without allocating:
// the datagrams navd publishes are encoded on the filter thread, which must
// not allocate after start (docs/status.md).
#pragma once

#include <cstddef>
#include <cstdint>

namespace navd::runtime {

class JsonWriter {
 public:
  static constexpr int kMaxDepth = 8;

  /// Writes into buf[0, capacity); the text is NUL-terminated while it fits.
  JsonWriter(char* buf, std::size_t capacity);

  /// `key` names the member in an object; nullptr inside an array and for
  /// the outermost object.
  JsonWriter& begin_object(const char* key = nullptr);
  JsonWriter& end_object();
  JsonWriter& begin_array(const char* key);
  JsonWriter& end_array();
  /// A number with `decimals` digits after the point; null when not finite.
  JsonWriter& number(const char* key, double v, int decimals);
  JsonWriter& integer(const char* key, std::int64_t v);
  JsonWriter& boolean(const char* key, bool b);
  /// A string, escaped (quote, backslash, control characters).
  JsonWriter& string(const char* key, const char* s);
  JsonWriter& null(const char* key);

  /// False when the buffer was too small or the nesting unbalanced or too deep.
  bool ok() const { return ok_ && depth_ == 0; }
  /// Length of the text so far (without the NUL).
  std::size_t size() const { return n_; }

 private:
  void member(const char* key);  // the comma and "key":
  void quoted(const char* s);
  void put(char c);
  void put(const char* s);
  void printf_value(const char* fmt, ...) __attribute__((format(printf, 2, 3)));
  void open(char c);
  void close(char c);

  char* buf_;
  std::size_t cap_, n_ = 0;
  int depth_ = 0;
  bool first_[kMaxDepth + 1] = {};
  bool ok_ = true;
};

}  // namespace navd::runtime
