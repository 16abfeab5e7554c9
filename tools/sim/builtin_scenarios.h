// The scenario files of tools/sim/scenarios/, built into the library so that
// an installed navtool needs no data files for them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace navd::sim {

struct BuiltinScenario {
  std::string name;
  std::string_view text;  // the TOML file's contents
};

/// All built-in scenarios, in a fixed order.
const std::vector<BuiltinScenario>& builtin_scenarios();

}  // namespace navd::sim
