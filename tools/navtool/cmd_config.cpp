// navtool config: print the reference configuration, or check a config file.
#include <iostream>

#include "config/config_loader.h"
#include "tools/navtool/commands.h"

namespace navd::tool {
namespace {

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand("config", "Print the default configuration, or check a config file");
  auto file = std::make_shared<std::string>();
  sub->add_option("--check", *file, "config file to check; without it the defaults are printed as TOML");
  set_action(sub, [file] {
    if (file->empty()) {
      std::cout << to_toml(NavdConfig{});
      return 0;
    }
    load_config(*file);
    std::cout << *file << ": ok\n";
    return 0;
  });
});

}  // namespace
}  // namespace navd::tool
