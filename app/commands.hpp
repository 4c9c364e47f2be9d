// Each subcommand of `cellbreak` lives in its own file (<name>_command.cpp) and
// registers itself on the CLI11 app. The callback it installs runs the command and
// stores the process exit status in `status`. Bad input is reported by throwing
// cellbreak::InputError (one line, caught in main).
#pragma once

#include <CLI/CLI.hpp>

namespace cellbreak::app {

void add_sample_command(CLI::App& app, int& status);
void add_dem_command(CLI::App& app, int& status);
void add_fem_command(CLI::App& app, int& status);
// compare, campaign and validate
void add_compare_commands(CLI::App& app, int& status);

}  // namespace cellbreak::app
