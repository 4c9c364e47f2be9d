// Each subcommand of `cellbreak` lives in its own file (<name>_command.cpp) and
// registers itself on the CLI11 app. The callback it installs runs the command and
// stores the process exit status in `status`. Bad input is reported by throwing
// cellbreak::InputError (one line, caught in main).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace cellbreak::app {

void add_sample_command(CLI::App& app, int& status);
void add_dem_command(CLI::App& app, int& status);
void add_fem_command(CLI::App& app, int& status);
void add_limit_command(CLI::App& app, int& status);
// compare, campaign and validate
void add_compare_commands(CLI::App& app, int& status);
// view: a ParaView script for a run or a pair (compare/'s paraview_script.hpp)
void add_view_command(CLI::App& app, int& status);

// Every subcommand this build has, on `app` (the one definition of the CLI: main runs it,
// the tests walk its options).
void add_all_commands(CLI::App& app, int& status);

// Parses and runs; returns the exit status (0 ok, 1 verdict failed, 2 bad input, 3 solver
// failure) after printing any error as one line.
int run_cli(CLI::App& app, int argc, char** argv);

}  // namespace cellbreak::app
