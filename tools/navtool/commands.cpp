#include "tools/navtool/commands.h"

#include <iostream>
#include <map>

namespace navd::tool {
namespace {
std::map<const CLI::App*, std::function<int()>>& actions() {
  static std::map<const CLI::App*, std::function<int()>> a;
  return a;
}
}  // namespace

std::vector<Registrar>& command_registry() {
  static std::vector<Registrar> r;
  return r;
}

void set_action(CLI::App* sub, std::function<int()> action) { actions()[sub] = std::move(action); }

int run_selected(CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {
    const auto it = actions().find(sub);
    if (it == actions().end()) continue;
    try {
      return it->second();
    } catch (const std::exception& e) {
      std::cerr << "navtool " << sub->get_name() << ": " << e.what() << "\n";
      return 1;
    }
  }
  return 2;
}

}  // namespace navd::tool
