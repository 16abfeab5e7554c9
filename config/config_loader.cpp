// Reading: a strict pass over the TOML tree against the schema's key list, then
// the schema visited with a Reader that converts each present key.
#include "config/config_loader.h"

#include <algorithm>
#include <sstream>
#include <toml++/toml.h>
#include <type_traits>
#include <vector>

#include "config/config_schema.h"
#include "drivers/bounded_read.h"
#include "config/device_checks.h"
#include "config/output_checks.h"
#include "filter/config_check.h"
#include "filter/rotation.h"

namespace navd {
namespace {
using config_detail::Choice;
using config_detail::Range;

std::string join_key(const std::string& section, const std::string& key) {
  return section.empty() ? key : section + "." + key;
}

int line_of(const toml::source_region& r) { return static_cast<int>(r.begin.line); }

std::string type_name(const toml::node& n) {
  std::ostringstream s;
  s << n.type();
  return s.str();
}

// Every section and full dotted key the schema knows, in file order.
struct KnownKeys {
  std::vector<std::string> sections, keys;
  std::string current;

  void section(const char* name, const char*) { sections.push_back(current = name); }
  void add(const char* key) { keys.push_back(join_key(current, key)); }
  template <class... A> void flag(const char* k, A&&...) { add(k); }
  template <class... A> void number(const char* k, A&&...) { add(k); }
  template <class... A> void integer(const char* k, A&&...) { add(k); }
  template <class... A> void text(const char* k, A&&...) { add(k); }
  template <class... A> void choice(const char* k, A&&...) { add(k); }
  template <class... A> void vec3(const char* k, A&&...) { add(k); }
  template <class... A> void rotation(const char* k, A&&...) { add(k); }
  template <class... A> void matrix3(const char* k, A&&...) { add(k); }
  template <class... A> void optional_vec3(const char* k, A&&...) { add(k); }
  template <class... A> void thermal(const char* k, A&&...) { add(k); }
  template <class... A> void int_list(const char* k, A&&...) { add(k); }
  template <class... A> void text_list(const char* k, A&&...) { add(k); }
  template <class... A> void seconds_ns(const char* k, A&&...) { add(k); }
};

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string suggestion(const std::string& key, const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  std::size_t best_d = std::max<std::size_t>(3, key.size() / 4) + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(key, c);
    if (d < best_d) best_d = d, best = &c;
  }
  return best ? "; did you mean '" + *best + "'?" : "";
}

// Keys that no longer do anything but that files written before may carry
// (configs, navlog headers): accepted and ignored, so that old recordings
// still replay. docs/config.md lists them.
constexpr const char* kRetiredKeys[] = {
    "imu.data",  // rates or increments: the samples say which (imu.csv's header, the decoder)
};

bool retired(const std::string& key) {
  return std::find(std::begin(kRetiredKeys), std::end(kRetiredKeys), key) != std::end(kRetiredKeys);
}

// Rejects what the schema does not know, so that a typo cannot silently
// leave a default in place.
void check_known(const toml::table& table, const std::string& path, const KnownKeys& known,
                 const std::string& file) {
  const auto has = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (auto&& [k, node] : table) {
    const std::string key = join_key(path, std::string(k.str()));
    const int line = line_of(k.source()) ? line_of(k.source()) : line_of(node.source());
    if (has(known.sections, key)) {
      if (!node.is_table())
        throw ConfigError(file, line, key, "must be a table [" + key + "], got " + type_name(node));
      check_known(*node.as_table(), key, known, file);
    } else if (node.is_table()) {
      throw ConfigError(file, line, key, "unknown section" + suggestion(key, known.sections));
    } else if (!has(known.keys, key) && !retired(key)) {
      throw ConfigError(file, line, key, "unknown key" + suggestion(key, known.keys));
    }
  }
}

class Reader {
 public:
  Reader(const toml::table& root, const std::string& file) : root_(root), file_(file) {}

  void section(const char* name, const char*) {
    section_ = name;
    table_ = root_.at_path(name).as_table();
  }

  void flag(const char* key, bool& out, const char*) {
    if (const toml::node* n = find(key)) {
      if (!n->is_boolean()) fail(*n, key, "expected true or false, got " + type_name(*n));
      out = n->as_boolean()->get();
    }
  }

  void number(const char* key, double& out, config_detail::Unit unit, Range range, const char*) {
    if (const toml::node* n = find(key)) out = unit.to_si(read_number(*n, key, range));
  }

  template <class Int>
  void integer(const char* key, Int& out, std::int64_t min, std::int64_t max, const char*) {
    if (const toml::node* n = find(key)) out = static_cast<Int>(read_integer(*n, key, min, max));
  }

  // A fixed-length array (std::array) or any length (std::vector) of integers.
  template <class List>
  void int_list(const char* key, List& out, std::int64_t min, std::int64_t max, const char*) {
    const toml::node* n = find(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a) fail(*n, key, "expected an array of integers, got " + type_name(*n));
    if constexpr (std::is_same_v<List, std::vector<int>>) {
      out.assign(a->size(), 0);
    } else if (a->size() != out.size()) {
      fail(*n, key, "expected an array of " + std::to_string(out.size()) + " integers, got " +
                        std::to_string(a->size()));
    }
    for (std::size_t i = 0; i < a->size(); ++i)
      out[i] = static_cast<int>(read_integer(*a->get(i), key, min, max));
  }

  void seconds_ns(const char* key, std::int64_t& out, const char*) {
    if (const toml::node* n = find(key)) out = s_to_ns(read_number(*n, key, Range::NonNegative));
  }

  void text(const char* key, std::string& out, const char*) {
    if (const toml::node* n = find(key)) out = read_string(*n, key);
  }

  void text_list(const char* key, std::vector<std::string>& out, const char*) {
    const toml::node* n = find(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a) fail(*n, key, "expected an array of strings, got " + type_name(*n));
    out.clear();
    for (const toml::node& e : *a) out.push_back(read_string(e, key));
  }

  template <class E, std::size_t N>
  void choice(const char* key, E& out, const std::array<Choice<E>, N>& names, const char*) {
    const toml::node* n = find(key);
    if (!n) return;
    const std::string s = read_string(*n, key);
    std::string allowed;
    for (const Choice<E>& c : names) {
      if (s == c.name) {
        out = c.value;
        return;
      }
      allowed += std::string(allowed.empty() ? "" : ", ") + "\"" + c.name + "\"";
    }
    fail(*n, key, "\"" + s + "\" is not one of " + allowed);
  }

  void vec3(const char* key, Eigen::Vector3d& out, const char*) {
    if (const toml::node* n = find(key)) out = read_vec3(*n, key);
  }

  void rotation(const char* key, Eigen::Matrix3d& out, const char*) {
    if (const toml::node* n = find(key)) {
      const Eigen::Vector3d rpy = read_vec3(*n, key).unaryExpr(
          [](double deg) { return config_detail::kDeg.to_si(deg); });
      out = euler_to_C_b_n(rpy.x(), rpy.y(), rpy.z());
    }
  }

  void matrix3(const char* key, Eigen::Matrix3d& out, const char*) {
    const toml::node* n = find(key);
    if (!n) return;
    const std::vector<std::vector<double>> rows = read_rows(*n, key, 3, 3);
    for (int i = 0; i < 3; ++i) out.row(i) = Eigen::Vector3d(rows[i].data()).transpose();
    if (!(std::abs(out.determinant()) > 1e-9)) fail(*n, key, "must be an invertible matrix");
  }

  void optional_vec3(const char* key, bool& present, Eigen::Vector3d& out, const char*) {
    if (const toml::node* n = find(key)) {
      out = read_vec3(*n, key);
      present = true;
    }
  }

  void thermal(const char* key, ThermalModel& out, const char*) {
    const toml::node* n = find(key);
    if (!n) return;
    const std::vector<std::vector<double>> rows = read_rows(*n, key, 1, ThermalModel::kMaxOrder);
    out.order = static_cast<int>(rows[0].size());
    out.c.setZero();
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < out.order; ++k) out.c(i, k) = rows[i][k];
  }

 private:
  const toml::node* find(const char* key) const { return table_ ? table_->get(key) : nullptr; }

  [[noreturn]] void fail(const toml::node& n, const std::string& key,
                         const std::string& why) const {
    throw ConfigError(file_, line_of(n.source()), join_key(section_, key), why);
  }

  double read_number(const toml::node& n, const std::string& key, Range range) const {
    if (!n.is_number()) fail(n, key, "expected a number, got " + type_name(n));
    const double v = n.is_integer() ? static_cast<double>(n.as_integer()->get())
                                    : n.as_floating_point()->get();
    std::ostringstream got;
    got << ", got " << v;
    if (!std::isfinite(v)) fail(n, key, "must be finite" + got.str());
    if (range == Range::NonNegative && !(v >= 0.0)) fail(n, key, "must be >= 0" + got.str());
    if (range == Range::Positive && !(v > 0.0)) fail(n, key, "must be > 0" + got.str());
    if (range == Range::Probability && !(v > 0.0 && v < 1.0))
      fail(n, key, "must be between 0 and 1 (exclusive)" + got.str());
    return v;
  }

  std::int64_t read_integer(const toml::node& n, const std::string& key, std::int64_t min,
                            std::int64_t max) const {
    if (!n.is_integer()) fail(n, key, "expected an integer, got " + type_name(n));
    const std::int64_t v = n.as_integer()->get();
    if (v < min || v > max)
      fail(n, key, "must be between " + std::to_string(min) + " and " + std::to_string(max) +
                       ", got " + std::to_string(v));
    return v;
  }

  std::string read_string(const toml::node& n, const std::string& key) const {
    if (!n.is_string()) fail(n, key, "expected a string, got " + type_name(n));
    return n.as_string()->get();
  }

  // An array of min..max numbers.
  std::vector<double> read_row(const toml::node& n, const std::string& key, std::size_t min,
                               std::size_t max) const {
    const toml::array* a = n.as_array();
    const std::string expected = min == max ? std::to_string(min)
                                            : std::to_string(min) + " to " + std::to_string(max);
    if (!a || a->size() < min || a->size() > max)
      fail(n, key, "expected an array of " + expected + " numbers, got " +
                       (a ? "an array of " + std::to_string(a->size()) : type_name(n)));
    std::vector<double> row;
    for (const toml::node& e : *a) row.push_back(read_number(e, key, Range::Any));
    return row;
  }

  Eigen::Vector3d read_vec3(const toml::node& n, const std::string& key) const {
    return Eigen::Vector3d(read_row(n, key, 3, 3).data());
  }

  // Three rows of the same length, min..max numbers each.
  std::vector<std::vector<double>> read_rows(const toml::node& n, const std::string& key,
                                             std::size_t min, std::size_t max) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3)
      fail(n, key, "expected three rows (an array of 3 arrays), got " +
                       (a ? "an array of " + std::to_string(a->size()) : type_name(n)));
    std::vector<std::vector<double>> rows;
    for (const toml::node& r : *a) rows.push_back(read_row(r, key, min, max));
    if (rows[1].size() != rows[0].size() || rows[2].size() != rows[0].size())
      fail(n, key, "rows must have the same length");
    return rows;
  }

  const toml::table& root_;
  const std::string& file_;
  std::string section_;
  const toml::table* table_ = nullptr;
};

// TOML syntax errors carry a position but no key: recover the key from the
// text (the last [section] header above and the name left of '=' on the line).
std::string key_at_line(std::string_view text, std::size_t line) {
  const auto trim = [](const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return std::string();
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
  };
  std::istringstream in{std::string(text)};
  std::string section, l;
  for (std::size_t i = 1; i <= line && std::getline(in, l); ++i) {
    const std::string t = trim(l);
    if (!t.empty() && t[0] == '[') {
      const auto b = t.find_first_not_of("[ \t");
      section = b == std::string::npos ? std::string() : trim(t.substr(b, t.find(']', b) - b));
    } else if (i == line) {
      return join_key(section, trim(l.substr(0, l.find('='))));
    }
  }
  return section;
}

}  // namespace

ConfigError::ConfigError(const std::string& file, int line, const std::string& key,
                         const std::string& why)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (key.empty() ? std::string() : key + ": ") + why),
      file_(file),
      line_(line),
      key_(key) {}

NavdConfig parse_config(std::string_view toml_text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw ConfigError(source_name, static_cast<int>(where.line), key_at_line(toml_text, where.line),
                      "TOML syntax error at column " + std::to_string(where.column) + ": " +
                          std::string(e.description()));
  }
  NavdConfig config;
  KnownKeys known;
  config_detail::visit_schema(known, std::as_const(config));
  check_known(root, "", known, source_name);
  Reader reader(root, source_name);
  config_detail::visit_schema(reader, config);
  const auto line_of_key = [&root](const std::string& key) {
    const toml::node_view<const toml::node> n = std::as_const(root).at_path(key);
    return n ? line_of(n.node()->source()) : 0;
  };
  config_detail::finish_devices(config, source_name, line_of_key);
  config_detail::finish_outputs(config, source_name, line_of_key);
  // The filter's own requirements, at the key's line (or its section's, for
  // a default that another key made invalid).
  const std::vector<ConfigProblem> problems = validate(config.filter);
  if (!problems.empty()) {
    const std::string& key = problems.front().key;
    const int line = line_of_key(key);
    throw ConfigError(source_name, line ? line : line_of_key(key.substr(0, key.rfind('.'))), key,
                      problems.front().reason);
  }
  config.source = source_name;
  return config;
}

NavdConfig load_config(const std::string& path) {
  std::string text, why;
  if (!drv::read_bounded(path, kMaxConfigBytes, "config", text, why)) throw ConfigError(path, 0, "", why);
  return parse_config(text, path);
}

}  // namespace navd
