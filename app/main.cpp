// cellbreak: one executable, one subcommand per job (sample, dem, fem, compare,
// campaign, validate). Parsing and dispatch only (app/cli.cpp); the work is in the modules.
#include <CLI/CLI.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "cellbreak: Brazilian tests of anisotropic Voronoi-cell disks by Contact Dynamics "
      "(dem) and cohesive-zone FEM (fem) on identical samples, and their comparison."};
  app.set_version_flag("--version", "cellbreak " CELLBREAK_VERSION);
  return cellbreak::app::run_cli(app, argc, argv);
}
