// navtool: simulate, process, evaluate and inspect navd data.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "tools/navtool/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"navtool: simulate, process, evaluate and inspect navd data"};
  app.require_subcommand(1);
  for (const auto& reg : navd::tool::command_registry()) reg(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return navd::tool::run_selected(app);
}
