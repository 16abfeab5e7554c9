// Writing: the schema visited with a Writer that prints each member back in
// the file's unit, with enough digits that reading it gives the same double.
#include <charconv>
#include <sstream>

#include "config/config_loader.h"
#include "config/config_schema.h"
#include "filter/rotation.h"

namespace navd {
namespace {
using config_detail::Choice;
using config_detail::Range;

// Shortest text that reads back as the same double; always a TOML float.
std::string format(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// The file value whose conversion comes nearest si (exactly, for a value
// read from a file), in the fewest digits: inverting the factors alone can
// land an ulp or two beside the value the user wrote (0.10000000000000002
// for 0.1), which converts back at least as near.
double to_file_unit(double si, config_detail::Unit unit) {
  const double u = si * unit.div / unit.mul;
  const auto err = [&](double c) { return std::abs(unit.to_si(c) - si); };
  double best = u;
  double lo = u, hi = u;
  for (int i = 0; i < 4; ++i) {
    lo = std::nextafter(lo, -HUGE_VAL);
    hi = std::nextafter(hi, HUGE_VAL);
    for (const double c : {lo, hi})
      if (err(c) < err(best) || (err(c) == err(best) && format(c).size() < format(best).size())) best = c;
  }
  return best;
}

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      q += '\\';
      q += ch;
    } else if (c < 0x20 || c == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", c);
      q += esc;
    } else {
      q += ch;
    }
  }
  return q + "\"";
}

std::string array(const double* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + format(v[i]);
  return s + "]";
}

class Writer {
 public:
  std::string str() const { return out_.str(); }

  void section(const char* name, const char* comment) {
    out_ << "\n# " << comment << "\n[" << name << "]\n";
  }
  void flag(const char* key, bool b, const char* c) { line(key, b ? "true" : "false", c); }
  void number(const char* key, double si, config_detail::Unit unit, Range, const char* c) {
    line(key, format(to_file_unit(si, unit)), c);
  }
  template <class Int>
  void integer(const char* key, Int i, std::int64_t, std::int64_t, const char* c) {
    line(key, std::to_string(i), c);
  }
  template <class List>
  void int_list(const char* key, const List& l, std::int64_t, std::int64_t, const char* c) {
    std::string s = "[";
    for (std::size_t i = 0; i < l.size(); ++i) s += (i ? ", " : "") + std::to_string(l[i]);
    line(key, s + "]", c);
  }
  void seconds_ns(const char* key, std::int64_t ns, const char* c) {
    line(key, format(ns_to_s(ns)), c);
  }
  void text(const char* key, const std::string& s, const char* c) { line(key, quote(s), c); }
  void text_list(const char* key, const std::vector<std::string>& l, const char* c) {
    std::string s = "[";
    for (std::size_t i = 0; i < l.size(); ++i) s += (i ? ", " : "") + quote(l[i]);
    line(key, s + "]", c);
  }

  template <class E, std::size_t N>
  void choice(const char* key, E value, const std::array<Choice<E>, N>& names, const char* c) {
    for (const Choice<E>& n : names)
      if (n.value == value) line(key, quote(n.name), c);
  }

  void vec3(const char* key, const Eigen::Vector3d& v, const char* c) {
    line(key, array(v.data(), 3), c);
  }

  void rotation(const char* key, const Eigen::Matrix3d& C, const char* c) {
    Eigen::Vector3d rpy = C_b_n_to_euler(C);
    // + 0.0: print -0 as 0.
    for (double& a : rpy) a = to_file_unit(a, config_detail::kDeg) + 0.0;
    line(key, array(rpy.data(), 3), c);
  }

  void matrix3(const char* key, const Eigen::Matrix3d& m, const char* c) {
    line(key, rows(m, 3), c);
  }

  void optional_vec3(const char* key, bool present, const Eigen::Vector3d& v, const char* c) {
    if (present)
      vec3(key, v, c);
    else
      line(std::string("# ") + key, "[x, y, z]", c);
  }

  void thermal(const char* key, const ThermalModel& m, const char* c) {
    if (m.order > 0)
      line(key, rows(m.c, m.order), c);
    else
      line(std::string("# ") + key, "[[c1, c2, c3], [c1, c2, c3], [c1, c2, c3]]", c);
  }

 private:
  template <class M>
  static std::string rows(const M& m, int cols) {
    std::string s = "[";
    for (int i = 0; i < 3; ++i) {
      double v[3];
      for (int k = 0; k < cols; ++k) v[k] = m(i, k);
      s += (i ? ", " : "") + array(v, cols);
    }
    return s + "]";
  }

  void line(const std::string& key, const std::string& value, const char* comment) {
    out_ << key << " = " << value;
    if (*comment) out_ << "  # " << comment;
    out_ << "\n";
  }

  std::ostringstream out_;
};

}  // namespace

std::string to_toml(const NavdConfig& config) {
  Writer w;
  config_detail::visit_schema(w, config);
  return "# navd configuration. Keys, units and defaults: docs/config.md." + w.str();
}

}  // namespace navd
