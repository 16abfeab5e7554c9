#include "runtime/state_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace navd::runtime {
namespace {

constexpr const char* kMagic = "navd-state";
constexpr int kVersion = 1;

// Lines of the file, numbered for the problem report.
class Lines {
 public:
  explicit Lines(std::istream& in) : in_(in) {}
  bool next(std::istringstream& out) {
    std::string l;
    if (!std::getline(in_, l)) return false;
    ++line_;
    out.clear();
    out.str(l);
    return true;
  }
  std::string at(const std::string& why) const { return "line " + std::to_string(line_) + ": " + why; }

 private:
  std::istream& in_;
  int line_ = 0;
};

}  // namespace

void save_state_file(const std::string& path, const SensorErrors& e, const StateLayout& L) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error(tmp + ": cannot write: " + std::strerror(errno));
  std::fprintf(f, "%s %d\nstates %d\n", kMagic, kVersion, e.n);
  for (int i = 0; i < e.n; ++i) std::fprintf(f, "%s %.17g\n", L.state_name(kNavErrorStates + i), e.x(i));
  for (int i = 0; i < e.n; ++i)
    for (int j = 0; j < e.n; ++j) std::fprintf(f, "%.17g%c", e.P(i, j), j + 1 < e.n ? ' ' : '\n');
  std::fprintf(f, "end\n");
  const bool ok = std::fflush(f) == 0 && fdatasync(fileno(f)) == 0;
  const int err = errno;
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(tmp + ": cannot write: " + std::strerror(err));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": cannot replace: " + std::strerror(errno));
}

StateFileLoad load_state_file(const std::string& path, const StateLayout& L, double inflation) {
  StateFileLoad r;
  std::ifstream in(path);
  if (!in) {
    r.problem = errno == ENOENT ? "missing" : std::string("cannot read: ") + std::strerror(errno);
    return r;
  }
  Lines lines(in);
  std::istringstream l;
  std::string word;
  int version = 0, n = -1;
  if (!lines.next(l) || !(l >> word >> version) || word != kMagic || version != kVersion) {
    r.problem = lines.at("not a navd state file (version " + std::to_string(kVersion) + ")");
    return r;
  }
  if (!lines.next(l) || !(l >> word >> n) || word != "states" || n < 0 || n > kMaxStates) {
    r.problem = lines.at("expected \"states N\"");
    return r;
  }
  const int want = L.n() - kNavErrorStates;
  if (n != want) {
    r.problem = "saved with " + std::to_string(n) + " sensor states, the config has " + std::to_string(want);
    return r;
  }
  SensorErrors e;
  e.n = n;
  e.x = StateVector::Zero(n);
  e.P = StateMatrix::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const std::string name = L.state_name(kNavErrorStates + i);
    if (!lines.next(l) || !(l >> word >> e.x(i))) {
      r.problem = lines.at("expected \"" + name + " VALUE\"");
      return r;
    }
    if (word != name) {
      r.problem = lines.at("state " + word + " where the config has " + name);
      return r;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!lines.next(l)) {
      r.problem = lines.at("the covariance is cut short");
      return r;
    }
    for (int j = 0; j < n; ++j)
      if (!(l >> e.P(i, j))) {
        r.problem = lines.at("expected " + std::to_string(n) + " covariance values");
        return r;
      }
  }
  if (!lines.next(l) || !(l >> word) || word != "end") {
    r.problem = lines.at("expected \"end\" (the file is cut short)");
    return r;
  }
  e.P *= inflation;
  if (!usable(e, L)) {
    r.problem = "the values are not finite or the covariance is not symmetric with a positive diagonal";
    return r;
  }
  r.errors = e;
  return r;
}

}  // namespace navd::runtime
