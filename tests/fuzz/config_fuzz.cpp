// The config loader (config/config_loader.h) on any text. Invariants: a
// config it refuses is refused with a ConfigError (any other exception ends
// the run as a crash), and one it accepts is written by to_toml() into a
// file that it accepts again and that writes the same text (the writer and
// the loader agree on every key).
#include <string>
#include <string_view>

#include "config/config_loader.h"
#include "tests/fuzz/fuzz_support.h"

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
  FUZZ_CHECK(once == twice);
  return 0;
}
