// The config loader (config/config_loader.h) on any text. Invariants: a
// config it refuses is refused with a ConfigError (any other exception ends
// the run as a crash), and one it accepts is written by to_toml() into a
// file that it accepts again and that writes the same text (the writer and
// the loader agree on every key). Rotations are the documented exception
// (config_loader.h: they pass through roll/pitch/yaw, to ~1e-15 per round
// trip): their degrees are compared to 1e-9.
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>

#include "config/config_loader.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

// The text with every "*_rpy_deg = [a, b, c]" value rounded to 1e-9 deg.
std::string rotations_rounded(const std::string& text) {
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line)) {
    const std::size_t key = line.find("_rpy_deg = [");
    if (key != std::string::npos) {
      const char* p = line.c_str() + line.find('[', key) + 1;
      std::string v = line.substr(0, key) + "_rpy_deg =";
      for (int i = 0; i < 3; ++i) {
        char* end = nullptr;
        char num[32];
        std::snprintf(num, sizeof num, " %.9f", std::round(std::strtod(p, &end) * 1e9) / 1e9 + 0.0);
        v += num;
        p = end + (*end == ',' ? 1 : 0);
      }
      line = v + p;
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string once;
  try {
    once = navd::to_toml(navd::parse_config(text, "fuzz.toml"));
  } catch (const navd::ConfigError&) {
    return 0;
  }
  std::string twice;
  try {
    twice = navd::to_toml(navd::parse_config(once, "written.toml"));
  } catch (const navd::ConfigError& e) {
    std::fprintf(stderr, "the written config is refused: %s\n", e.what());
    FUZZ_CHECK(!"to_toml output reads back");
  }
  once = rotations_rounded(once);
  twice = rotations_rounded(twice);
  if (once != twice) std::fprintf(stderr, "written once:\n%s\nwritten twice:\n%s\n", once.c_str(), twice.c_str());
  FUZZ_CHECK(once == twice);
  return 0;
}
