#include "tools/sim/builtin_scenarios.h"

// The scenario files are embedded byte for byte by the assembler (.incbin),
// so the TOML files in tools/sim/scenarios/ stay the single source; the
// build names their directory in NAVSIM_SCENARIO_DIR and rebuilds this file
// when one of them changes.

#define NAVSIM_EMBED(sym, file)                 \
  __asm__(                                      \
      ".pushsection .rodata\n"                  \
      ".global " #sym "\n" #sym                 \
      ":\n"                                     \
      ".incbin \"" NAVSIM_SCENARIO_DIR "/" file \
      "\"\n"                                    \
      ".global " #sym "_end\n" #sym             \
      "_end:\n"                                 \
      ".popsection\n");                         \
  extern "C" const char sym[];                  \
  extern "C" const char sym##_end[]

NAVSIM_EMBED(navsim_scenario_van, "van.toml");
NAVSIM_EMBED(navsim_scenario_static, "static.toml");
NAVSIM_EMBED(navsim_scenario_thermal, "thermal.toml");
NAVSIM_EMBED(navsim_scenario_car_mems, "car-mems.toml");
NAVSIM_EMBED(navsim_scenario_urban, "urban.toml");
NAVSIM_EMBED(navsim_scenario_mems_static, "mems-static.toml");

namespace navd::sim {
namespace {
std::string_view span(const char* begin, const char* end) {
  return {begin, static_cast<std::size_t>(end - begin)};
}
}  // namespace

const std::vector<BuiltinScenario>& builtin_scenarios() {
  static const std::vector<BuiltinScenario> all = {
      {"van", span(navsim_scenario_van, navsim_scenario_van_end)},
      {"static", span(navsim_scenario_static, navsim_scenario_static_end)},
      {"thermal", span(navsim_scenario_thermal, navsim_scenario_thermal_end)},
      {"car-mems", span(navsim_scenario_car_mems, navsim_scenario_car_mems_end)},
      {"urban", span(navsim_scenario_urban, navsim_scenario_urban_end)},
      {"mems-static", span(navsim_scenario_mems_static, navsim_scenario_mems_static_end)},
  };
  return all;
}

}  // namespace navd::sim
