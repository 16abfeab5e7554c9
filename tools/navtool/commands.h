// Subcommand registry of navtool: each tools/navtool/cmd_*.cpp adds its
// subcommand at static-initialisation time through NAVTOOL_COMMAND, so a new
// subcommand is a new file and nothing else changes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace navd::tool {

/// Adds a subcommand to the app and stores, in its callback, the action to run.
using Registrar = std::function<void(CLI::App&)>;

std::vector<Registrar>& command_registry();

/// Runs the action of the parsed subcommand; returns the process exit code.
/// A subcommand action reports errors on stderr and returns non-zero; an
/// exception escaping it is printed as "navtool NAME: what()" and gives 1.
int run_selected(CLI::App& app);

/// Sets the action for a subcommand (called from its registrar).
void set_action(CLI::App* sub, std::function<int()> action);

struct AutoRegister {
  explicit AutoRegister(Registrar r) { command_registry().push_back(std::move(r)); }
};

}  // namespace navd::tool

#define NAVTOOL_CONCAT_(a, b) a##b
#define NAVTOOL_CONCAT(a, b) NAVTOOL_CONCAT_(a, b)
#define NAVTOOL_COMMAND(fn) static ::navd::tool::AutoRegister NAVTOOL_CONCAT(navtool_reg_, __LINE__){fn}
