// cellbreak: one executable, one subcommand per job (sample, dem, fem, compare,
// campaign, validate). Parsing and dispatch only; the work is in the modules.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cellbreak/meshes/error.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "cellbreak: Brazilian tests of anisotropic Voronoi-cell disks by Contact Dynamics "
      "(dem) and cohesive-zone FEM (fem) on identical samples, and their comparison."};
  app.set_version_flag("--version", "cellbreak " CELLBREAK_VERSION);
  app.require_subcommand(1);

  int status = 0;
  cellbreak::app::add_sample_command(app, status);
#ifdef CELLBREAK_HAVE_DEM_COMMAND
  cellbreak::app::add_dem_command(app, status);
#endif
#ifdef CELLBREAK_HAVE_FEM_COMMAND
  cellbreak::app::add_fem_command(app, status);
#endif
#ifdef CELLBREAK_HAVE_COMPARE_COMMAND
  cellbreak::app::add_compare_commands(app, status);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other input error (CLI11's default adds a second line).
    std::fprintf(stderr, "cellbreak: %s (see --help)\n", e.what());
    return e.get_exit_code() != 0 ? e.get_exit_code() : 2;
  } catch (const cellbreak::InputError& e) {
    std::fprintf(stderr, "cellbreak: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cellbreak: error: %s\n", e.what());
    return 1;
  }
  return status;
}
